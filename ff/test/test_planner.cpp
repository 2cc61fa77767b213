#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <limits>
#include <fstream>
#include <map>
#include <sstream>

#include "ff/pddl.h"
#include "ff/planner.h"
#include "ff/validator.h"
#include "pddl_fixtures.h"

using namespace ff;
namespace fs = std::filesystem;

namespace {

// Plans, then checks the plan by lifted re-simulation.
PlanResult plan_and_validate(const std::string& domain, const std::string& problem, const PlanOptions& o = {}) {
  PlanResult r = plan_text(domain, problem, o);
  if (r.status == PlanStatus::Solved) {
    Validation v = validate_plan(pddl::parse(domain, "d", problem, "p"), r.plan);
    EXPECT_TRUE(v.valid) << v.message;
  }
  return r;
}

// Toggles over n bits; the goal needs every bit on and bit0 also off: relaxed reachable, really
// unsolvable, with 2^n states to exhaust.
std::string toggles(int n, std::string& problem) {
  std::string objects, goals;
  for (int i = 0; i < n; ++i) {
    objects += " b" + std::to_string(i);
    goals += " (on b" + std::to_string(i) + ")";
  }
  problem = "(define (problem t) (:domain toggles) (:objects" + objects + ") (:init) (:goal (and (off b0)" + goals + ")))";
  return R"((define (domain toggles) (:predicates (on ?b) (off ?b))
    (:action set :parameters (?b) :precondition (not (on ?b)) :effect (and (on ?b) (not (off ?b))))
    (:action reset :parameters (?b) :precondition (on ?b) :effect (and (off ?b) (not (on ?b))))))";
}

}  // namespace

TEST(Planner, SolvesStripsAndAdlTasksWithValidPlans) {
  for (const SearchName& search : search_names()) {
    const SearchMode mode = search.mode;
    PlanOptions o;
    o.mode = mode;
    PlanResult sussman = plan_and_validate(test::kBlocksDomain, test::kSussman, o);
    EXPECT_EQ(sussman.status, PlanStatus::Solved);
    EXPECT_EQ(sussman.plan.size(), 6u);  // post-processing removes detours; 6 is optimal
    PlanResult lift = plan_and_validate(test::kLiftDomain, test::kLiftProblem, o);
    EXPECT_EQ(lift.status, PlanStatus::Solved);
    EXPECT_GE(lift.plan.size(), 4u);
  }
}

TEST(Planner, HillClimbingDescendsOnCompiledAdlStepByStep) {
  // Disjunctive, universal and negative preconditions over a long chain of goals: enforced
  // hill-climbing must not give up; the goal distance falls at every reported step.
  const std::string problem = test::corridor_adl_problem(20, 4);
  std::vector<int> distances;
  PlanOptions o;
  o.progress = [&](const std::string& line) {
    if (line.rfind("EHC: goal distance ", 0) == 0) distances.push_back(std::stoi(line.substr(19)));
  };
  PlanResult r = plan_and_validate(test::kCorridorAdlDomain, problem, o);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_EQ(r.search, "EHC");
  ASSERT_GE(distances.size(), 20u);
  for (size_t i = 1; i < distances.size(); ++i) EXPECT_LT(distances[i], distances[i - 1]);
}

TEST(Planner, AnAtomDeletedAndAddedByOneActionStaysTrueForItsComplement) {
  // reset a a deletes and adds (p a): (p a) stays true, so (not (p a)) must not become true.
  const std::string domain = R"((define (domain addel) (:requirements :adl) (:constants a b)
    (:predicates (p ?x) (q) (r) (s ?x))
    (:action reset :parameters (?x ?y) :precondition (and (s ?x) (s ?y)) :effect (and (not (p ?x)) (p ?y)))
    (:action use :parameters () :precondition (and (not (p a)) (q)) :effect (r))
    (:action start :parameters () :precondition () :effect (q))))";
  PlanResult stuck = plan_and_validate(domain, "(define (problem x) (:domain addel) (:init (p a) (s a)) (:goal (r)))");
  EXPECT_EQ(stuck.status, PlanStatus::Unsolvable);
  PlanResult r = plan_and_validate(domain, "(define (problem x) (:domain addel) (:init (p a) (s a) (s b)) (:goal (r)))");
  ASSERT_EQ(r.status, PlanStatus::Solved);
  EXPECT_NE(std::find(r.plan.begin(), r.plan.end(), "RESET A B"), r.plan.end());
}

TEST(Planner, AnAtomAddedAndDeletedUnderOtherConditionsKeepsItsComplementTheNegationOfIt) {
  // flip adds (p) when (c1) and deletes it when (c2): with both, (p) is added last and holds, so
  // (not (p)) must not. use needs (not (p)) after prep needed (p): c1 must be unset before the
  // flip that clears (p). Complements as plain adds and deletes gave a 5-step invalid plan; unset-c1,
  // which only deletes, must be kept as relevant: it turns flip's (p) effect off.
  const std::string domain = R"((define (domain flip) (:requirements :adl)
    (:predicates (p) (c1) (c2) (ready) (done))
    (:action set-c1 :parameters () :precondition () :effect (c1))
    (:action unset-c1 :parameters () :precondition () :effect (not (c1)))
    (:action set-c2 :parameters () :precondition () :effect (c2))
    (:action flip :parameters () :precondition () :effect (and (when (c1) (p)) (when (c2) (not (p)))))
    (:action prep :parameters () :precondition (p) :effect (ready))
    (:action use :parameters () :precondition (and (not (p)) (ready)) :effect (done))))";
  const std::string problem = "(define (problem x) (:domain flip) (:init) (:goal (done)))";
  for (const SearchName& search : search_names()) {
    const SearchMode mode = search.mode;
    PlanOptions o;
    o.mode = mode;
    PlanResult r = plan_and_validate(domain, problem, o);
    ASSERT_EQ(r.status, PlanStatus::Solved);
    EXPECT_NE(std::find(r.plan.begin(), r.plan.end(), "UNSET-C1"), r.plan.end());
  }
}

TEST(Planner, AnActionThatOnlyTurnsAConditionalEffectOffIsKept) {
  // Every move sets off the alarm while it is armed, the goal wants every cell visited and no
  // alarm: disarm, which only deletes (armed), must come first. Relevance kept only actions adding
  // a needed fact, so disarm was dropped and the task "proven unsolvable".
  const std::string domain = R"((define (domain alarm-corridor) (:requirements :adl :typing) (:types cell)
    (:predicates (at ?c - cell) (next ?a ?b - cell) (visited ?c - cell) (open ?c - cell) (key-at ?c - cell)
                 (has-key) (armed) (alarmed) (panel ?c - cell))
    (:action advance :parameters (?a ?b - cell)
      :precondition (and (at ?a) (or (next ?a ?b) (next ?b ?a)) (or (open ?b) (has-key)))
      :effect (and (at ?b) (not (at ?a)) (visited ?b) (when (armed) (alarmed))))
    (:action take-key :parameters (?c - cell) :precondition (and (at ?c) (key-at ?c) (not (has-key)))
      :effect (and (has-key) (not (key-at ?c))))
    (:action disarm :parameters (?c - cell) :precondition (and (at ?c) (panel ?c)) :effect (not (armed)))))";
  std::string cells, init = "(at c0) (visited c0) (armed) (panel c0) (key-at c2)", goal = "(not (alarmed))";
  for (int i = 0; i <= 12; ++i) {
    cells += " c" + std::to_string(i);
    if (i % 4 != 3) init += " (open c" + std::to_string(i) + ")";
    if (i > 0) init += " (next c" + std::to_string(i - 1) + " c" + std::to_string(i) + ")";
    if (i > 0) goal += " (visited c" + std::to_string(i) + ")";
  }
  const std::string problem = "(define (problem a) (:domain alarm-corridor) (:objects" + cells + " - cell) (:init " + init +
                              ") (:goal (and " + goal + ")))";
  PlanResult r = plan_and_validate(domain, problem);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_EQ(r.plan.front(), "DISARM C0");
}

TEST(Planner, CompiledAdlLiftAgreesWithAnIndependentPlanner) {
  // test/data/pddl/lift-rules: disjunctive, quantified and negated preconditions and conditional
  // effects. Solvable problems are solved by hill-climbing alone, with valid plans no shorter
  // than Fast Downward's optimal ones and at most half as long again; unsolvable ones are proven
  // so, as Fast Downward's complete search found.
  const std::string dir = std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/pddl/lift-rules/";
  std::ifstream verdicts(dir + "verdicts.tsv");
  std::string line;
  std::getline(verdicts, line);  // header
  int problems = 0;
  while (std::getline(verdicts, line)) {
    std::istringstream row(line);
    std::string name, optimal;
    int solvable = 0;
    row >> name >> solvable >> optimal;
    ++problems;
    PlanResult r = plan_files(dir + "domain.pddl", dir + name);
    if (!solvable) {
      EXPECT_EQ(r.status, PlanStatus::Unsolvable) << name;
      continue;
    }
    ASSERT_EQ(r.status, PlanStatus::Solved) << name << ": " << r.message;
    EXPECT_EQ(r.search, "EHC") << name;
    Validation v = validate_plan(pddl::parse(pddl::read_file(dir + "domain.pddl"), "domain",
                                             pddl::read_file(dir + name), name), r.plan);
    EXPECT_TRUE(v.valid) << name << ": " << v.message;
    EXPECT_GE(r.plan.size(), std::stoul(optimal)) << name;
    EXPECT_LE(r.plan.size(), std::stoul(optimal) * 3 / 2) << name;
  }
  EXPECT_EQ(problems, 16);
}

// The optimal plan length of a craft task, by breadth-first search over its own states (items
// available, items chosen, choices left) as the domain's text defines them: independent of the
// parser, the grounding and the searches. -1: unsolvable.
int craft_optimal_length(const test::CraftTask& t) {
  // A state: one byte per item (available), one per raw item (chosen), then the choices left.
  std::string start(t.items + t.raw + 1, 0);
  for (int i = t.raw; i < t.raw + t.base; ++i) start[i] = 1;
  start.back() = static_cast<char>(t.choices);
  std::map<std::string, int> depth{{start, 0}};
  std::deque<std::string> queue{start};
  while (!queue.empty()) {
    const std::string s = queue.front();
    queue.pop_front();
    const int d = depth[s];
    for (int p : t.products)
      if (s[p]) return d;
    std::vector<std::string> next;
    for (int x = 0; x < t.raw && s.back() > 0; ++x)
      if (!s[t.items + x]) {
        std::string n = s;
        n[t.items + x] = n[x] = 1;
        --n.back();
        next.push_back(n);
      }
    for (const test::CraftTask::Recipe& r : t.recipes)
      if (s[r.a] && s[r.b]) {
        std::string n = s;
        n[r.a] = n[r.b] = 0;
        n[r.c] = 1;
        next.push_back(n);
      }
    for (const std::string& n : next)
      if (depth.emplace(n, d + 1).second) queue.push_back(n);
  }
  return -1;
}

TEST(Planner, HillClimbingBacksOutOfDeadEndsOfChosenOnceItems) {
  // Issue 23's shape: hill-climbing heads for a product the relaxation finds cheap, chooses its
  // items until no choice is left, and the plateau search there finds only worse states. It backs
  // up and searches on from the states before. Plans are valid, no shorter than the optimum of an
  // independent search and at most half as long again; unsolvable tasks are proven so.
  int solvable = 0, unsolvable = 0, by_hill_climbing = 0, backed_up = 0;
  for (unsigned seed = 1; seed <= 44; ++seed) {
    // Seeds past 40: traps only.
    const test::CraftTask task = test::craft_task(5, 0, seed <= 40 ? 2 : 0, 3, 4, seed);
    const int optimal = craft_optimal_length(task);
    PlanOptions o;
    bool backs_up = false;
    o.progress = [&](const std::string& line) { backs_up = backs_up || line.find("EHC: dead end at goal distance") == 0; };
    const PlanResult r = plan_and_validate(test::kCraftDomain, task.problem(), o);
    if (optimal < 0) {
      EXPECT_EQ(r.status, PlanStatus::Unsolvable) << seed;
      ++unsolvable;
      continue;
    }
    ASSERT_EQ(r.status, PlanStatus::Solved) << seed << ": " << r.message;
    EXPECT_GE(r.plan.size(), static_cast<size_t>(optimal)) << seed;
    EXPECT_LE(r.plan.size(), static_cast<size_t>(optimal) * 3 / 2) << seed;
    ++solvable;
    by_hill_climbing += r.search == "EHC";
    backed_up += backs_up && r.search == "EHC";
  }
  std::printf("craft: %d solvable, %d unsolvable, %d by hill-climbing (%d after backing up)\n", solvable, unsolvable,
              by_hill_climbing, backed_up);
  EXPECT_EQ(solvable, 40);
  EXPECT_EQ(unsolvable, 4);
  // Giving up at the first exhausted plateau, as FF does: 21 by hill-climbing.
  EXPECT_GE(by_hill_climbing, 25);
  EXPECT_GE(backed_up, 4);
}

TEST(Planner, HillClimbingDoesNotSpendACounterOnChoicesBeforeCombiningThem) {
  // Issue 23, item 1: a real product whose depth a chain of base items sets, traps that share its
  // raw items, one spare choice (test::chained_craft_task). Hill-climbing reaches the goal without
  // walking into a dead end (no backing up), as FF's does: its plans are valid and optimal, by the
  // independent search. When choosing under the counter went before combining (the counter's
  // level counted as an object shared with the previous choice), 13 of these 24 tasks walked into
  // a dead end.
  struct Size { int real_raw, chain, traps; };
  int tasks = 0;
  for (const Size& size : {Size{4, 5, 2}, Size{5, 6, 2}, Size{6, 6, 3}})
    for (unsigned seed = 1; seed <= 8; ++seed) {
      const test::CraftTask task = test::chained_craft_task(size.real_raw, size.chain, size.traps, 1, seed);
      const std::string name = std::to_string(size.real_raw) + "/" + std::to_string(seed);
      PlanOptions o;
      bool dead_end = false;
      o.progress = [&](const std::string& line) { dead_end = dead_end || line.find("EHC: dead end at goal distance") == 0; };
      const PlanResult r = plan_and_validate(test::kCraftDomain, task.problem(), o);
      ASSERT_EQ(r.status, PlanStatus::Solved) << name << ": " << r.message;
      EXPECT_EQ(r.search, "EHC") << name;
      EXPECT_FALSE(dead_end) << name;
      EXPECT_EQ(r.plan.size(), static_cast<size_t>(craft_optimal_length(task))) << name;
      ++tasks;
    }
  EXPECT_EQ(tasks, 24);
}

TEST(Planner, LazyFallbackFinishesWhereHillClimbingGivesUpOnChosenOnceItems) {
  // Issue 23's shape, hill-climbing giving up (6 choices, one real product, 5 traps of 5 raw
  // items): `ehc-lazy` goes on from its states and finds an optimal plan within a bound of states.
  const test::CraftTask task = test::craft_task(6, 0, 1, 5, 5, 3);
  PlanOptions o;
  o.mode = find_search("ehc-lazy")->mode;
  bool gave_up = false;
  o.progress = [&](const std::string& line) { gave_up = gave_up || line.find("enforced hill-climbing gave up") == 0; };
  const PlanResult r = plan_and_validate(test::kCraftDomain, task.problem(), o);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_TRUE(gave_up);
  EXPECT_EQ(r.search, "BFS");
  EXPECT_EQ(r.plan.size(), static_cast<size_t>(craft_optimal_length(task)));
  EXPECT_LE(r.evaluated_states, 3000);  // 2,299 when measured
}

TEST(Planner, ReportsTrivialAndUnsolvableGoals) {
  PlanResult trivial = plan_text(test::kCorridorDomain, test::corridor_problem("(at r1)"));
  EXPECT_EQ(trivial.status, PlanStatus::Solved);
  EXPECT_TRUE(trivial.plan.empty());
  PlanResult cut_off = plan_text(test::kCorridorDomain, test::corridor_problem("(at r4)"));
  EXPECT_EQ(cut_off.status, PlanStatus::Unsolvable);
  EXPECT_NE(cut_off.message.find("problem proven unsolvable"), std::string::npos);
  std::string problem;
  const std::string domain = toggles(4, problem);
  PlanResult exhausted = plan_text(domain, problem);
  EXPECT_EQ(exhausted.status, PlanStatus::Unsolvable);
  EXPECT_EQ(exhausted.search, "BFS");
}

TEST(Planner, ReportsProgressWhenTheGoalDistanceFallsAndWhenFallingBack) {
  std::vector<std::string> lines;
  PlanOptions o;
  o.goal_agenda = false;
  o.progress = [&](const std::string& line) { lines.push_back(line); };
  PlanResult r = plan_text(test::kBlocksDomain, test::kSussman, o);
  ASSERT_EQ(r.status, PlanStatus::Solved);
  ASSERT_GE(lines.size(), 2u);
  int previous = 1 << 30;
  for (const std::string& line : lines) {
    ASSERT_EQ(line.rfind("EHC: goal distance ", 0), 0u) << line;
    const int distance = std::stoi(line.substr(19));
    EXPECT_LT(distance, previous) << line;  // a line only when the best distance falls
    previous = distance;
  }
  EXPECT_EQ(lines[0].substr(0, 21), "EHC: goal distance 5 ");  // h of the initial state, hand-checked
  lines.clear();
  std::string problem;
  const std::string domain = toggles(3, problem);
  plan_text(domain, problem, o);
  bool fell_back = false, best_first = false;
  for (const std::string& line : lines) {
    fell_back = fell_back || line.find("enforced hill-climbing gave up") != std::string::npos;
    best_first = best_first || (fell_back && line.rfind("BFS: best goal distance ", 0) == 0);
  }
  EXPECT_TRUE(fell_back);
  EXPECT_TRUE(best_first);
}

TEST(Planner, StopsAtTheTimeLimit) {
  std::string problem;
  const std::string domain = toggles(40, problem);
  PlanOptions o;
  o.time_limit = 0.3;
  PlanResult r = plan_text(domain, problem, o);
  // 2^40 states: returning at all is the limit at work (how promptly: ff/bench/limits.py).
  EXPECT_EQ(r.status, PlanStatus::TimeLimit);
  EXPECT_EQ(r.message, "time limit of 0.3 s reached while searching");
  EXPECT_GT(r.evaluated_states, 0);
}

// One action with 60 parameters over 8 objects: 8^60 bindings to enumerate.
std::string wide_action_domain() {
  std::string params, pre;
  for (int i = 0; i < 60; ++i) {
    params += " ?v" + std::to_string(i);
    pre += " (o ?v" + std::to_string(i) + ")";
  }
  return "(define (domain wide) (:predicates (o ?x) (g)) (:action a :parameters (" + params + ") :precondition (and" + pre +
         ") :effect (g)))";
}
const std::string kWideProblem = "(define (problem w) (:domain wide) (:objects o1 o2 o3 o4 o5 o6 o7 o8)"
                                 " (:init (o o1) (o o2) (o o3) (o o4) (o o5) (o o6) (o o7) (o o8)) (:goal (g)))";

// A forall over 5 variables and 60 objects in the goal: 60^5 atoms.
std::string wide_goal_problem() {
  std::string objects;
  for (int i = 0; i < 60; ++i) objects += " x" + std::to_string(i);
  return "(define (problem f) (:domain fan) (:objects" + objects +
         ") (:init) (:goal (forall (?a ?b ?c ?d ?e) (r ?a ?b ?c ?d ?e))))";
}
const std::string kFanDomain = "(define (domain fan) (:requirements :adl) (:predicates (r ?a ?b ?c ?d ?e))"
                               " (:action set :parameters (?a ?b ?c ?d ?e) :precondition () :effect (r ?a ?b ?c ?d ?e)))";

double seconds_of(const PlanResult& r) { return r.parse_time + r.ground_time + r.search_time; }

TEST(Planner, TimeLimitCoversGrounding) {
  PlanOptions o;
  o.time_limit = 1;
  // 8^60 bindings: unbounded before (30 s, 4 GB); how promptly it stops: ff/bench/limits.py.
  PlanResult r = plan_text(wide_action_domain(), kWideProblem, o);
  EXPECT_EQ(r.status, PlanStatus::TimeLimit);
  EXPECT_EQ(r.message, "time limit of 1 s reached while grounding");
  EXPECT_EQ(r.search, "");
}

TEST(Planner, MemoryLimitCoversGrounding) {
  PlanOptions o;
  o.time_limit = 30;
  o.memory_limit_mb = 64;
  PlanResult r = plan_text(kFanDomain, wide_goal_problem(), o);
  EXPECT_EQ(r.status, PlanStatus::MemoryLimit) << r.message;
  EXPECT_EQ(r.message, "memory limit of 64 MiB reached while grounding");
  // And the same task under a time limit alone stops at it.
  PlanOptions t;
  t.time_limit = 1;
  t.memory_limit_mb = 0;
  EXPECT_EQ(plan_text(kFanDomain, wide_goal_problem(), t).status, PlanStatus::TimeLimit);
}

TEST(Planner, MemoryLimitCoversParsing) {
  std::string init;
  for (int i = 0; i < 200000; ++i) init += " (p a)";
  PlanOptions o;
  o.memory_limit_mb = 8;
  PlanResult r = plan_text("(define (domain d) (:predicates (p ?x)))",
                           "(define (problem q) (:domain d) (:objects a) (:init" + init + ") (:goal (p a)))", o);
  EXPECT_EQ(r.status, PlanStatus::MemoryLimit);
  EXPECT_EQ(r.message, "memory limit of 8 MiB reached while parsing");
}

TEST(Planner, HugeLimitsMeanNoLimit) {
  for (double limit : {1e10, 3e9, 9e9, 1e300, std::numeric_limits<double>::infinity()}) {
    PlanOptions o;
    o.time_limit = limit;
    o.memory_limit_mb = limit;
    PlanResult r = plan_text(test::kBlocksDomain, test::kSussman, o);
    EXPECT_EQ(r.status, PlanStatus::Solved) << limit << ": " << r.message;
  }
  PlanOptions nan;
  nan.time_limit = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(plan_text(test::kBlocksDomain, test::kSussman, nan).status, PlanStatus::Solved);
}

TEST(Planner, ADirectoryIsNotAnEmptyFile) {
  PlanResult r = plan_files(fs::temp_directory_path().string(), "/nonexistent/p.pddl");
  EXPECT_EQ(r.status, PlanStatus::InputError);
  EXPECT_NE(r.message.find("is a directory, not a PDDL file"), std::string::npos) << r.message;
}

TEST(Planner, InputErrorsComeBackAsMessages) {
  PlanResult r = plan_text(test::kBlocksDomain, "(define (problem p) (:domain blocks) (:objects a) (:init (ontable a)) (:goal (on a)))",
                           {}, "blocks.pddl", "bad.pddl");
  EXPECT_EQ(r.status, PlanStatus::InputError);
  EXPECT_EQ(r.message, "bad.pddl:1:78: predicate 'on' takes 2 argument(s), given 1");
  PlanResult missing = plan_files("/nonexistent/d.pddl", "/nonexistent/p.pddl");
  EXPECT_EQ(missing.status, PlanStatus::InputError);
  EXPECT_EQ(missing.message, "/nonexistent/d.pddl: cannot open file: No such file or directory");
}

TEST(Planner, IsReentrantAcrossProblems) {
  PlanResult first = plan_text(test::kBlocksDomain, test::kSussman);
  plan_text(test::kLiftDomain, test::kLiftProblem);
  PlanResult again = plan_text(test::kBlocksDomain, test::kSussman);
  EXPECT_EQ(first.plan, again.plan);
  EXPECT_EQ(first.evaluated_states, again.evaluated_states);
}

TEST(Validator, RejectsWrongPlansAndSimulatesConditionalEffects) {
  pddl::Task blocks = pddl::parse(test::kBlocksDomain, "d", test::kSussman, "p");
  EXPECT_FALSE(validate_plan(blocks, {"PICK-UP A"}).valid);  // c is on a
  EXPECT_EQ(validate_plan(blocks, {"unstack c a", "put-down c"}).message, "goal does not hold after the last step");
  EXPECT_NE(validate_plan(blocks, {"fly a"}).message.find("unknown action 'fly'"), std::string::npos);
  EXPECT_TRUE(validate_plan(blocks, {"unstack c a", "put-down c", "pick-up b", "stack b c", "pick-up a", "stack a b"}).valid);
  pddl::Task lift = pddl::parse(test::kLiftDomain, "d", test::kLiftProblem, "p");
  // p1 boards at f1, rides to f2 and alights while p2 boards there; both served at f0.
  EXPECT_TRUE(validate_plan(lift, {"go f0 f1", "stop f1", "go f1 f2", "stop f2", "go f2 f0", "stop f0"}).valid);
  EXPECT_FALSE(validate_plan(lift, {"go f0 f2", "stop f2", "go f2 f0", "stop f0"}).valid);  // p1 never boarded
}

// Every instance of the shared suite that the reference FF solves in under 0.5 s is solved here,
// and every plan re-simulates as valid. Skipped where the suite is absent (a user's machine).
TEST(BenchmarkSubset, QuickInstancesAreSolvedWithValidPlans) {
  const fs::path suite = fs::path(FLEXTAMP_SOURCE_DIR) / ".." / "shared" / "benchmarks" / "pddl";
  std::ifstream reference(suite / "ff-v2.3-reference.tsv");
  if (!reference) GTEST_SKIP() << "no benchmark suite at " << suite;
  std::string line;
  std::getline(reference, line);
  int checked = 0;
  while (std::getline(reference, line)) {
    std::istringstream row(line);
    std::string domain, instance, solved, seconds;
    std::getline(row, domain, '\t');
    std::getline(row, instance, '\t');
    std::getline(row, solved, '\t');
    std::getline(row, seconds, '\t');
    if (solved != "1" || std::stod(seconds) >= 0.5) continue;
    const std::string domain_file = (suite / domain / "domain.pddl").string(), problem_file = (suite / domain / instance).string();
    PlanOptions o;
    o.time_limit = 120;  // a safety net, not the speed target (docs/benchmarks.md): Zenotravel p20 takes 13 s idle, over 60 s under load
    PlanResult r = plan_files(domain_file, problem_file, o);
    ASSERT_EQ(r.status, PlanStatus::Solved) << domain << "/" << instance << ": " << r.message;
    Validation v = validate_plan(pddl::parse(pddl::read_file(domain_file), domain_file, pddl::read_file(problem_file), problem_file), r.plan);
    EXPECT_TRUE(v.valid) << domain << "/" << instance << ": " << v.message;
    ++checked;
  }
  EXPECT_EQ(checked, 379);
}

// A TAMP client excludes the ground actions it found geometrically infeasible: the plan goes
// another way, or there is none.
TEST(Planner, ExcludedGroundActionsAreNotUsed) {
  const std::string& domain = test::kRoadsDomain;
  const std::string& problem = test::kRoadsProblem;
  EXPECT_EQ(plan_and_validate(domain, problem).plan, std::vector<std::string>{"DRIVE A B"});
  PlanOptions o;
  o.excluded_actions = {"drive  a B"};  // any case and spacing
  const PlanResult around = plan_and_validate(domain, problem, o);
  EXPECT_EQ(around.plan, (std::vector<std::string>{"DRIVE A C", "DRIVE C B"}));
  o.excluded_actions = {"DRIVE A B", "DRIVE C B", "FLY A B"};
  const PlanResult none = plan_and_validate(domain, problem, o);
  EXPECT_EQ(none.status, PlanStatus::Unsolvable) << none.message;
  EXPECT_NE(std::find(none.warnings.begin(), none.warnings.end(), "no ground action 'FLY A B' to exclude"), none.warnings.end());
}

// Issue 25, item 2: a TAMP client allows only the ground actions its configuration binds; a replan
// takes a bound way round, or there is none. Names that are no ground action are no warning.
TEST(Planner, OnlyAllowedGroundActionsAreUsed) {
  const std::string& domain = test::kRoadsDomain;
  const std::string& problem = test::kRoadsProblem;
  PlanOptions o;
  o.allowed_actions = {"drive a c", "DRIVE  C B", "DRIVE B A", "FLY A B"};  // DRIVE A B is not bound
  const PlanResult around = plan_and_validate(domain, problem, o);
  EXPECT_EQ(around.plan, (std::vector<std::string>{"DRIVE A C", "DRIVE C B"})) << around.message;
  EXPECT_TRUE(around.warnings.empty()) << around.warnings.front();
  o.excluded_actions = {"DRIVE C B"};  // with exclusions: nothing bound is left
  const PlanResult none = plan_and_validate(domain, problem, o);
  EXPECT_EQ(none.status, PlanStatus::Unsolvable) << none.message;
  o = PlanOptions();
  o.allowed_actions = {"DRIVE A B", "DRIVE A C"};
  EXPECT_EQ(plan_and_validate(domain, problem, o).plan, std::vector<std::string>{"DRIVE A B"});
}

// Issue 24, item 5: names that match nothing give a few short warnings and a count, quickly.
TEST(Planner, ManyOrHugeExcludedNamesGiveAFewShortWarnings) {
  const std::string& domain = test::kRoadsDomain;
  const std::string& problem = test::kRoadsProblem;
  PlanOptions o;
  o.excluded_actions.push_back("FLY " + std::string(10'000'000, 'X') + "\x1b[2J");
  for (int i = 0; i < 200'000; ++i) o.excluded_actions.push_back("FLY A" + std::to_string(i));
  o.excluded_actions.push_back("FLY A7");  // twice: one warning at most
  const PlanResult r = plan_and_validate(domain, problem, o);
  EXPECT_EQ(r.plan, std::vector<std::string>{"DRIVE A B"});
  ASSERT_EQ(r.warnings.size(), 6u);
  for (const std::string& w : r.warnings) EXPECT_LT(w.size(), 200u) << w.substr(0, 200);
  EXPECT_EQ(r.warnings[0].rfind("no ground action 'FLY XXXXXXX", 0), 0u) << r.warnings[0].substr(0, 200);
  EXPECT_EQ(r.warnings[5], "199996 more excluded names match no ground action");
}

// Issue 20, item 2: a TAMP client replanning after a failure gives the steps it has done and the
// facts it learned along them; the search starts where they lead, and the plan is the rest.
TEST(Planner, APrefixIsAppliedBeforeTheSearchWithEachFactAfterItsStep) {
  const std::string& domain = test::kRoadsDomain;
  const std::string& problem = test::kRoadsProblem;
  PlanOptions o;
  o.prefix = {"drive a c"};
  EXPECT_EQ(plan_text(domain, problem, o).plan, std::vector<std::string>{"DRIVE C B"});
  // (at a) learned after the drive holds: the plan may drive from a; learned before it, the drive deleted it.
  o.excluded_actions = {"DRIVE C B"};
  o.facts = {{"(AT A)", 1}};
  const PlanResult from_a = plan_text(domain, problem, o);
  EXPECT_EQ(from_a.plan, std::vector<std::string>{"DRIVE A B"}) << from_a.message;
  o.facts = {{"(at a)", 0}};
  EXPECT_EQ(plan_text(domain, problem, o).status, PlanStatus::Unsolvable);
  // The plan is checked from the state the prefix reached: (at b) learned there is the goal.
  o.facts = {{"(at b)", 1}};
  const PlanResult done = plan_text(domain, problem, o);
  EXPECT_EQ(done.status, PlanStatus::Solved);
  EXPECT_TRUE(done.plan.empty());
}

TEST(Planner, APrefixThatDoesNotApplyOrAFactNotOfTheTaskIsAnInputError) {
  const std::string& domain = test::kRoadsDomain;
  const std::string& problem = test::kRoadsProblem;
  auto failed = [&](const std::vector<std::string>& prefix, const std::vector<PlanOptions::Fact>& facts) {
    PlanOptions o;
    o.prefix = prefix;
    o.facts = facts;
    const PlanResult r = plan_text(domain, problem, o);
    EXPECT_EQ(r.status, PlanStatus::InputError) << r.message;
    return r.message;
  };
  EXPECT_EQ(failed({"DRIVE A C", "DRIVE A B"}, {}), "prefix step 1 (DRIVE A B): precondition does not hold");
  EXPECT_EQ(failed({"FLY A B"}, {}), "prefix step 0 (FLY A B): unknown action 'fly'");
  EXPECT_EQ(failed({"DRIVE A"}, {}), "prefix step 0 (DRIVE A): expects 2 arguments, given 1");
  EXPECT_EQ(failed({}, {{"(at d)", 0}}), "facts[0]:1:5: undefined object or constant 'd'");
  EXPECT_EQ(failed({"DRIVE A C"}, {{"(at a)", 2}}), "a fact is to hold after 2 prefix steps, and the prefix has 1");
}

// The new initial state keeps the order of the atoms that still hold, new ones after them in the
// order they were added: the grounding and search see the task as the problem wrote it.
TEST(Validator, APrefixGivesTheStateItReachesInTheProblemsOrder) {
  pddl::Task t = pddl::parse(R"((define (domain roads) (:predicates (road ?a ?b) (at ?a) (seen ?a))
    (:action drive :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b)) :effect (and (at ?b) (seen ?b) (not (at ?a))))))",
                             "d", R"((define (problem p) (:domain roads) (:objects a b c)
    (:init (road c b) (at a) (road a c)) (:goal (at b))))", "p");
  apply_prefix(t, {"DRIVE A C"}, {{pddl::parse_atom("(seen a)", "fact", t), 0}});
  std::vector<std::string> init;
  for (const pddl::Atom& a : t.init) {
    std::string text = t.predicates[a.predicate].name;
    for (int o : a.args) text += " " + t.objects[o].name;
    init.push_back(text);
  }
  EXPECT_EQ(init, (std::vector<std::string>{"road c b", "road a c", "seen a", "at c", "seen c"}));
}
