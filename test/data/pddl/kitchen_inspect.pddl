; The kitchen domain of the demo with one more action, INSPECT, planned by a handler of the rostest's own
; (test/ros/test_tamp_demo.py).
(define (domain kitchen)
  (:requirements :strips :typing)
  (:types obstacle robot location)
  (:predicates (at ?rob - robot ?loc - location)
               (handEmpty)
               (holding ?rob - robot ?obs - obstacle)
               (in ?obs - obstacle ?loc - location)
               (inspected ?obs - obstacle))
  (:action move
    :parameters (?rob - robot ?from ?to - location)
    :precondition (at ?rob ?from)
    :effect (and (at ?rob ?to) (not (at ?rob ?from))))
  (:action pick
    :parameters (?rob - robot ?obs - obstacle ?from - location)
    :precondition (and (at ?rob ?from) (in ?obs ?from) (handEmpty))
    :effect (and (holding ?rob ?obs) (not (in ?obs ?from)) (not (handEmpty))))
  (:action place
    :parameters (?rob - robot ?obs - obstacle ?from - location)
    :precondition (and (at ?rob ?from) (holding ?rob ?obs))
    :effect (and (in ?obs ?from) (handEmpty) (not (holding ?rob ?obs))))
  (:action inspect
    :parameters (?rob - robot ?obs - obstacle ?from - location)
    :precondition (and (at ?rob ?from) (in ?obs ?from) (handEmpty))
    :effect (inspected ?obs)))
