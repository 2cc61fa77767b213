; The red can from counter A to counter B, where a glass stands (instance 6: it may have to move).
(define (problem redcan-goal-occupied)
  (:domain kitchen)
  (:objects tiago - robot redcan greencan glassb - obstacle countera counterb - location)
  (:init (at tiago countera) (in redcan countera) (in greencan countera) (in glassb counterb) (handEmpty))
  (:goal (in redcan counterb)))
