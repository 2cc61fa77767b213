// Small PDDL tasks with hand-checked properties, shared by the task planner's tests.
#pragma once
#include <string>

namespace ff::test {

// Rooms joined by one-way corridors r1 -> r2 -> r3 (and r2 -> r1); r4 is cut off.
inline const std::string kCorridorDomain = R"(
(define (domain corridor)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at ?r - room) (connected ?a ?b - room))
  (:action move
    :parameters (?a ?b - room)
    :precondition (and (at ?a) (connected ?a ?b))
    :effect (and (at ?b) (not (at ?a)))))
)";
inline std::string corridor_problem(const std::string& goal) {
  return "(define (problem p) (:domain corridor) (:objects r1 r2 r3 r4 - room)"
         " (:init (at r1) (connected r1 r2) (connected r2 r1) (connected r2 r3))"
         " (:goal " + goal + "))";
}

inline const std::string kBlocksDomain = R"(
(define (domain BLOCKS)
  (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
)";
// C on A; B on the table. Goal: A on B on C (the Sussman anomaly).
inline const std::string kSussman = R"(
(define (problem sussman) (:domain blocks) (:objects a b c)
  (:init (clear c) (on c a) (ontable a) (clear b) (ontable b) (handempty))
  (:goal (and (on a b) (on b c))))
)";

// ADL: an elevator stop serves everyone boarded for this floor (conditional effects, forall).
inline const std::string kLiftDomain = R"(
(define (domain lift)
  (:requirements :adl :typing)
  (:types passenger floor)
  (:predicates (lift-at ?f - floor) (origin ?p - passenger ?f - floor) (destin ?p - passenger ?f - floor)
               (boarded ?p - passenger) (served ?p - passenger))
  (:action stop :parameters (?f - floor)
    :precondition (lift-at ?f)
    :effect (and (forall (?p - passenger) (when (and (boarded ?p) (destin ?p ?f))
                                                (and (not (boarded ?p)) (served ?p))))
                 (forall (?p - passenger) (when (and (origin ?p ?f) (not (served ?p))) (boarded ?p)))))
  (:action go :parameters (?from ?to - floor)
    :precondition (and (lift-at ?from) (not (= ?from ?to)))
    :effect (and (lift-at ?to) (not (lift-at ?from)))))
)";
inline const std::string kLiftProblem = R"(
(define (problem two) (:domain lift) (:objects p1 p2 - passenger f0 f1 f2 - floor)
  (:init (lift-at f0) (origin p1 f1) (destin p1 f2) (origin p2 f2) (destin p2 f0))
  (:goal (forall (?p - passenger) (served ?p))))
)";

}  // namespace ff::test
