; The red can from counter A to counter B.
(define (problem redcan-a-to-b)
  (:domain kitchen)
  (:objects tiago - robot redcan greencan - obstacle countera counterb - location)
  (:init (at tiago countera) (in redcan countera) (in greencan countera) (handEmpty))
  (:goal (in redcan counterb)))
