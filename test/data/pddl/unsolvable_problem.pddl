; The can is held by nobody and lies nowhere: it can never be placed.
(define (problem unsolvable)
  (:domain kitchen)
  (:objects tiago - robot redcan - obstacle countera counterb - location)
  (:init (at tiago countera) (handEmpty))
  (:goal (in redcan counterb)))
