; Inspect the red can, then take it from counter A to counter B.
(define (problem inspect-redcan)
  (:domain kitchen)
  (:objects tiago - robot redcan greencan - obstacle countera counterb - location)
  (:init (at tiago countera) (in redcan countera) (in greencan countera) (handEmpty))
  (:goal (and (inspected redcan) (in redcan counterb))))
