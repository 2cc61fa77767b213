; Both cans from counter A to counter B, stating only where the robot is: where the cans stand and
; that the hand is empty are the scene's facts (the configuration's <Facts>, instance 8).
(define (problem both-cans-from-scene)
  (:domain kitchen)
  (:objects tiago - robot redcan greencan - obstacle countera counterb - location)
  (:init (at tiago countera))
  (:goal (and (in redcan counterb) (in greencan counterb))))
