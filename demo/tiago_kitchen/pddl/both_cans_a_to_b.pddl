; Both cans from counter A to counter B.
(define (problem both-cans-a-to-b)
  (:domain kitchen)
  (:objects tiago - robot redcan greencan - obstacle countera counterb - location)
  (:init (at tiago countera) (in redcan countera) (in greencan countera) (handEmpty))
  (:goal (and (in redcan counterb) (in greencan counterb))))
