(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x - ) :effect (p ?x)))
;;;;
(define (problem q) (:domain d) (:objects o - ) (:init (p o)) (:goal (p)))