#include <gtest/gtest.h>

#include "ff/pddl.h"
#include "pddl_fixtures.h"
#include "../fuzz/fuzz_target.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>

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

// Issue 24, item 14: a variable twice in one list is refused where it stands.
TEST(Parser, AVariableDeclaredTwiceInOneListIsRefused) {
  const std::string twice = "(define (domain d) (:predicates (p ?x ?y))\n (:action a :parameters (?a ?b ?a) :precondition (p ?a ?b) :effect ()))";
  EXPECT_EQ(parse_error(twice, kTinyProblem), "d.pddl:2:32: variable '?a' is declared twice in one list");
  const std::string quantified = "(define (domain d) (:predicates (p ?x ?y))\n (:action a :parameters () :precondition (forall (?x ?x) (p ?x ?x)) :effect ()))";
  EXPECT_EQ(parse_error(quantified, kTinyProblem), "d.pddl:2:54: variable '?x' is declared twice in one list");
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

TEST(Parser, OnlyRegularFilesAreRead) {
  auto error_of = [](const std::string& path) {
    try {
      pddl::read_file(path);
      return std::string("read");
    } catch (const Error& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: is a character device, not a PDDL file: only regular files are read");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ff_read_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_EQ(error_of(dir.string()), dir.string() + ": is a directory, not a PDDL file: only regular files are read");
  // A FIFO nobody writes to: refused at once, not waited on.
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto pending = std::async(std::launch::async, error_of, fifo);
  if (pending.wait_for(std::chrono::seconds(3)) != std::future_status::ready) {
    const int unblock = ::open(fifo.c_str(), O_RDWR);  // lets the blocked read end, then fail the test
    ADD_FAILURE() << "read_file blocked on a FIFO";
    pending.wait();
    ::close(unblock);
  } else {
    EXPECT_EQ(pending.get(), fifo + ": is a FIFO, not a PDDL file: only regular files are read");
  }
  std::filesystem::remove_all(dir);
}

TEST(Parser, MissingFileIsAnError) {
  try {
    pddl::read_file("/nonexistent/domain.pddl");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/domain.pddl: cannot open file: No such file or directory");
  }
}

TEST(Parser, MessagesNeverCarryTheContentsOfAFileThatIsNotPddl) {
  const std::string passwd = "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n";
  const std::string e = parse_error(passwd, kTinyProblem);
  EXPECT_EQ(e, "d.pddl:1:1: does not look like PDDL: expected '(define ...)' at the start of the file");
  EXPECT_EQ(e.find("root"), std::string::npos);
  // After comments and white space, still not PDDL.
  EXPECT_NE(parse_error("; a comment\n  secret-token (x)", kTinyProblem).find("2:3: does not look like PDDL"), std::string::npos);
}

TEST(Parser, MessagesQuoteAShortPrintableExcerptOnly) {
  // A 100 KB token is cut to 40 characters.
  const std::string huge = "(define (domain d) (:" + std::string(100000, 'a') + "))";
  const std::string e = parse_error(huge, kTinyProblem);
  EXPECT_NE(e.find("unknown domain section ':aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...' (100001 characters)"), std::string::npos) << e;
  EXPECT_LT(e.size(), 120u);
  // Control characters and other bytes are refused by value, never echoed.
  for (const std::string& bad : {std::string("(define (domain d\x01\x02))"), std::string("(define (domain d\xc3\xa9))"),
                                std::string("(define (domain d) \x1b[2J)")}) {
    const std::string m = parse_error(bad, kTinyProblem);
    EXPECT_NE(m.find("unexpected byte 0x"), std::string::npos) << m;
    for (char c : m) EXPECT_TRUE(c >= ' ' && c < 127) << "byte " << int(static_cast<unsigned char>(c)) << " in: " << m;
  }
}

TEST(Parser, TimedLiteralsAndPreferencesAreNamedNotUndefinedPredicates) {
  const std::string domain = "(define (domain d) (:predicates (p ?x) (at ?x)))";
  EXPECT_NE(parse_error(domain, "(define (problem q) (:domain d) (:objects a) (:init (at 10 (p a))) (:goal (p a)))")
                .find("p.pddl:1:53: timed initial literals (at TIME LITERAL) are not supported"),
            std::string::npos);
  EXPECT_NE(parse_error("(define (domain d) (:predicates (p ?x)))",
                        "(define (problem q) (:domain d) (:objects a) (:init) (:goal (preference g (p a))))")
                .find("p.pddl:1:61: preferences (preference NAME FORMULA) are not supported"),
            std::string::npos);
  EXPECT_NE(parse_error(domain, "(define (problem q) (:domain d) (:objects a) (:init) (:goal (p a)) (:constraints (p a)))")
                .find("constraints (:constraints) are not supported"),
            std::string::npos);
}

TEST(Parser, AnInitialStateIsReadAtomByAtom) {
  // The atoms of (:init ...) are streamed into the task as they are read: order and errors as before.
  const std::string domain = "(define (domain d) (:predicates (p ?x) (q ?x ?y)))";
  pddl::Task t = pddl::parse(domain, "d", "(define (problem q) (:domain d) (:objects a b) (:init (p a) (q a b) (p b)) (:goal (p a)))", "p");
  ASSERT_EQ(t.init.size(), 3u);
  EXPECT_EQ(t.init[1].args, (std::vector<int>{0, 1}));
  EXPECT_EQ(parse_error(domain, "(define (problem q) (:domain d) (:objects a) (:init (p a) (p c)) (:goal (p a)))"),
            "p.pddl:1:62: undefined object or constant 'c'");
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

// Issue 20, item 5: one rule for "PDDL text or a file path", the same cases as the rostest of ff_node.
TEST(PathOrText, TheSharedCasesFollowTheRule) {
  std::ifstream cases(std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/pddl/path_or_text.tsv");
  ASSERT_TRUE(cases) << "test/data/pddl/path_or_text.tsv";
  std::string line;
  int checked = 0;
  while (std::getline(cases, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    std::string value;
    for (size_t i = tab + 1; i < line.size(); ++i) {
      if (line[i] == '\\' && i + 1 < line.size() && (line[i + 1] == 'n' || line[i + 1] == 't')) value += line[++i] == 'n' ? '\n' : '\t';
      else value += line[i];
    }
    EXPECT_EQ(pddl::is_text(value), line.substr(0, tab) == "text") << line;
    ++checked;
  }
  EXPECT_EQ(checked, 9);
}

// The facts a TAMP client learned are read as :init atoms of the task, with errors naming them.
TEST(Parser, AGroundAtomIsReadAgainstTheTasksPredicatesAndObjects) {
  const pddl::Task t = pddl::parse("(define (domain d) (:predicates (p ?x) (q ?x ?y)))", "d",
                                   "(define (problem q) (:domain d) (:objects a b) (:init) (:goal (p a)))", "p");
  const pddl::Atom atom = pddl::parse_atom("(Q B a)", "facts[0]", t);
  EXPECT_EQ(atom.predicate, t.find_predicate("q"));
  EXPECT_EQ(atom.args, (std::vector<int>{1, 0}));
  auto error = [&](const std::string& text) {
    try {
      pddl::parse_atom(text, "facts[1]", t);
      return std::string();
    } catch (const Error& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(error("(r a)"), "facts[1]:1:2: undefined predicate 'r'");
  EXPECT_EQ(error("(q a)"), "facts[1]:1:1: predicate 'q' takes 2 argument(s), given 1");
  EXPECT_EQ(error("(p c)"), "facts[1]:1:4: undefined object or constant 'c'");
  EXPECT_EQ(error("(p ?x)"), "facts[1]:1:4: undefined variable '?x'");
  EXPECT_EQ(error("p a"), "facts[1]:1:1: does not look like PDDL: expected '(define ...)' at the start of the file");
}
