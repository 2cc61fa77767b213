#include <gtest/gtest.h>

#include "ff/pddl.h"
#include "pddl_fixtures.h"
#include "../fuzz/fuzz_target.h"

#include <filesystem>

using namespace ff;

namespace {

// Parses and returns the error text, or "" when the input is accepted.
std::string parse_error(const std::string& domain, const std::string& problem) {
  try {
    pddl::parse(domain, "d.pddl", problem, "p.pddl");
    return "";
  } catch (const Error& e) {
    return e.what();
  }
}

const std::string kTinyProblem = "(define (problem p) (:domain d) (:objects a) (:init) (:goal (p a)))";

}  // namespace

TEST(Parser, ReadsTypesPredicatesActionsAndCase) {
  pddl::Task t = pddl::parse(test::kBlocksDomain, "d", test::kSussman, "p");
  EXPECT_EQ(t.domain_name, "blocks");
  EXPECT_EQ(t.predicates.size(), 5u);
  EXPECT_EQ(t.actions.size(), 4u);
  EXPECT_EQ(t.objects.size(), 3u);
  EXPECT_EQ(t.init.size(), 6u);
  EXPECT_EQ(t.actions[2].name, "stack");
  EXPECT_EQ(t.actions[2].num_parameters, 2);
  EXPECT_EQ(t.actions[2].effects.size(), 5u);
}

TEST(Parser, TypeHierarchyAndEither) {
  const std::string domain = R"((define (domain d) (:requirements :typing)
    (:types truck plane - vehicle vehicle place - object)
    (:predicates (at ?v - (either truck plane) ?p - place))
    (:action noop :parameters (?v - vehicle) :precondition () :effect ())))";
  const std::string problem = "(define (problem p) (:domain d) (:objects t - truck a - plane x - place) (:init) (:goal (at t x)))";
  pddl::Task t = pddl::parse(domain, "d", problem, "p");
  const int truck = 1, vehicle = 3;
  ASSERT_EQ(t.types[truck].name, "truck");
  ASSERT_EQ(t.types[vehicle].name, "vehicle");
  EXPECT_TRUE(t.is_subtype(truck, vehicle));
  EXPECT_FALSE(t.is_subtype(vehicle, truck));
  EXPECT_EQ(t.objects_of(t.predicates[0].arg_types[0]).size(), 2u);
  EXPECT_EQ(t.objects_of({vehicle}).size(), 2u);
}

TEST(Parser, ErrorsNameFileLineAndColumn) {
  const std::string unknown_predicate = "(define (domain d)\n (:predicates (p ?x))\n (:action a :parameters (?x)\n   :precondition (q ?x) :effect (p ?x)))";
  EXPECT_EQ(parse_error(unknown_predicate, kTinyProblem), "d.pddl:4:19: undefined predicate 'q'");

  const std::string wrong_arity = "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (p ?x ?x) :effect ()))";
  EXPECT_NE(parse_error(wrong_arity, kTinyProblem).find("d.pddl:1:83: predicate 'p' takes 1 argument(s), given 2"), std::string::npos);

  const std::string undefined_type = "(define (domain d) (:requirements :typing) (:predicates (p ?x - thing)))";
  EXPECT_NE(parse_error(undefined_type, kTinyProblem).find("d.pddl:1:65: undefined type 'thing'"), std::string::npos);

  const std::string domain = "(define (domain d) (:predicates (p ?x)))";
  EXPECT_EQ(parse_error(domain, "(define (problem p) (:domain d) (:objects a)\n (:init (p b)) (:goal (p a)))"),
            "p.pddl:2:12: undefined object or constant 'b'");
  EXPECT_EQ(parse_error(domain, "(define (problem p) (:domain d)\n (:objects a) (:init (p a)"),
            "p.pddl:2:27: unexpected end of file: the '(' at line 2, column 15 is never closed");
  EXPECT_NE(parse_error(domain, "(define (problem p) (:domain d) (:init) (:goal (p ?y)))").find("undefined variable '?y'"), std::string::npos);
  EXPECT_NE(parse_error(domain, "(define (problem p) (:domain d) (:init))").find("problem has no (:goal ...)"), std::string::npos);
}

TEST(Parser, RefusesUnsupportedFeaturesByName) {
  EXPECT_NE(parse_error("(define (domain d) (:requirements :fluents))", kTinyProblem).find("requirement :fluents is not supported"), std::string::npos);
  EXPECT_NE(parse_error("(define (domain d) (:requirements :durative-actions))", kTinyProblem).find(":durative-actions"), std::string::npos);
  EXPECT_NE(parse_error("(define (domain d) (:predicates (p)) (:derived (p) (p)))", kTinyProblem).find("derived predicates"), std::string::npos);
  EXPECT_NE(parse_error("(define (domain d) (:functions (fuel)))", kTinyProblem).find("numeric fluents"), std::string::npos);
}

TEST(Parser, AcceptsActionCostsWithAWarning) {
  const std::string domain = R"((define (domain d) (:requirements :strips :action-costs)
    (:predicates (p ?x)) (:functions (total-cost) - number)
    (:action a :parameters (?x) :precondition () :effect (and (p ?x) (increase (total-cost) 2)))))";
  const std::string problem = "(define (problem q) (:domain d) (:objects a) (:init (= (total-cost) 0)) (:goal (p a)) (:metric minimize (total-cost)))";
  pddl::Task t = pddl::parse(domain, "d", problem, "p");
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("costs are ignored"), std::string::npos);
  EXPECT_EQ(t.actions[0].effects.size(), 1u);
}

TEST(Parser, RefusesHostileNesting) {
  std::string deep = "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition " +
                     std::string(5000, '(') + std::string(5000, ')') + " :effect ()))";
  EXPECT_NE(parse_error(deep, kTinyProblem).find("nesting deeper than"), std::string::npos);
}

TEST(Parser, MissingFileIsAnError) {
  try {
    pddl::read_file("/nonexistent/domain.pddl");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/domain.pddl: cannot open file");
  }
}

// Inputs the fuzzer found crashing (and hand-made hostile ones) are replayed: each must end in a
// parse or an ff::Error, never a crash.
TEST(FuzzRegressions, HostileInputsEndInErrors) {
  const std::filesystem::path dir = std::filesystem::path(FLEXTAMP_SOURCE_DIR) / "ff" / "fuzz" / "regressions";
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string input = pddl::read_file(entry.path().string());
    const bool parsed = fuzz::parse_and_ground(input);
    if (entry.path().filename() != "quantifiers.pddl") {
      EXPECT_FALSE(parsed) << entry.path();
    }
    ++replayed;
  }
  EXPECT_GE(replayed, 6);
}
