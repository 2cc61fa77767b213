; The three blocks in one tower, red on blue, green on red. Where they stand, what is clear and
; that the hand is empty are the scene's facts (the configuration's <Facts>).
(define (problem tower)
  (:domain table-blocks)
  (:objects arm - robot red blue green - block table - region)
  (:init)
  (:goal (and (on red blue) (on green red))))
