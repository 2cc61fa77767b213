// `ff`: the task planner on the command line, with the original FF's options and output.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "ff/planner.h"

namespace {

// Exit statuses, documented in ff/README.md.
enum Exit { kSolved = 0, kUnsolvable = 1, kInputError = 2, kTimeLimit = 3, kMemoryLimit = 4, kUsage = 64 };

void usage(FILE* out) {
  std::fprintf(out,
               "usage: ff -o DOMAIN -f PROBLEM [-t SECONDS] [-m MIB] [-s SEARCH] [--no-agenda] [-q] [--plan-file PATH]\n"
               "  -o DOMAIN        PDDL domain file\n"
               "  -f PROBLEM       PDDL problem file\n"
               "  -t SECONDS       time limit (wall clock); default none\n"
               "  -m MIB           memory for the best-first search's states; default 1536, 0 = none\n"
               "  -s SEARCH        search (default %s):\n", ff::search_names()[0].name);
  for (const ff::SearchName& s : ff::search_names()) std::fprintf(out, "                     %s: %s\n", s.name, s.description);
  std::fprintf(out,
               "  --no-agenda      do not split the goals into a goal agenda\n"
               "  -q, --quiet      no progress lines on stderr\n"
               "  --plan-file PATH also write the plan there, one (ACTION ARG ...) per line\n"
               "exit status: 0 plan found, 1 proven unsolvable, 2 input error, 3 time limit, 4 memory limit,\n"
               "             64 usage error\n");
}

bool write_plan_file(const std::string& path, const std::vector<std::string>& plan) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    for (const std::string& step : plan) out << "(" << step << ")\n";
    if (!out) return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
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
      char* end = nullptr;
      options.time_limit = std::strtod(v.c_str(), &end);
      if (*end || options.time_limit <= 0) { std::fprintf(stderr, "ff: -t expects positive seconds, got '%s'\n", v.c_str()); return kUsage; }
    } else if (arg == "-m") {
      const std::string v = value();
      char* end = nullptr;
      options.memory_limit_mb = std::strtod(v.c_str(), &end);
      if (*end || options.memory_limit_mb < 0) { std::fprintf(stderr, "ff: -m expects MiB >= 0, got '%s'\n", v.c_str()); return kUsage; }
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
  // Progress goes to stderr, so that stdout stays what FF prints.
  if (!quiet) options.progress = [](const std::string& line) { std::fprintf(stderr, "ff: %s\n", line.c_str()); };

  const ff::PlanResult r = ff::plan_files(domain, problem, options);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "ff: warning: %s\n", w.c_str());
  if (r.status == ff::PlanStatus::InputError) {
    std::fprintf(stderr, "ff: error: %s\n", r.message.c_str());
    return kInputError;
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
  if (r.status == ff::PlanStatus::Solved && !plan_file.empty() && !write_plan_file(plan_file, r.plan)) {
    std::fprintf(stderr, "ff: error: cannot write plan file '%s'\n", plan_file.c_str());
    return kInputError;
  }
  switch (r.status) {
    case ff::PlanStatus::Solved: return kSolved;
    case ff::PlanStatus::TimeLimit: return kTimeLimit;
    case ff::PlanStatus::MemoryLimit: return kMemoryLimit;
    default: return kUnsolvable;
  }
}
