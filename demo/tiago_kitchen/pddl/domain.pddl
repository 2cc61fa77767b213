; Kitchen manipulation domain of the TAMP paper: a robot moves between regions, picks and places.
; Two predicates of ours carry geometric feedback (the configuration's <Feedback> rules assert
; them when a motion fails; no problem states them initially):
;   (obstructs ?blocker ?obs): every grasp of ?obs collided with ?blocker; ?obs cannot be picked
;     until ?blocker has been picked (moved away).
;   (occupied ?loc): every placement at ?loc collided with what stands there; nothing can be
;     placed at ?loc until something has been picked from it.
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :universal-preconditions :conditional-effects)
  (:types obstacle robot location)
  (:predicates (at ?rob - robot ?loc - location)
               (handEmpty)
               (holding ?rob - robot ?obs - obstacle)
               (in ?obs - obstacle ?loc - location)
               (obstructs ?blocker - obstacle ?obs - obstacle)
               (occupied ?loc - location))
  (:action move
    :parameters (?rob - robot ?from ?to - location)
    :precondition (at ?rob ?from)
    :effect (and (at ?rob ?to) (not (at ?rob ?from))))
  (:action pick
    :parameters (?rob - robot ?obs - obstacle ?from - location)
    :precondition (and (at ?rob ?from) (in ?obs ?from) (handEmpty)
                       (forall (?blocker - obstacle) (not (obstructs ?blocker ?obs))))
    :effect (and (holding ?rob ?obs) (not (in ?obs ?from)) (not (handEmpty))
                 (not (occupied ?from))
                 (forall (?other - obstacle) (not (obstructs ?obs ?other)))))
  (:action place
    :parameters (?rob - robot ?obs - obstacle ?from - location)
    :precondition (and (at ?rob ?from) (holding ?rob ?obs) (not (occupied ?from)))
    :effect (and (in ?obs ?from) (handEmpty) (not (holding ?rob ?obs)))))
