#include <gtest/gtest.h>

#include <algorithm>
#include <ctime>
#include <malloc.h>
#include <memory>

#include "ff/pddl.h"
#include "ff/task.h"
#include "heuristic.h"
#include "mutex.h"
#include "pddl_fixtures.h"
#include "plan_improvement.h"
#include "search.h"

using namespace ff;

namespace {

struct Fixture {
  pddl::Task lifted;
  GroundTask task;
  std::vector<Word> init;
  Fixture(const std::string& domain, const std::string& problem)
      : lifted(pddl::parse(domain, "d", problem, "p")), task(ground(lifted)),
        init(initial_state(task, state_words(task.facts.size()))) {}
  std::string name(int action) const { return task.actions[action].name; }
};

}  // namespace

TEST(Heuristic, CorridorChainValueAndHelpfulActions) {
  Fixture f(test::kCorridorDomain, test::corridor_problem("(at r3)"));
  RelaxedPlanHeuristic h(f.task);
  Evaluation e;
  h.evaluate(f.init.data(), f.task.goal, {}, e);
  EXPECT_EQ(e.h, 2);  // move r1 r2, move r2 r3
  ASSERT_EQ(e.preferred.size(), 1u);
  EXPECT_EQ(f.name(e.preferred[0]), "MOVE R1 R2");
  ASSERT_EQ(e.applicable.size(), 1u);
}

namespace {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

size_t heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;  // small blocks in use + mmap'd blocks
}

}  // namespace

TEST(Heuristic, ManySingleFluentPreconditionActionsAreCheapToEvaluate) {
  // Issue 23, item 3: Satellite p33 (978,536 ground actions, nearly all turns of one fluent
  // precondition) ran out of 60 s at goal distance 94 of 483, 30 ms an evaluation, with each
  // unit's facts in three vectors of its own; with flat arrays, and the adds of single-precondition
  // units read per fact in one pass, it is solved in 4 s. Here 6 telescopes slew between 150
  // targets.
  const std::string problem = test::observatory_problem(6, 150, 60);
  const pddl::Task lifted = pddl::parse(test::kObservatoryDomain, "d", problem, "p");
  const double ground_start = thread_cpu_seconds();
  const GroundTask task = ground(lifted);
  const double ground_seconds = thread_cpu_seconds() - ground_start;
  const long slews = std::count_if(task.actions.begin(), task.actions.end(),
                                   [](const GroundAction& a) { return a.name.rfind("SLEW ", 0) == 0; });
  ASSERT_EQ(slews, 6 * 150 * 150);  // slewing to where it points is one too
  const std::vector<Word> init = initial_state(task, state_words(task.facts.size()));
  const size_t heap_start = heap_bytes();
  auto h = std::make_unique<RelaxedPlanHeuristic>(task);
  const double bytes_per_action = static_cast<double>(heap_bytes() - heap_start) / static_cast<double>(task.actions.size());
  // Flat: 64 bytes an action; with three vectors of its own per unit, 218.
  EXPECT_LT(bytes_per_action, 100) << "heuristic heap bytes per ground action";
  Evaluation e;
  const int evaluations = 300;
  const double start = thread_cpu_seconds();
  for (int i = 0; i < evaluations; ++i) h->evaluate(init.data(), task.goal, {}, e);
  const double evaluation_seconds = thread_cpu_seconds() - start;
  EXPECT_EQ(e.applicable.size(), 6u * 150 + 6);  // slews from where each points, power-on
  // 300 evaluations take 15 % of the CPU of grounding the task once; 70 % with flat arrays but a
  // counter per unit, 330 % with three vectors per unit. Measured against grounding in the same
  // thread, so that the machine's load cancels out.
  EXPECT_LT(evaluation_seconds, 0.4 * ground_seconds) << evaluations << " evaluations against grounding once";
  std::printf("observatory: grounding %.3f s, %d evaluations %.3f s, %.0f heuristic bytes per action\n", ground_seconds,
              evaluations, evaluation_seconds, bytes_per_action);
}

TEST(Heuristic, SussmanRelaxedPlanIsHandChecked) {
  Fixture f(test::kBlocksDomain, test::kSussman);
  RelaxedPlanHeuristic h(f.task);
  Evaluation e;
  h.evaluate(f.init.data(), f.task.goal, {}, e);
  // Relaxed plan: unstack c a (layer 0), pick-up b (0), stack b c (1), pick-up a (1), stack a b (2).
  // unstack c a deletes handempty only in reality: pick-up b also uses it in the relaxation.
  EXPECT_EQ(e.h, 5);
  std::vector<std::string> helpful;
  for (int a : e.preferred) helpful.push_back(f.name(a));
  std::sort(helpful.begin(), helpful.end());
  EXPECT_EQ(helpful, (std::vector<std::string>{"PICK-UP B", "UNSTACK C A"}));
}

TEST(Heuristic, HelpfulActionsHarmlessFirstThenSharingAnObjectWithThePreviousAction) {
  // c1 must shoot a where it points, and x; c2 must turn from b to y. Turning c1 away from a
  // deletes a precondition of the relaxed plan (shoot c1 a): it comes last.
  const std::string domain = R"((define (domain cameras) (:requirements :strips :typing) (:types cam dir)
    (:predicates (pointing ?c - cam ?d - dir) (can ?c - cam ?d - dir) (ready ?c - cam) (shot ?d - dir))
    (:action turn :parameters (?c - cam ?to ?from - dir) :precondition (pointing ?c ?from)
      :effect (and (pointing ?c ?to) (not (pointing ?c ?from))))
    (:action prepare :parameters (?c - cam) :precondition (and) :effect (ready ?c))
    (:action shoot :parameters (?c - cam ?d - dir) :precondition (and (can ?c ?d) (ready ?c) (pointing ?c ?d))
      :effect (shot ?d))))";
  const std::string problem = R"((define (problem p) (:domain cameras) (:objects c1 c2 - cam a b x y - dir)
    (:init (pointing c1 a) (pointing c2 b) (can c1 a) (can c1 x) (can c2 y) (ready c2))
    (:goal (and (shot a) (shot x) (shot y)))))";
  Fixture f(domain, problem);
  RelaxedPlanHeuristic h(f.task);
  HelpfulActionOrder order(f.task);
  auto helpful = [&](int previous_action) {
    Evaluation e;
    h.evaluate(f.init.data(), f.task.goal, {}, e);
    order.order(f.task.goal, previous_action, e);
    std::vector<std::string> names;
    for (int a : e.preferred) names.push_back(f.name(a));
    return names;
  };
  EXPECT_EQ(helpful(-1), (std::vector<std::string>{"TURN C2 Y B", "PREPARE C1", "TURN C1 X A"}));
  int prepare_c1 = -1;
  for (int a = 0; a < static_cast<int>(f.task.actions.size()); ++a)
    if (f.name(a) == "PREPARE C1") prepare_c1 = a;
  ASSERT_GE(prepare_c1, 0);
  EXPECT_EQ(helpful(prepare_c1), (std::vector<std::string>{"PREPARE C1", "TURN C2 Y B", "TURN C1 X A"}));
}

TEST(Heuristic, HelpfulActionsShareNoCounterValueWithThePreviousAction) {
  // Issue 23: r0 was just chosen, the level going from l2 to l1. Combining r0 with b0 shares r0
  // with that choice and comes first; choosing r1 shares only the level l1, a counter value, so
  // it is no continuation (else every choice would come before every combination).
  const test::CraftTask craft{2, 2, 1, 5, {{2, 0, 3}, {3, 1, 4}}, {4}};  // m0 = b0 + r0, m1 = m0 + r1
  Fixture f(test::kCraftDomain, craft.problem());
  auto action = [&](const std::string& name) {
    for (int a = 0; a < static_cast<int>(f.task.actions.size()); ++a)
      if (f.name(a) == name) return a;
    ADD_FAILURE() << name;
    return 0;
  };
  const int chose_r0 = action("CHOOSE R0 L1 L2");
  std::vector<Word> state(f.init.size());
  apply_action(f.task.actions[chose_r0], f.init.data(), state.data(), static_cast<int>(state.size()));
  RelaxedPlanHeuristic h(f.task);
  HelpfulActionOrder order(f.task);
  Evaluation e;
  h.evaluate(state.data(), f.task.goal, {}, e);
  order.order(f.task.goal, chose_r0, e);
  std::vector<std::string> names;
  for (int a : e.preferred) names.push_back(f.name(a));
  EXPECT_EQ(names, (std::vector<std::string>{"COMBINE B0 R0 M0", "CHOOSE R1 L0 L1"}));
}

TEST(Heuristic, HelpfulActionsAreOnlyThoseAddingAFirstLayerSubgoal) {
  // From r2 both moves apply; only r2 -> r3 adds the goal.
  const std::string problem = "(define (problem p) (:domain corridor) (:objects r1 r2 r3 - room)"
                              " (:init (at r2) (connected r1 r2) (connected r2 r1) (connected r2 r3)) (:goal (at r3)))";
  Fixture f(test::kCorridorDomain, problem);
  RelaxedPlanHeuristic h(f.task);
  Evaluation e;
  h.evaluate(f.init.data(), f.task.goal, {}, e);
  EXPECT_EQ(e.h, 1);
  EXPECT_EQ(e.applicable.size(), 2u);
  ASSERT_EQ(e.preferred.size(), 1u);
  EXPECT_EQ(f.name(e.preferred[0]), "MOVE R2 R3");
}

TEST(Heuristic, RelaxedPlanTakesTheAchieverOfSmallestDifficulty) {
  // g1 and g2 each have a cheap achiever (needs p) and a dear one (needs p and q), the dear one
  // first for g1 and last for g2, so no fixed achiever order gives the right value.
  const std::string domain = R"((define (domain achievers) (:predicates (s) (p) (q) (g1) (g2))
    (:action make-p :parameters () :precondition (s) :effect (p))
    (:action make-q :parameters () :precondition (s) :effect (q))
    (:action dear1 :parameters () :precondition (and (p) (q)) :effect (g1))
    (:action cheap1 :parameters () :precondition (p) :effect (g1))
    (:action cheap2 :parameters () :precondition (p) :effect (g2))
    (:action dear2 :parameters () :precondition (and (p) (q)) :effect (g2))))";
  Fixture f(domain, "(define (problem x) (:domain achievers) (:init (s)) (:goal (and (g1) (g2))))");
  RelaxedPlanHeuristic h(f.task);
  Evaluation e;
  h.evaluate(f.init.data(), f.task.goal, {}, e);
  EXPECT_EQ(e.h, 3);  // make-p, cheap1, cheap2
  ASSERT_EQ(e.preferred.size(), 1u);
  EXPECT_EQ(f.name(e.preferred[0]), "MAKE-P");
}

TEST(Heuristic, DeadEndStateHasInfiniteValueAndNoPreferredActions) {
  // A one-way door: once through, the key is out of reach.
  const std::string domain = R"((define (domain door) (:predicates (in-a) (in-b) (has-key))
    (:action go :parameters () :precondition (in-a) :effect (and (in-b) (not (in-a))))
    (:action take :parameters () :precondition (in-a) :effect (has-key))))";
  Fixture f(domain, "(define (problem p) (:domain door) (:init (in-a)) (:goal (and (has-key) (in-b))))");
  RelaxedPlanHeuristic h(f.task);
  Evaluation e;
  h.evaluate(f.init.data(), f.task.goal, {}, e);
  EXPECT_EQ(e.h, 2);
  int go = -1;
  for (int a = 0; a < static_cast<int>(f.task.actions.size()); ++a)
    if (f.name(a) == "GO") go = a;
  ASSERT_GE(go, 0);
  std::vector<Word> through(f.init.size());
  apply_action(f.task.actions[go], f.init.data(), through.data(), static_cast<int>(through.size()));
  h.evaluate(through.data(), f.task.goal, {}, e);
  EXPECT_EQ(e.h, Evaluation::kInfinity);
  EXPECT_TRUE(e.preferred.empty());
  // Enforced hill-climbing must not step into it: it takes the key first.
  const Deadline none(0);
  SearchResult r = enforced_hill_climbing(f.task, h, {f.task.goal}, none);
  ASSERT_EQ(r.status, SearchResult::Status::Solved);
  ASSERT_EQ(r.plan.size(), 2u);
  EXPECT_EQ(f.name(r.plan[0]), "TAKE");
}

namespace {
std::vector<std::string> names(const Fixture& f, const std::vector<int>& actions) {
  std::vector<std::string> out;
  for (int a : actions) out.push_back(f.name(a));
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(Heuristic, AnActionSplitFromADisjunctionIsHelpfulThroughWhicheverDisjunctHolds) {
  // enter needs (or (not (locked)) (key)): two ground actions ENTER. Whichever disjunct holds,
  // ENTER is helpful and h is 1; with both, both copies are.
  const std::string domain = R"((define (domain door) (:requirements :adl)
    (:predicates (locked) (key) (inside) (noise))
    (:action enter :parameters () :precondition (or (not (locked)) (key)) :effect (inside))
    (:action knock :parameters () :precondition () :effect (noise))
    (:action lock :parameters () :precondition () :effect (locked))
    (:action fetch :parameters () :precondition () :effect (key))))";
  for (const std::string& init : std::vector<std::string>{"", "(locked) (key)", "(key)"}) {
    Fixture f(domain, "(define (problem p) (:domain door) (:init " + init + ") (:goal (inside)))");
    ASSERT_EQ(std::count_if(f.task.actions.begin(), f.task.actions.end(), [](const GroundAction& a) { return a.name == "ENTER"; }), 2);
    RelaxedPlanHeuristic h(f.task);
    Evaluation e;
    h.evaluate(f.init.data(), f.task.goal, {}, e);
    EXPECT_EQ(e.h, 1) << init;
    const size_t copies_applicable = init == "(key)" ? 2 : 1;
    EXPECT_EQ(names(f, e.preferred), std::vector<std::string>(copies_applicable, "ENTER")) << init;
  }
  // Locked without the key: no copy applies; the relaxed plan fetches the key first.
  Fixture f(domain, "(define (problem p) (:domain door) (:init (locked)) (:goal (inside)))");
  RelaxedPlanHeuristic h(f.task);
  Evaluation e;
  h.evaluate(f.init.data(), f.task.goal, {}, e);
  EXPECT_EQ(e.h, 2);
  EXPECT_EQ(names(f, e.preferred), std::vector<std::string>{"FETCH"});
}

TEST(Heuristic, AComplementaryAtomIsAchievedByTheActionsDeletingItsAtom) {
  // finish needs (not (on)) and (ready), with (on) true: the relaxed plan must turn the switch off
  // to reach (NOT (ON)); and (ON) itself, needed by prepare, must still count as true.
  const std::string domain = R"((define (domain switch) (:requirements :negative-preconditions)
    (:predicates (on) (ready) (done))
    (:action off :parameters () :precondition (on) :effect (not (on)))
    (:action switch-on :parameters () :precondition (not (on)) :effect (on))
    (:action prepare :parameters () :precondition (on) :effect (ready))
    (:action finish :parameters () :precondition (and (not (on)) (ready)) :effect (done))))";
  Fixture f(domain, "(define (problem p) (:domain switch) (:init (on)) (:goal (done)))");
  RelaxedPlanHeuristic h(f.task);
  Evaluation e;
  h.evaluate(f.init.data(), f.task.goal, {}, e);
  EXPECT_EQ(e.h, 3);  // off, prepare, finish
  EXPECT_EQ(names(f, e.preferred), (std::vector<std::string>{"OFF", "PREPARE"}));
  const Deadline none(0);
  SearchResult r = enforced_hill_climbing(f.task, h, {f.task.goal}, none);
  ASSERT_EQ(r.status, SearchResult::Status::Solved);
  EXPECT_EQ(names(f, r.plan), (std::vector<std::string>{"FINISH", "OFF", "PREPARE"}));
}

TEST(Heuristic, GoalStateIsZeroAndAGoalNoActionReachesIsFalse) {
  Fixture f(test::kCorridorDomain, test::corridor_problem("(at r1)"));
  RelaxedPlanHeuristic h(f.task);
  Evaluation e;
  h.evaluate(f.init.data(), f.task.goal, {}, e);
  EXPECT_EQ(e.h, 0);
  // A one-way door: once through, the key room is unreachable.
  const std::string domain = R"((define (domain door) (:predicates (in-a) (in-b) (has-key))
    (:action go :parameters () :precondition (in-a) :effect (and (in-b) (not (in-a))))
    (:action take :parameters () :precondition (in-a) :effect (has-key))))";
  Fixture g(domain, "(define (problem p) (:domain door) (:init (in-b)) (:goal (has-key)))");
  EXPECT_EQ(g.task.goal_status, GroundTask::GoalStatus::TriviallyFalse);
}

TEST(Search, EnforcedHillClimbingAndBestFirstSolveSussman) {
  Fixture f(test::kBlocksDomain, test::kSussman);
  RelaxedPlanHeuristic h(f.task);
  const Deadline none(0);
  SearchResult ehc = enforced_hill_climbing(f.task, h, goal_agenda(f.task, h, none), none);
  SearchResult greedy = best_first(f.task, h, {}, none);
  BestFirstSettings weighted;
  weighted.heuristic_weight = 10;
  SearchResult wbfs = best_first(f.task, h, weighted, none);
  BestFirstSettings lazy;
  lazy.duplicates_at_expansion = true;
  SearchResult lazy_greedy = best_first(f.task, h, lazy, none);
  for (const SearchResult* r : {&ehc, &greedy, &wbfs, &lazy_greedy}) {
    ASSERT_EQ(r->status, SearchResult::Status::Solved);
    std::vector<Word> s = f.init, next(s.size());
    for (int a : r->plan) {
      ASSERT_TRUE(holds_all(s.data(), f.task.actions[a].pre)) << f.name(a);
      apply_action(f.task.actions[a], s.data(), next.data(), static_cast<int>(s.size()));
      s.swap(next);
    }
    EXPECT_TRUE(holds_all(s.data(), f.task.goal));
    EXPECT_GE(r->plan.size(), 6u);  // the optimal plan has 6 steps
  }
}

int fact(const GroundTask& task, const std::string& name) {
  auto it = std::find(task.facts.begin(), task.facts.end(), name);
  return it == task.facts.end() ? -1 : static_cast<int>(it - task.facts.begin());
}

TEST(Mutex, BlocksPairsNoStateHoldsTogetherAndNoOthers) {
  const std::string problem = R"((define (problem three) (:domain blocks) (:objects a b c)
    (:init (clear a) (on a b) (on b c) (ontable c) (handempty)) (:goal (and (on c a) (on b c)))))";
  Fixture f(test::kBlocksDomain, problem);
  const MutexPairs m(f.task, Deadline(0));
  ASSERT_TRUE(m.known());
  auto mutex = [&](const char* p, const char* q) { return m.mutex(fact(f.task, p), fact(f.task, q)); };
  EXPECT_TRUE(mutex("(ON A B)", "(ON C B)"));  // one block on b
  EXPECT_TRUE(mutex("(ON C B)", "(ON A B)"));
  EXPECT_TRUE(mutex("(ON A B)", "(ON A C)"));  // a on one block
  EXPECT_TRUE(mutex("(HOLDING A)", "(HANDEMPTY)"));
  EXPECT_TRUE(mutex("(HOLDING A)", "(HOLDING B)"));
  EXPECT_TRUE(mutex("(CLEAR B)", "(ON A B)"));
  EXPECT_TRUE(mutex("(ON A B)", "(ON B A)"));
  EXPECT_FALSE(mutex("(ON A B)", "(ON B C)"));  // both initially true
  EXPECT_FALSE(mutex("(ON C A)", "(ON B C)"));  // the goal
  EXPECT_FALSE(mutex("(HOLDING A)", "(CLEAR B)"));
  EXPECT_EQ(m.mutex_with(fact(f.task, "(HANDEMPTY)")).size(), 3u);  // holding a, b or c
  const MutexPairs none(f.task, Deadline(0), f.task.facts.size() - 1);
  EXPECT_FALSE(none.known());
  EXPECT_FALSE(none.mutex(fact(f.task, "(HOLDING A)"), fact(f.task, "(HANDEMPTY)")));
}

TEST(Mutex, AnAtomAndItsComplementAreMutexWhenAnActionSetsTheComplementFromTheAtom) {
  // off adds (p) when (q) and deletes it otherwise: its effects both add and delete (p), so the
  // complement (not (p)) is set from (p) after them; effect by effect, the pair looked breakable.
  const std::string domain = R"((define (domain flip) (:requirements :adl) (:predicates (p) (q) (g) (h))
    (:action on :parameters () :effect (p))
    (:action off :parameters () :effect (and (when (q) (p)) (not (p))))
    (:action set-q :parameters () :effect (q))
    (:action mid :parameters () :precondition (p) :effect (h))
    (:action fin :parameters () :precondition (and (not (p)) (h)) :effect (g))))";
  Fixture f(domain, "(define (problem x) (:domain flip) (:init) (:goal (g)))");
  const MutexPairs m(f.task, Deadline(0));
  EXPECT_TRUE(m.mutex(fact(f.task, "(P)"), fact(f.task, "(NOT (P))")));
  EXPECT_FALSE(m.mutex(fact(f.task, "(P)"), fact(f.task, "(Q)")));
}

// Every state reachable from the initial one, by breadth-first search over the ground actions.
std::vector<std::vector<Word>> reachable_states(const GroundTask& task) {
  const int words = state_words(task.facts.size());
  StateRegistry registry(static_cast<int>(task.facts.size()));
  bool is_new;
  registry.insert(initial_state(task, words).data(), is_new);
  std::vector<Word> next(words);
  for (size_t id = 0; id < registry.size(); ++id)
    for (const GroundAction& a : task.actions) {
      if (!holds_all(registry.get(static_cast<int>(id)), a.pre)) continue;
      apply_action(a, registry.get(static_cast<int>(id)), next.data(), words);
      registry.insert(next.data(), is_new);
    }
  std::vector<std::vector<Word>> states;
  for (size_t id = 0; id < registry.size(); ++id)
    states.emplace_back(registry.get(static_cast<int>(id)), registry.get(static_cast<int>(id)) + words);
  return states;
}

TEST(Mutex, NoReachableStateHoldsAMutexPair) {
  // Exhaustively, on tasks with conditional effects, complements and many pairs.
  const std::string flip = R"((define (domain flip) (:requirements :adl) (:predicates (p) (q) (r) (g))
    (:action on :parameters () :precondition (not (r)) :effect (and (p) (when (q) (r))))
    (:action off :parameters () :effect (and (when (q) (p)) (not (p)) (when (p) (not (q)))))
    (:action set-q :parameters () :precondition (not (p)) :effect (q))
    (:action fin :parameters () :precondition (and (not (p)) (r) (not (q))) :effect (g))))";
  const std::vector<std::pair<std::string, std::string>> tasks = {
      {test::kBlocksDomain, R"((define (problem four) (:domain blocks) (:objects a b c d)
        (:init (clear a) (on a b) (on b c) (ontable c) (clear d) (ontable d) (handempty)) (:goal (and (on d a) (on c d)))))"},
      {flip, "(define (problem x) (:domain flip) (:init) (:goal (g)))"},
      {test::kLiftDomain, test::kLiftProblem},
      {test::kCorridorAdlDomain, test::corridor_adl_problem(3, 2)}};
  for (const auto& [domain, problem] : tasks) {
    Fixture f(domain, problem);
    const MutexPairs m(f.task, Deadline(0));
    const std::vector<std::vector<Word>> states = reachable_states(f.task);
    int pairs = 0;
    for (int p = 0; p < static_cast<int>(f.task.facts.size()); ++p)
      for (int q : m.mutex_with(p)) {
        ++pairs;
        for (const std::vector<Word>& s : states)
          ASSERT_FALSE(has_fact(s.data(), p) && has_fact(s.data(), q)) << f.task.facts[p] << " " << f.task.facts[q];
      }
    EXPECT_GT(pairs, 0) << problem;
  }
}

TEST(Search, GoalAgendaOrdersATowerBottomUpOverAnotherTower) {
  // IPC Blocksworld 7-0: the goal tower e-f-c-b-d-g-a is built from the tower d-c-f-a-b-g-e. Once
  // (on c f) holds, f cannot be held without unstacking c (f held, f clear and any block on f are
  // mutex with it): (on f e) before (on c f), and so on up the tower. Taking the initial state as
  // the state once a goal holds instead left e unmovable under a block and ordered two goals
  // each before the other (two entries, and enforced hill-climbing gave up).
  const std::string problem = R"((define (problem seven) (:domain blocks) (:objects c f a b g d e)
    (:init (clear e) (ontable d) (on e g) (on g b) (on b a) (on a f) (on f c) (on c d) (handempty))
    (:goal (and (on a g) (on g d) (on d b) (on b c) (on c f) (on f e)))))";
  Fixture f(test::kBlocksDomain, problem);
  RelaxedPlanHeuristic h(f.task);
  std::vector<std::vector<int>> agenda = goal_agenda(f.task, h, Deadline(0));
  ASSERT_EQ(agenda.size(), 6u);
  const char* bottom_up[] = {"(ON F E)", "(ON C F)", "(ON B C)", "(ON D B)", "(ON G D)", "(ON A G)"};
  for (size_t i = 0; i < agenda.size(); ++i) {
    ASSERT_EQ(agenda[i].size(), i + 1);
    EXPECT_NE(std::find(agenda[i].begin(), agenda[i].end(), fact(f.task, bottom_up[i])), agenda[i].end()) << i;
  }
  SearchResult ehc = enforced_hill_climbing(f.task, h, agenda, Deadline(0));
  EXPECT_EQ(ehc.status, SearchResult::Status::Solved);
  EXPECT_LT(h.evaluations(), 60);  // FF-v2.3: 26 states
}

TEST(Search, GoalAgendaOrdersATowerBottomUp) {
  // Goal tower a on b on c on d from all on the table: (on c d) before (on b c) before (on a b).
  const std::string problem = R"((define (problem tower) (:domain blocks) (:objects a b c d)
    (:init (clear a) (clear b) (clear c) (clear d) (ontable a) (ontable b) (ontable c) (ontable d) (handempty))
    (:goal (and (on a b) (on b c) (on c d)))))";
  Fixture f(test::kBlocksDomain, problem);
  RelaxedPlanHeuristic h(f.task);
  std::vector<std::vector<int>> agenda = goal_agenda(f.task, h, Deadline(0));
  ASSERT_EQ(agenda.size(), 3u);
  EXPECT_EQ(f.task.facts[agenda[0][0]], "(ON C D)");
  EXPECT_EQ(agenda[2].size(), 3u);
  // One reachability analysis per goal over all actions (a minute on Satellite p33's 978,536):
  // the deadline is looked at before each.
  EXPECT_THROW(goal_agenda(f.task, h, Deadline(1e-9)), LimitReached);
}

TEST(Search, BestFirstProvesUnsolvableWhenTheRelaxationCannot) {
  // One key opens one of two doors; both must be open. Relaxed solvable, really not.
  const std::string domain = R"((define (domain doors) (:predicates (key) (open ?d))
    (:action unlock :parameters (?d) :precondition (key) :effect (and (open ?d) (not (key))))))";
  Fixture f(domain, "(define (problem p) (:domain doors) (:objects d1 d2) (:init (key)) (:goal (and (open d1) (open d2))))");
  RelaxedPlanHeuristic h(f.task);
  Evaluation e;
  h.evaluate(f.init.data(), f.task.goal, {}, e);
  EXPECT_EQ(e.h, 2);
  const Deadline none(0);
  EXPECT_EQ(enforced_hill_climbing(f.task, h, {f.task.goal}, none).status, SearchResult::Status::GaveUp);
  EXPECT_EQ(best_first(f.task, h, {}, none).status, SearchResult::Status::Unsolvable);
  BestFirstSettings lazy;
  lazy.duplicates_at_expansion = true;
  EXPECT_EQ(best_first(f.task, h, lazy, none).status, SearchResult::Status::Unsolvable);
}

TEST(Search, BestFirstGoesOnFromTheStatesOfItsStartPlanAndStaysComplete) {
  // Two ways from r1 to r4: the search goes on from where the start plan led, whichever way it
  // would have taken alone; duplicates dropped when generated or when expanded alike.
  const std::string problem = "(define (problem p) (:domain corridor) (:objects r1 r2 r3 r4 - room)"
                              " (:init (at r1) (connected r1 r2) (connected r1 r3) (connected r2 r4) (connected r3 r4)) (:goal (at r4)))";
  Fixture f(test::kCorridorDomain, problem);
  RelaxedPlanHeuristic h(f.task);
  const Deadline none(0);
  // A start plan into a dead end (through the one-way door without the key): the search goes on
  // from the initial state.
  const std::string door = R"((define (domain door) (:predicates (in-a) (in-b) (has-key))
    (:action go :parameters () :precondition (in-a) :effect (and (in-b) (not (in-a))))
    (:action take :parameters () :precondition (in-a) :effect (has-key))))";
  Fixture g(door, "(define (problem p) (:domain door) (:init (in-a)) (:goal (and (has-key) (in-b))))");
  RelaxedPlanHeuristic hg(g.task);
  for (bool at_expansion : {false, true}) {
    SCOPED_TRACE(at_expansion ? "duplicates at expansion" : "duplicates at generation");
    BestFirstSettings alone_settings;
    alone_settings.duplicates_at_expansion = at_expansion;
    const SearchResult alone = best_first(f.task, h, alone_settings, none);
    ASSERT_EQ(alone.status, SearchResult::Status::Solved);
    ASSERT_EQ(alone.plan.size(), 2u);
    const std::string other_way = f.name(alone.plan[0]) == "MOVE R1 R2" ? "MOVE R1 R3" : "MOVE R1 R2";
    BestFirstSettings from_plan = alone_settings;
    for (int a = 0; a < static_cast<int>(f.task.actions.size()); ++a)
      if (f.name(a) == other_way) from_plan.start_plan = {a};
    ASSERT_EQ(from_plan.start_plan.size(), 1u);
    const SearchResult continued = best_first(f.task, h, from_plan, none);
    ASSERT_EQ(continued.status, SearchResult::Status::Solved);
    ASSERT_EQ(continued.plan.size(), 2u);
    EXPECT_EQ(f.name(continued.plan[0]), other_way);
    BestFirstSettings through_door = alone_settings;
    for (int a = 0; a < static_cast<int>(g.task.actions.size()); ++a)
      if (g.name(a) == "GO") through_door.start_plan = {a};
    ASSERT_EQ(through_door.start_plan.size(), 1u);
    const SearchResult around = best_first(g.task, hg, through_door, none);
    ASSERT_EQ(around.status, SearchResult::Status::Solved);
    EXPECT_EQ(names(g, around.plan), (std::vector<std::string>{"GO", "TAKE"}));
    EXPECT_EQ(g.name(around.plan[0]), "TAKE");
  }
}

TEST(PlanImprovement, LoopsCutAndRunsShortcut) {
  // A lift going between any two floors.
  const std::string domain = R"((define (domain lift) (:requirements :strips)
    (:predicates (at ?f) (floor ?f))
    (:action move :parameters (?from ?to) :precondition (and (floor ?from) (floor ?to) (at ?from))
      :effect (and (at ?to) (not (at ?from))))))";
  const std::string problem = R"((define (problem p) (:domain lift) (:objects f0 f1 f2 f3)
    (:init (floor f0) (floor f1) (floor f2) (floor f3) (at f0)) (:goal (at f3))))";
  Fixture f(domain, problem);
  auto action = [&](const std::string& name) {
    for (int a = 0; a < static_cast<int>(f.task.actions.size()); ++a)
      if (f.name(a) == name) return a;
    ADD_FAILURE() << "no action " << name;
    return 0;
  };
  auto improved = [&](const std::vector<std::string>& names) {
    std::vector<int> plan;
    for (const std::string& n : names) plan.push_back(action(n));
    std::vector<std::string> out;
    for (int a : improve_plan(f.task, plan)) out.push_back(f.name(a));
    return out;
  };
  // A loop: f0 -> f1 -> f0.
  EXPECT_EQ(improved({"MOVE F0 F1", "MOVE F1 F0", "MOVE F0 F3"}), (std::vector<std::string>{"MOVE F0 F3"}));
  // A run of moves reaching the state one move reaches; action elimination alone cannot shorten it.
  EXPECT_EQ(improved({"MOVE F0 F1", "MOVE F1 F2", "MOVE F2 F3"}), (std::vector<std::string>{"MOVE F0 F3"}));
}
