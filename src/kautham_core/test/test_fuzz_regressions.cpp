// Inputs the motion-core reader fuzzer (src/kautham_core/fuzz) found crashing or hanging, and
// hand-made hostile ones, are replayed: each must end in kautham::Error (or a scene), never a
// crash, a hang or another exception. Each runs in a child process, so that one crash or hang
// fails its own case and the others still run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../fuzz/fuzz_target.h"
#include "error.h"
#include "fixtures.h"
#include "task_file.h"

using namespace kautham;

namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Resident memory of a process, in bytes (0 when it is gone).
size_t resident_bytes(pid_t pid) {
  std::ifstream statm("/proc/" + std::to_string(pid) + "/statm");
  size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<size_t>(::sysconf(_SC_PAGESIZE));
}

// "" when the input ran to its end within the limits (10 s, 2 GB), else what happened.
std::string replay(const std::string& input, const std::filesystem::path& dir, int seconds = 10) {
  std::fflush(nullptr);  // else the child's exit writes gtest's buffered output a second time
  const pid_t child = ::fork();
  if (child == 0) {
    fuzz::run_readers(input, dir);
    ::_exit(0);
  }
  int status = 0;
  std::string stopped = "still running after " + std::to_string(seconds) + " s";
  for (auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds); std::chrono::steady_clock::now() < end;) {
    if (::waitpid(child, &status, WNOHANG) == child) {
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
      return WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) : "exit status " + std::to_string(WEXITSTATUS(status));
    }
    if (resident_bytes(child) > (size_t{2} << 30)) {
      stopped = "over 2 GB of memory";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, &status, 0);
  return stopped;
}

}  // namespace

TEST(FuzzRegressions, HostileInputsEndInErrors) {
  const std::filesystem::path regressions = std::filesystem::path(FLEXTAMP_SOURCE_DIR) / "src" / "kautham_core" / "fuzz" / "regressions";
  test::TempDir dir;
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(regressions)) {
    EXPECT_EQ(replay(read_all(entry.path()), dir.path("case")), "") << entry.path();
    ++replayed;
  }
  EXPECT_GE(replayed, 10);
}

// Undefined behaviour that a build without UBSan does not show: an index beyond int is refused
// (issue 13, item 7), not narrowed.
TEST(FuzzRegressions, TaskFileIndicesOutOfIntRangeAreRefused) {
  test::TempDir dir;
  for (const char* value : {"1e300", "-1e300", "4294967296", "2147483648"}) {
    const std::string path = dir.write("task.xml", std::string("<Task><Transfer object=\"a\" robot=\"") + value + "\" link=\"0\"/></Task>");
    EXPECT_THROW(read_task_file(path), Error) << value;
  }
}
