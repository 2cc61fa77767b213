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

// Compiled ADL in the style of issue 16: a corridor of rooms to visit one after the other (a long
// chain of goals), each entered only when it is unlocked or its key is there (a disjunctive
// precondition: two ground actions) and holds no heavy box (forall/imply: one ground action per
// combination of "box not in the room" and "box not heavy", negated facts as complementary atoms).
inline const std::string kCorridorAdlDomain = R"(
(define (domain corridor-adl) (:requirements :adl :typing)
 (:types room box)
 (:predicates (next ?a ?b - room) (at ?r - room) (visited ?r - room) (locked ?r - room) (key ?r - room)
              (in ?b - box ?r - room) (heavy ?b - box) (carrying ?b - box) (hands-full))
 (:action move :parameters (?a ?b - room)
   :precondition (and (at ?a) (next ?a ?b) (or (not (locked ?b)) (key ?b))
                      (forall (?x - box) (imply (in ?x ?b) (not (heavy ?x)))))
   :effect (and (at ?b) (not (at ?a)) (visited ?b)))
 (:action pick :parameters (?x - box ?r - room)
   :precondition (and (at ?r) (in ?x ?r) (not (hands-full)))
   :effect (and (carrying ?x) (hands-full) (not (in ?x ?r))))
 (:action drop :parameters (?x - box ?r - room)
   :precondition (and (at ?r) (carrying ?x) (or (not (locked ?r)) (visited ?r)))
   :effect (and (in ?x ?r) (not (hands-full)) (not (carrying ?x))))
 (:action lighten :parameters (?x - box ?r ?a - room)
   :precondition (and (at ?a) (or (= ?a ?r) (next ?a ?r)) (heavy ?x) (or (in ?x ?r) (carrying ?x)))
   :effect (not (heavy ?x)))
 (:action unlock :parameters (?a ?b - room)
   :precondition (and (at ?a) (next ?a ?b) (locked ?b) (not (hands-full)))
   :effect (not (locked ?b))))
)";
// Rooms r0..r<rooms>, boxes spread over them (every other one heavy), every fifth room locked;
// goal: every room visited and every third box brought back to r0.
inline std::string corridor_adl_problem(int rooms, int boxes) {
  std::string objects, init = "(at r0) (visited r0)", goal;
  for (int i = 0; i <= rooms; ++i) objects += " r" + std::to_string(i);
  objects += " - room";
  for (int j = 0; j < boxes; ++j) objects += " b" + std::to_string(j);
  objects += " - box";
  for (int i = 0; i < rooms; ++i) {
    const std::string a = "r" + std::to_string(i), b = "r" + std::to_string(i + 1);
    init += " (next " + a + " " + b + ") (next " + b + " " + a + ")";
    goal += " (visited " + b + ")";
  }
  for (int j = 0; j < boxes; ++j) {
    init += " (in b" + std::to_string(j) + " r" + std::to_string((j * 3 + 2) % (rooms + 1)) + ")";
    if (j % 2 == 0) init += " (heavy b" + std::to_string(j) + ")";
    if (j % 3 == 0) goal += " (in b" + std::to_string(j) + " r0)";
  }
  for (int i = 4; i <= rooms; i += 5) init += " (locked r" + std::to_string(i) + ")";
  return "(define (problem corridor) (:domain corridor-adl) (:objects" + objects + ") (:init " + init + ") (:goal (and" +
         goal + ")))";
}

}  // namespace ff::test
