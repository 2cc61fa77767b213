// The `ff` command as a process: what it prints where, and its exit statuses.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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
