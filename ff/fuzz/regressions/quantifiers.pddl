(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (forall (?y) (exists (?z) (or (p ?y) (not (p ?z))))) :effect (when (p ?x) (not (p ?x)))))
;;;;
(define (problem q) (:domain d) (:objects a b c) (:init (p a)) (:goal (forall (?v) (imply (p ?v) (not (p ?v))))))