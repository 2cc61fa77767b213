#include <gtest/gtest.h>

#include <algorithm>

#include "ff/pddl.h"
#include "ff/task.h"
#include "pddl_fixtures.h"

using namespace ff;

namespace {

GroundTask ground_text(const std::string& domain, const std::string& problem) {
  return ground(pddl::parse(domain, "d", problem, "p"));
}

std::vector<std::string> action_names(const GroundTask& g) {
  std::vector<std::string> names;
  for (const auto& a : g.actions) names.push_back(a.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(Grounding, StaticsPruneAndReachabilityKeepsOnlyReachableActions) {
  GroundTask g = ground_text(test::kCorridorDomain, test::corridor_problem("(at r3)"));
  // connected is static: 3 bindings of 16; r4 is unreachable; (connected ..) facts are compiled away.
  EXPECT_EQ(action_names(g), (std::vector<std::string>{"MOVE R1 R2", "MOVE R2 R1", "MOVE R2 R3"}));
  EXPECT_EQ(g.facts.size(), 3u);
  EXPECT_EQ(g.init.size(), 1u);
  ASSERT_EQ(g.goal.size(), 1u);
  EXPECT_EQ(g.facts[g.goal[0]], "(AT R3)");
}

TEST(Grounding, GoalsSimplifiedToTrueOrFalse) {
  EXPECT_EQ(ground_text(test::kCorridorDomain, test::corridor_problem("(connected r1 r2)")).goal_status,
            GroundTask::GoalStatus::TriviallyTrue);
  EXPECT_EQ(ground_text(test::kCorridorDomain, test::corridor_problem("(connected r3 r1)")).goal_status,
            GroundTask::GoalStatus::TriviallyFalse);
  EXPECT_EQ(ground_text(test::kCorridorDomain, test::corridor_problem("(at r4)")).goal_status,
            GroundTask::GoalStatus::TriviallyFalse);  // never reachable
}

TEST(Grounding, NegativePreconditionsBecomeComplementaryFacts) {
  const std::string domain = R"((define (domain d) (:constants a b) (:predicates (lit ?x) (done))
    (:action light :parameters (?x) :precondition (not (lit ?x)) :effect (lit ?x))
    (:action finish :parameters () :precondition (and (lit a) (not (lit b))) :effect (done))))";
  GroundTask g = ground_text(domain, "(define (problem p) (:domain d) (:init) (:goal (done)))");
  ASSERT_NE(std::find(g.facts.begin(), g.facts.end(), "(NOT (LIT B))"), g.facts.end());
  const int not_lit_b = static_cast<int>(std::find(g.facts.begin(), g.facts.end(), "(NOT (LIT B))") - g.facts.begin());
  EXPECT_NE(std::find(g.init.begin(), g.init.end(), not_lit_b), g.init.end());  // b is not lit initially
  for (const auto& a : g.actions)
    if (a.name == "LIGHT B") {
      EXPECT_EQ(a.effects[0].del, std::vector<int>{not_lit_b});  // lighting b falsifies (not (lit b))
    }
}

TEST(Grounding, DisjunctionsSplitIntoSeparateActions) {
  const std::string domain = R"((define (domain d) (:predicates (p) (q) (r))
    (:action make-p :parameters () :precondition () :effect (p))
    (:action make-q :parameters () :precondition () :effect (q))
    (:action either :parameters () :precondition (or (p) (q)) :effect (r))))";
  GroundTask g = ground_text(domain, "(define (problem x) (:domain d) (:init) (:goal (r)))");
  EXPECT_EQ(std::count_if(g.actions.begin(), g.actions.end(), [](const GroundAction& a) { return a.name == "EITHER"; }), 2);
}

TEST(Grounding, DisjunctiveGoalGetsArtificialActions) {
  GroundTask g = ground_text(test::kCorridorDomain, test::corridor_problem("(or (at r2) (at r3))"));
  EXPECT_EQ(g.num_artificial, 2);
  ASSERT_EQ(g.goal.size(), 1u);
  EXPECT_EQ(g.facts[g.goal[0]], "(GOAL-REACHED)");
}

TEST(Grounding, ForallWhenEffectsStayConditional) {
  GroundTask g = ground_text(test::kLiftDomain, test::kLiftProblem);
  // stop f2: p1 alights (destin p1 f2), p2 boards (origin p2 f2): two conditional effects.
  auto stop = std::find_if(g.actions.begin(), g.actions.end(), [](const GroundAction& a) { return a.name == "STOP F2"; });
  ASSERT_NE(stop, g.actions.end());
  ASSERT_EQ(stop->effects.size(), 2u);
  for (const auto& e : stop->effects) EXPECT_FALSE(e.condition.empty());
  // go: 3 floors, ?from != ?to: 6 actions. stop: 3 floors, but stop f0 boards nobody, and
  // only serving p2 there is relevant: it stays.
  EXPECT_EQ(std::count_if(g.actions.begin(), g.actions.end(), [](const GroundAction& a) { return a.name.rfind("GO", 0) == 0; }), 6);
}

TEST(Grounding, CounterValuesAreTheObjectsOfAStaticRelationInOneLine) {
  // craft: (next l0 l1) (next l1 l2) orders the levels in one line; items are no counter values.
  const test::CraftTask craft = test::craft_task(2, 0, 1, 0, 2, 1);
  const pddl::Task lifted = pddl::parse(test::kCraftDomain, "d", craft.problem(), "p");
  const GroundTask g = ground(lifted);
  ASSERT_EQ(g.counter_value.size(), lifted.objects.size());
  for (size_t o = 0; o < lifted.objects.size(); ++o)
    EXPECT_EQ(g.counter_value[o], lifted.objects[o].name[0] == 'l') << lifted.objects[o].name;
  // A relation with a fork (r2 leads to r1 and r3), a cycle, pairs that make two lines (as Rovers'
  // stores and rovers), or a single pair orders nothing.
  const std::string domain = R"((define (domain d) (:predicates (link ?a ?b) (ring ?a ?b) (owns ?a ?b) (pair ?a ?b) (at ?a))
    (:action go :parameters (?a ?b) :precondition (and (at ?a) (link ?a ?b) (ring ?a ?b) (owns ?a ?b) (pair ?a ?b))
      :effect (and (at ?b) (not (at ?a))))))";
  const std::string problem = R"((define (problem p) (:domain d) (:objects r1 r2 r3 c1 c2 c3 s1 s2 p1 p2)
    (:init (at r1) (link r1 r2) (link r2 r1) (link r2 r3) (ring c1 c2) (ring c2 c3) (ring c3 c1)
      (owns s1 r1) (owns s2 r2) (pair p1 p2))
    (:goal (at r3))))";
  const GroundTask none = ground_text(domain, problem);
  EXPECT_EQ(std::count(none.counter_value.begin(), none.counter_value.end(), 1), 0);
}
