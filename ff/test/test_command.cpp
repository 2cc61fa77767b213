// The `ff` command as a process: what it prints where, and its exit statuses.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "pddl_fixtures.h"

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int exit = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch directory per test, removed afterwards.
class Command : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ff_command_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  // Runs `ff ARGS` through the shell; redirections may follow in args (e.g. ">&-").
  Outcome ff(const std::string& args, const std::string& stdout_redirect = "") {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = std::string("'") + FF_COMMAND + "' " + args + " 2>'" + err.string() + "' " +
                            (stdout_redirect.empty() ? ">'" + out.string() + "'" : stdout_redirect);
    const int status = std::system(cmd.c_str());
    Outcome r;
    r.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  std::set<fs::path> entries() const {
    std::set<fs::path> names;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) names.insert(e.path());
    names.erase(dir_ / "stdout");
    names.erase(dir_ / "stderr");
    return names;
  }

  fs::path dir_;
};

}  // namespace

TEST_F(Command, ProgressGoesToStderrAndThePlanToStdoutAsFFPrintsIt) {
  const std::string d = write("d.pddl", ff::test::kBlocksDomain), p = write("p.pddl", ff::test::kSussman);
  Outcome r = ff("-o " + d + " -f " + p);
  ASSERT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.out.rfind("\nff: found legal plan as follows\n\nstep    0: ", 0), 0u) << r.out;
  EXPECT_EQ(r.out.find("goal distance"), std::string::npos);
  EXPECT_NE(r.err.find("ff: EHC: goal distance "), std::string::npos) << r.err;
  Outcome quiet = ff("-q -o " + d + " -f " + p);
  EXPECT_EQ(quiet.exit, 0);
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(quiet.out.substr(0, quiet.out.find("time spent")), r.out.substr(0, r.out.find("time spent")));
}

TEST_F(Command, PlanFileIsWrittenWholeOnlyAsARegularFileOrANewPath) {
  const std::string d = write("d.pddl", ff::test::kBlocksDomain), p = write("p.pddl", ff::test::kSussman);
  const std::string plan = (dir_ / "plan").string();
  Outcome r = ff("-q -o " + d + " -f " + p + " --plan-file " + plan);
  ASSERT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(slurp(plan).rfind("(UNSTACK C A)\n", 0), 0u);
  write("plan", "old contents\n");
  EXPECT_EQ(ff("-q -o " + d + " -f " + p + " --plan-file " + plan).exit, 0);  // a regular file is replaced
  EXPECT_EQ(slurp(plan).rfind("(UNSTACK C A)\n", 0), 0u);
  // A FIFO, a directory, a missing folder: refused before planning; nothing created or left.
  const std::string fifo = (dir_ / "fifo").string(), folder = (dir_ / "folder").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(folder);
  for (const std::string& target : {fifo, folder, (dir_ / "missing" / "plan").string()}) {
    const std::set<fs::path> before = entries();
    Outcome bad = ff("-q -o " + d + " -f " + p + " --plan-file " + target);
    EXPECT_EQ(bad.exit, 64) << target;
    EXPECT_NE(bad.err.find("ff: error: --plan-file " + target + ": "), std::string::npos) << bad.err;
    EXPECT_EQ(entries(), before) << target;
  }
  struct stat st;
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  ASSERT_EQ(::stat(folder.c_str(), &st), 0);
  EXPECT_TRUE(S_ISDIR(st.st_mode));
}

// Issue 23, item 2: where hill-climbing gives up on the craft fixture, `-s ehc-lazy` says so and
// falls back; ff_validate, another process, accepts its plan file.
TEST_F(Command, LazyFallbackPlanIsAcceptedByFFValidate) {
  const std::string d = write("d.pddl", ff::test::kCraftDomain),
                    p = write("p.pddl", ff::test::craft_task(6, 0, 1, 5, 5, 3).problem());
  const std::string plan = (dir_ / "plan").string();
  Outcome r = ff("-s ehc-lazy -o " + d + " -f " + p + " --plan-file " + plan);
  ASSERT_EQ(r.exit, 0) << r.err;
  EXPECT_NE(r.err.find("ff: enforced hill-climbing gave up"), std::string::npos) << r.err;
  const std::string cmd = std::string("'") + FF_VALIDATE_COMMAND + "' " + d + " " + p + " " + plan + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(plan);
}

// Issue 23, item 1: on a workshop task where choosing every item before combining them walked
// into a dead end, hill-climbing reaches the goal without one; ff_validate accepts the plan file.
TEST_F(Command, HillClimbingPlanOfAChainedWorkshopIsAcceptedByFFValidate) {
  const std::string d = write("d.pddl", ff::test::kCraftDomain),
                    p = write("p.pddl", ff::test::chained_craft_task(6, 6, 3, 1, 2).problem());
  const std::string plan = (dir_ / "plan").string();
  Outcome r = ff("-o " + d + " -f " + p + " --plan-file " + plan);
  ASSERT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.err.find("dead end"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("states (EHC)"), std::string::npos) << r.out;
  const std::string cmd = std::string("'") + FF_VALIDATE_COMMAND + "' " + d + " " + p + " " + plan + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(plan);
}

// Issue 24, item 7: the plan file is never one of the inputs.
TEST_F(Command, APlanFileThatIsAnInputIsRefusedAndTheInputLeftAlone) {
  const std::string d = write("d.pddl", ff::test::kBlocksDomain), p = write("p.pddl", ff::test::kSussman);
  for (const std::string& target : {d, p, (dir_ / "." / "d.pddl").string()}) {
    Outcome bad = ff("-q -o " + d + " -f " + p + " --plan-file " + target);
    EXPECT_EQ(bad.exit, 64) << target;
    EXPECT_NE(bad.err.find("ff: error: --plan-file " + target + ": is "), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find(", an input: it would be overwritten"), std::string::npos) << bad.err;
  }
  EXPECT_EQ(slurp(d), ff::test::kBlocksDomain);
  EXPECT_EQ(slurp(p), ff::test::kSussman);
}

TEST_F(Command, DevicesFifosAndDirectoriesAreNotReadAsPddl) {
  const std::string d = write("d.pddl", ff::test::kBlocksDomain);
  Outcome zero = ff("-o " + d + " -f /dev/zero");
  EXPECT_EQ(zero.exit, 2);
  EXPECT_NE(zero.err.find("/dev/zero: is a character device, not a PDDL file"), std::string::npos) << zero.err;
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Outcome blocked = ff("-o " + d + " -f " + fifo);  // would never return if it waited for a writer
  EXPECT_EQ(blocked.exit, 2);
  EXPECT_NE(blocked.err.find("is a FIFO"), std::string::npos) << blocked.err;
  Outcome folder = ff("-o " + dir_.string() + " -f " + d);
  EXPECT_EQ(folder.exit, 2);
  EXPECT_NE(folder.err.find(dir_.string() + ": is a directory, not a PDDL file"), std::string::npos) << folder.err;
}

TEST_F(Command, ClosedOrFullStdoutIsAnErrorNotASilentSuccess) {
  const std::string d = write("d.pddl", ff::test::kBlocksDomain), p = write("p.pddl", ff::test::kSussman);
  Outcome closed = ff("-q -o " + d + " -f " + p, ">&-");
  EXPECT_EQ(closed.exit, 74);
  EXPECT_NE(closed.err.find("standard output is closed"), std::string::npos) << closed.err;
  Outcome full = ff("-q -o " + d + " -f " + p, ">/dev/full");
  EXPECT_EQ(full.exit, 74);
  EXPECT_NE(full.err.find("cannot write to standard output"), std::string::npos) << full.err;
}

TEST_F(Command, HugeOrInfiniteLimitsMeanNoLimit) {
  const std::string d = write("d.pddl", ff::test::kBlocksDomain), p = write("p.pddl", ff::test::kSussman);
  for (const char* limit : {"1e10", "3e9", "inf", "1e300"}) {
    EXPECT_EQ(ff(std::string("-q -t ") + limit + " -m " + limit + " -o " + d + " -f " + p).exit, 0) << limit;
  }
  EXPECT_EQ(ff("-q -t nan -o " + d + " -f " + p).exit, 64);
  EXPECT_EQ(ff("-q -t 0 -o " + d + " -f " + p).exit, 64);
}
