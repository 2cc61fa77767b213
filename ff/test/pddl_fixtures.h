// Small PDDL tasks with hand-checked properties, shared by the task planner's tests.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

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

// Three places, roads a->b, a->c and c->b: one drive to b, or two around.
inline const std::string kRoadsDomain = R"((define (domain roads) (:predicates (road ?a ?b) (at ?a))
    (:action drive :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b)) :effect (and (at ?b) (not (at ?a))))))";
inline const std::string kRoadsProblem = R"((define (problem p) (:domain roads) (:objects a b c)
    (:init (at a) (road a b) (road a c) (road c b)) (:goal (at b))))";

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


// Compiled ADL in the shape of issue 23: an item is chosen at most once ((not (chosen ?x)) in the
// precondition, (chosen ?x) in the effect) and each choice steps a counter down ((num ?l2)
// (next ?l1 ?l2) -> (num ?l1), not (num ?l2)), so only a few items can be chosen; combine makes an
// item of two available ones and deletes them; the goal is a disjunction of products (compiled to
// a goal atom). The relaxation sees neither the counter (a level once reached stays) nor that an
// item is consumed: a product needing one item twice, or more items than can be chosen, looks
// reachable.
inline const std::string kCraftDomain = R"(
(define (domain craft) (:requirements :adl :typing)
 (:types item level)
 (:predicates (raw ?x - item) (chosen ?x - item) (available ?x - item)
              (num ?l - level) (next ?l1 ?l2 - level) (recipe ?a ?b ?c - item))
 (:action choose :parameters (?x - item ?l1 ?l2 - level)
   :precondition (and (raw ?x) (not (chosen ?x)) (num ?l2) (next ?l1 ?l2))
   :effect (and (chosen ?x) (available ?x) (num ?l1) (not (num ?l2))))
 (:action combine :parameters (?a ?b ?c - item)
   :precondition (and (recipe ?a ?b ?c) (available ?a) (available ?b))
   :effect (and (available ?c) (not (available ?a)) (not (available ?b)))))
)";

struct CraftTask {
  struct Recipe { int a, b, c; };
  int choices = 0;              // how many raw items can be chosen (levels l0..l<choices>)
  int raw = 0, base = 0;        // items 0..raw-1 are raw (r<i>), then base items (b<i>, available initially)
  int items = 0;                // then made items (m<i>)
  std::vector<Recipe> recipes;
  std::vector<int> products;    // the goal: any one of them available

  std::string item(int i) const {
    if (i < raw) return "r" + std::to_string(i);
    if (i < raw + base) return "b" + std::to_string(i - raw);
    return "m" + std::to_string(i - raw - base);
  }
  std::string problem() const {
    std::string objects, init = "(num l" + std::to_string(choices) + ")", goal;
    for (int i = 0; i < items; ++i) objects += " " + item(i);
    objects += " - item";
    for (int l = 0; l <= choices; ++l) objects += " l" + std::to_string(l);
    for (int l = 0; l < choices; ++l) init += " (next l" + std::to_string(l) + " l" + std::to_string(l + 1) + ")";
    for (int i = 0; i < raw; ++i) init += " (raw " + item(i) + ")";
    for (int i = raw; i < raw + base; ++i) init += " (available " + item(i) + ")";
    for (const Recipe& r : recipes) init += " (recipe " + item(r.a) + " " + item(r.b) + " " + item(r.c) + ")";
    for (int p : products) goal += " (available " + item(p) + ")";
    return "(define (problem craft) (:domain craft) (:objects" + objects + " - level) (:init " + init + ") (:goal (or" + goal +
           ")))";
  }
};

// Deterministic in its seed: the fixtures' random choices.
struct FixtureRandom {
  unsigned long long state;
  explicit FixtureRandom(unsigned seed) : state(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  int next(int n) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((state >> 33) % static_cast<unsigned long long>(n));
  }
  std::vector<int> sample(int from, int count, int n) {  // count distinct items of from..from+n-1
    std::vector<int> pool(n);
    for (int i = 0; i < n; ++i) pool[i] = from + i;
    for (int i = 0; i < count; ++i) std::swap(pool[i], pool[i + next(n - i)]);
    pool.resize(count);
    return pool;
  }
};

// 2 * choices raw items and 4 base items; `real` products each of choices - slack distinct raw
// items and up to 3 base items, and `traps` products of trap_raw raw items one of which is needed
// twice (unreachable, but relaxed as cheap), each made by combining its inputs pairwise in a random
// order. Deterministic in seed.
inline CraftTask craft_task(int choices, int slack, int real, int traps, int trap_raw, unsigned seed) {
  CraftTask t;
  t.choices = choices;
  t.raw = 2 * choices;
  t.base = 4;
  t.items = t.raw + t.base;
  FixtureRandom random(seed);
  auto take = [&](std::vector<int>& inputs) {
    const int i = random.next(static_cast<int>(inputs.size())), item = inputs[i];
    inputs.erase(inputs.begin() + i);
    return item;
  };
  auto make = [&](std::vector<int> inputs) {  // distinct inputs
    while (inputs.size() > 1) {
      const int a = take(inputs), b = take(inputs);
      t.recipes.push_back({a, b, t.items});
      inputs.push_back(t.items++);
    }
    return inputs[0];
  };
  for (int i = 0; i < real; ++i) {
    std::vector<int> inputs = random.sample(0, choices - slack, t.raw), extra = random.sample(t.raw, random.next(4), t.base);
    inputs.insert(inputs.end(), extra.begin(), extra.end());
    t.products.push_back(make(inputs));
  }
  for (int i = 0; i < traps; ++i) {
    std::vector<int> inputs = random.sample(0, trap_raw, t.raw);
    const int twice = inputs.back();
    inputs.pop_back();
    std::vector<int> left(inputs.begin(), inputs.begin() + inputs.size() / 2), right(inputs.begin() + inputs.size() / 2, inputs.end());
    left.push_back(twice);
    right.push_back(twice);
    t.recipes.push_back({make(left), make(right), t.items});
    t.products.push_back(t.items++);
  }
  return t;
}

// Issue 23, item 1: a workshop whose one real product joins a chain of `chain` base items with a
// balanced tree of `real_raw` raw items (real_raw + slack choices), and whose `traps` products each
// chain some of those raw items with a raw item needed twice. The chain is longer than the tree is
// deep, so it sets the real product's layer in the relaxed planning graph; a trap starts at that
// layer (listed after the real product, so the relaxed plan heads for the real one) and gets
// shallower as its shared items are chosen. Combining the chain as hill-climbing goes keeps the
// relaxed plan on the real product, and combining a chosen item into it takes it from the traps;
// choosing every item first lets the relaxed plan turn to a trap, which takes the spare choices.
inline CraftTask chained_craft_task(int real_raw, int chain, int traps, int slack, unsigned seed) {
  CraftTask t;
  t.choices = real_raw + slack;
  t.raw = 2 * real_raw;
  t.base = chain;
  t.items = t.raw + t.base;
  FixtureRandom random(seed);
  auto combine = [&](int a, int b) {
    t.recipes.push_back({a, b, t.items});
    return t.items++;
  };
  auto in_chain = [&](const std::vector<int>& inputs) {
    int made = inputs[0];
    for (size_t i = 1; i < inputs.size(); ++i) made = combine(made, inputs[i]);
    return made;
  };
  auto in_tree = [&](std::vector<int> inputs) {  // pairwise, level by level
    while (inputs.size() > 1) {
      std::vector<int> level;
      for (size_t i = 0; i + 1 < inputs.size(); i += 2) level.push_back(combine(inputs[i], inputs[i + 1]));
      if (inputs.size() % 2) level.push_back(inputs.back());
      inputs = level;
    }
    return inputs[0];
  };
  const std::vector<int> real = random.sample(0, real_raw, t.raw);
  const int chained = in_chain(random.sample(t.raw, chain, t.base));
  t.products.push_back(combine(chained, in_tree(real)));
  // The real product's layer: one past the chain's (chain - 1 combines) or the tree's (one choice,
  // then ceil(log2 real_raw) combines), whichever is deeper. A trap of k shared items and its
  // doubled one: one choice, k combines in the chain, one with the doubled item: k + 2 layers.
  int tree_depth = 0;
  while ((1 << tree_depth) < real_raw) ++tree_depth;
  const int layer = std::max(chain - 1, 1 + tree_depth) + 1;
  const int shared = std::max(1, std::min(real_raw, layer - 2));
  for (int i = 0; i < traps; ++i) {
    std::vector<int> others;
    for (int x = 0; x < t.raw; ++x)
      if (std::find(real.begin(), real.end(), x) == real.end()) others.push_back(x);
    const int twice = others[random.next(static_cast<int>(others.size()))];
    std::vector<int> inputs;
    for (int k : random.sample(0, shared, real_raw)) inputs.push_back(real[k]);
    inputs.push_back(twice);
    t.products.push_back(combine(in_chain(inputs), twice));
  }
  return t;
}

// Telescopes slewing between any two of many targets (issue 23, item 3: Satellite p33's shape, 15
// satellites turning between 255 directions, 975,375 of its 978,536 ground actions): each
// telescope has one camera, powered on and calibrated on its own target, that images in one of
// two bands. Nearly all ground actions are slews, each with the one fluent precondition of
// pointing where it slews from.
inline const std::string kObservatoryDomain = R"(
(define (domain observatory) (:requirements :strips :typing)
 (:types telescope camera target band)
 (:predicates (mounted ?c - camera ?s - telescope) (images ?c - camera ?b - band)
              (calibrates-on ?c - camera ?t - target) (pointing ?s - telescope ?t - target)
              (power-free ?s - telescope) (powered ?c - camera) (calibrated ?c - camera)
              (imaged ?t - target ?b - band))
 (:action slew :parameters (?s - telescope ?to ?from - target)
   :precondition (pointing ?s ?from)
   :effect (and (pointing ?s ?to) (not (pointing ?s ?from))))
 (:action power-on :parameters (?c - camera ?s - telescope)
   :precondition (and (mounted ?c ?s) (power-free ?s))
   :effect (and (powered ?c) (not (calibrated ?c)) (not (power-free ?s))))
 (:action calibrate :parameters (?s - telescope ?c - camera ?t - target)
   :precondition (and (mounted ?c ?s) (calibrates-on ?c ?t) (pointing ?s ?t) (powered ?c))
   :effect (calibrated ?c))
 (:action take-image :parameters (?s - telescope ?t - target ?c - camera ?b - band)
   :precondition (and (mounted ?c ?s) (images ?c ?b) (calibrated ?c) (pointing ?s ?t))
   :effect (imaged ?t ?b)))
)";
// telescopes, each with camera c<i> in band i % 2, targets t0..t<targets - 1>, and images of
// `images` targets spread over them, in both bands alternately.
inline std::string observatory_problem(int telescopes, int targets, int images) {
  std::string objects, init, goal;
  for (int i = 0; i < telescopes; ++i) objects += " s" + std::to_string(i);
  objects += " - telescope";
  for (int i = 0; i < telescopes; ++i) objects += " c" + std::to_string(i);
  objects += " - camera";
  for (int t = 0; t < targets; ++t) objects += " t" + std::to_string(t);
  objects += " - target visible infrared - band";
  for (int i = 0; i < telescopes; ++i) {
    const std::string s = "s" + std::to_string(i), c = "c" + std::to_string(i);
    init += " (mounted " + c + " " + s + ") (power-free " + s + ") (images " + c + (i % 2 ? " infrared)" : " visible)") +
            " (calibrates-on " + c + " t" + std::to_string((7 * i + 3) % targets) + ") (pointing " + s + " t" +
            std::to_string((5 * i) % targets) + ")";
  }
  for (int k = 0; k < images; ++k)
    goal += " (imaged t" + std::to_string((37 * k + 11) % targets) + (k % 2 ? " infrared)" : " visible)");
  return "(define (problem sky) (:domain observatory) (:objects" + objects + ") (:init" + init + ") (:goal (and" + goal +
         ")))";
}

}  // namespace ff::test
