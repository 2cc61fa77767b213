// `ff`: the task planner on the command line, with the original FF's options and output.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "ff/limits.h"
#include "ff/pddl.h"
#include "ff/planner.h"

namespace {

// Exit statuses, documented in ff/README.md.
enum Exit { kSolved = 0, kUnsolvable = 1, kInputError = 2, kTimeLimit = 3, kMemoryLimit = 4, kUsage = 64, kInternalError = 70, kOutputError = 74 };

void usage(FILE* out) {
  std::fprintf(out,
               "usage: ff -o DOMAIN -f PROBLEM [-t SECONDS] [-m MIB] [-s SEARCH] [--no-agenda] [-q] [--plan-file PATH]\n"
               "  -o DOMAIN        PDDL domain file\n"
               "  -f PROBLEM       PDDL problem file\n"
               "  -t SECONDS       time limit (wall clock) of the whole run; default none; inf or above 1e9: none\n"
               "  -m MIB           memory limit of parsing and grounding, and of the best-first search's states;\n"
               "                   default 1536; 0, inf or above 1e9: none\n"
               "  -s SEARCH        search (default %s):\n", ff::search_names()[0].name);
  for (const ff::SearchName& s : ff::search_names()) std::fprintf(out, "                     %s: %s\n", s.name, s.description);
  std::fprintf(out,
               "  --no-agenda      do not split the goals into a goal agenda\n"
               "  -q, --quiet      no progress lines on stderr\n"
               "  --plan-file PATH also write the plan there, one (ACTION ARG ...) per line\n"
               "exit status: 0 plan found, 1 proven unsolvable, 2 input error, 3 time limit, 4 memory limit,\n"
               "             64 usage error, 70 internal error (the plan found did not re-simulate: none given),\n"
               "             74 output error (stdout or plan file not writable)\n");
}

// "" when path may be written: a regular file or a new name in an existing directory.
std::string plan_file_problem(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0)
    return S_ISREG(st.st_mode) ? "" : std::string("is ") + ff::pddl::kind_of_file(st.st_mode) + ": only a regular file or a new path is written";
  if (errno != ENOENT) return std::strerror(errno);
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (::stat(dir.c_str(), &st) != 0) return "its folder " + dir + ": " + std::strerror(errno);
  if (!S_ISDIR(st.st_mode)) return "its folder " + dir + " is " + ff::pddl::kind_of_file(st.st_mode);
  return "";
}

// Writes the plan whole: a new temporary file next to path (never an existing one), then renamed
// over path. The temporary file is removed on every error. Returns the error, or "".
std::string write_plan_file(const std::string& path, const std::vector<std::string>& plan) {
  const std::string problem = plan_file_problem(path);
  if (!problem.empty()) return problem;
  std::string tmp = path + ".XXXXXX";
  const int fd = ::mkstemp(&tmp[0]);
  if (fd < 0) return std::string("cannot create a file next to it: ") + std::strerror(errno);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  std::string text;
  for (const std::string& step : plan) text += "(" + step + ")\n";
  std::string error;
  if (::fchmod(fd, 0666 & ~mask) != 0) error = std::strerror(errno);
  for (size_t done = 0; error.empty() && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) error = std::strerror(errno);
    else done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0 && error.empty()) error = std::strerror(errno);
  if (error.empty() && ::rename(tmp.c_str(), path.c_str()) != 0) error = std::strerror(errno);
  if (!error.empty()) ::unlink(tmp.c_str());
  return error;
}

// Seconds or MiB: a number >= 0 ("inf" allowed: no limit), else the usage error.
bool parse_limit(const std::string& text, double& value) {
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == 0 && !std::isnan(value) && value >= 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string domain, problem, plan_file;
  ff::PlanOptions options;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "ff: %s needs a value\n", arg.c_str()); usage(stderr); std::exit(kUsage); }
      return argv[++i];
    };
    if (arg == "-o") domain = value();
    else if (arg == "-f") problem = value();
    else if (arg == "-t") {
      const std::string v = value();
      if (!parse_limit(v, options.time_limit) || options.time_limit == 0) {
        std::fprintf(stderr, "ff: -t expects positive seconds (or inf), got '%s'\n", v.c_str());
        return kUsage;
      }
    } else if (arg == "-m") {
      const std::string v = value();
      if (!parse_limit(v, options.memory_limit_mb)) {
        std::fprintf(stderr, "ff: -m expects MiB >= 0 (or inf), got '%s'\n", v.c_str());
        return kUsage;
      }
    } else if (arg == "-s") {
      const std::string v = value();
      const ff::SearchName* search = ff::find_search(v);
      if (!search) { std::fprintf(stderr, "ff: -s expects %s, got '%s'\n", ff::known_search_names().c_str(), v.c_str()); return kUsage; }
      options.mode = search->mode;
    } else if (arg == "--no-agenda") options.goal_agenda = false;
    else if (arg == "-q" || arg == "--quiet") quiet = true;
    else if (arg == "--plan-file") plan_file = value();
    else if (arg == "-h" || arg == "--help") { usage(stdout); return kSolved; }
    else { std::fprintf(stderr, "ff: unknown option '%s'\n", arg.c_str()); usage(stderr); return kUsage; }
  }
  if (domain.empty() || problem.empty()) { usage(stderr); return kUsage; }
  // With stdout closed, the plan would go nowhere (or into whichever file next takes descriptor 1).
  if (::fcntl(STDOUT_FILENO, F_GETFD) < 0) {
    std::fprintf(stderr, "ff: error: standard output is closed: nowhere to print the plan\n");
    return kOutputError;
  }
  if (!plan_file.empty()) {
    std::string problem_with_it = plan_file_problem(plan_file);
    for (const std::string& input : {domain, problem}) {
      std::error_code error;
      if (problem_with_it.empty() && std::filesystem::equivalent(plan_file, input, error))
        problem_with_it = "is " + input + ", an input: it would be overwritten; name another file";
    }
    if (!problem_with_it.empty()) {
      std::fprintf(stderr, "ff: error: --plan-file %s: %s\n", plan_file.c_str(), problem_with_it.c_str());
      return kUsage;
    }
  }
  // Backstop for the budget's estimates: an allocation past it fails (exit 4), never the machine.
  // Not under ASan (make check-asan): its shadow memory reserves terabytes of address space.
#ifdef __SANITIZE_ADDRESS__
  constexpr bool kAddressSpaceLimit = false;
#else
  constexpr bool kAddressSpaceLimit = true;
#endif
  const ff::Budget limits(0, options.memory_limit_mb);
  if (kAddressSpaceLimit && limits.memory_limit_bytes() > 0) {
    const rlim_t bytes = static_cast<rlim_t>(limits.memory_limit_bytes()) * 2 + (rlim_t(1) << 30);
    struct rlimit current;
    if (::getrlimit(RLIMIT_AS, &current) == 0 && (current.rlim_cur == RLIM_INFINITY || current.rlim_cur > bytes)) {
      current.rlim_cur = bytes;
      ::setrlimit(RLIMIT_AS, &current);
    }
  }
  // Progress goes to stderr, so that stdout stays what FF prints.
  if (!quiet) options.progress = [](const std::string& line) { std::fprintf(stderr, "ff: %s\n", line.c_str()); };

  const ff::PlanResult r = ff::plan_files(domain, problem, options);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "ff: warning: %s\n", w.c_str());
  if (r.status == ff::PlanStatus::InputError || r.status == ff::PlanStatus::InternalError) {
    std::fprintf(stderr, "ff: error: %s\n", r.message.c_str());
    return r.status == ff::PlanStatus::InputError ? kInputError : kInternalError;
  }
  if (r.status == ff::PlanStatus::Solved) {
    std::printf("\nff: found legal plan as follows\n\n");
    for (size_t i = 0; i < r.plan.size(); ++i) std::printf("%s%4zu: %s\n", i == 0 ? "step " : "     ", i, r.plan[i].c_str());
    if (r.plan.empty()) std::printf("ff: %s\n", r.message.c_str());
  } else {
    std::printf("\nff: %s\n", r.message.c_str());
  }
  std::printf("\ntime spent: %7.2f seconds parsing\n", r.parse_time);
  std::printf("            %7.2f seconds instantiating %zu facts and %zu actions\n", r.ground_time, r.facts, r.actions);
  std::printf("            %7.2f seconds searching, evaluating %ld states%s%s%s\n", r.search_time, r.evaluated_states,
              r.search.empty() ? "" : " (", r.search.c_str(), r.search.empty() ? "" : ")");
  std::printf("            %7.2f seconds total time\n\n", r.parse_time + r.ground_time + r.search_time);
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "ff: error: cannot write to standard output: %s\n", std::strerror(errno));
    return kOutputError;
  }
  if (r.status == ff::PlanStatus::Solved && !plan_file.empty()) {
    const std::string error = write_plan_file(plan_file, r.plan);
    if (!error.empty()) {
      std::fprintf(stderr, "ff: error: cannot write plan file %s: %s\n", plan_file.c_str(), error.c_str());
      return kOutputError;
    }
  }
  switch (r.status) {
    case ff::PlanStatus::Solved: return kSolved;
    case ff::PlanStatus::TimeLimit: return kTimeLimit;
    case ff::PlanStatus::MemoryLimit: return kMemoryLimit;
    default: return kUnsolvable;
  }
}
