#include "benchmark.h"

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "error.h"
#include "planner.h"
#include "problem.h"
#include "scene.h"
#include "xml_input.h"

namespace kautham {
namespace fs = std::filesystem;

namespace {

const char* const kParameters = "maxTime, maxMem, runCount, timeBetweenUpdates, displayProgress, saveConsoleOutput, filename";

bool boolean(const std::string& value, const std::string& file, const tinyxml2::XMLElement* e) {
  if (value == "true" || value == "1") return true;
  if (value == "false" || value == "0") return false;
  throw Error(file, where(e), "Value must be true or false, got '" + excerpt(value) + "'");
}

double positive(const tinyxml2::XMLElement* e, const std::string& file) {
  const double v = number_attribute(e, "Value", file, true);
  if (!(v > 0)) throw Error(file, where(e), "Value must be positive");
  return v;
}

BenchmarkSpec read_one(const tinyxml2::XMLElement* b, const std::string& file, const fs::path& dir) {
  BenchmarkSpec spec;
  spec.file = file;
  spec.line = b->GetLineNum();
  spec.name = b->Attribute("Name") ? b->Attribute("Name") : "";
  if (spec.name.empty()) throw Error(file, where(b), "needs a Name attribute");
  for (const tinyxml2::XMLElement* p = b->FirstChildElement("Problem"); p; p = p->NextSiblingElement("Problem")) {
    const char* name = p->Attribute("File");
    if (!name || !*name) throw Error(file, where(p), "needs a File attribute (the problem file, relative to the benchmark file)");
    const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : dir / name;
    std::error_code error;
    if (!fs::is_regular_file(path, error)) throw Error(file, where(p), "problem file '" + excerpt(name, 200) + "' not found (looked for " + path.string() + ")");
    spec.problems.push_back({path.string(), p->Attribute("PlannerAlias") ? p->Attribute("PlannerAlias") : "", p->GetLineNum()});
  }
  if (spec.problems.empty()) throw Error(file, where(b), "needs at least one <Problem File=...>");
  for (const tinyxml2::XMLElement* p = b->FirstChildElement("Parameter"); p; p = p->NextSiblingElement("Parameter")) {
    const std::string name = p->Attribute("Name") ? p->Attribute("Name") : "";
    const std::string value = p->Attribute("Value") ? p->Attribute("Value") : "";
    if (name == "maxTime") spec.max_time = positive(p, file);
    else if (name == "maxMem") spec.max_mem = positive(p, file);
    else if (name == "timeBetweenUpdates") spec.time_between_updates = positive(p, file);
    else if (name == "runCount") {
      const double v = positive(p, file);
      if (v != static_cast<unsigned>(v)) throw Error(file, where(p), "runCount must be a whole number");
      spec.run_count = static_cast<unsigned>(v);
    } else if (name == "displayProgress") spec.display_progress = boolean(value, file, p);
    else if (name == "saveConsoleOutput") spec.save_console_output = boolean(value, file, p);
    else if (name == "filename") {
      if (value.empty()) throw Error(file, where(p), "filename needs a Value");
      spec.log = (fs::path(value).is_absolute() ? fs::path(value) : dir / value).string();
    } else {
      throw Error(file, where(p), "unknown parameter '" + excerpt(name) + "' (known: " + kParameters + ")");
    }
  }
  if (spec.log.empty()) spec.log = (dir / (spec.name + ".log")).string();
  return spec;
}

// What makes two problems one scene: the same robots and obstacles, where they are.
std::string body_difference(const std::vector<BodySpec>& a, const std::vector<BodySpec>& b, const char* kind) {
  if (a.size() != b.size()) return std::to_string(b.size()) + " " + kind + " instead of " + std::to_string(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const HomePose &x = a[i].home, &y = b[i].home;
    const bool same_home = x.x == y.x && x.y == y.y && x.z == y.z && x.wx == y.wx && x.wy == y.wy && x.wz == y.wz && x.th == y.th;
    if (fs::path(a[i].urdf) != fs::path(b[i].urdf) || a[i].scale != b[i].scale || !same_home)
      return std::string(kind) + " " + std::to_string(i) + " (" + b[i].urdf + ", line " + std::to_string(b[i].line) + ") is not the first problem's";
  }
  return "";
}

}  // namespace

std::vector<BenchmarkSpec> read_benchmarks(const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (!fs::exists(file)) throw Error(excerpt(file, 200), "", "cannot open benchmark file");
  require_regular_file(file);
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error(file, "line " + std::to_string(doc.ErrorLineNum()), std::string("malformed XML: ") + doc.ErrorName());
  std::error_code error;
  const fs::path dir = fs::absolute(file, error).parent_path();
  std::vector<BenchmarkSpec> out;
  for (const tinyxml2::XMLElement* b = doc.FirstChildElement("Benchmark"); b; b = b->NextSiblingElement("Benchmark"))
    out.push_back(read_one(b, file, dir));
  if (out.empty()) throw Error(file, "", "no <Benchmark> element");
  return out;
}

std::string run_benchmark(const BenchmarkSpec& benchmark, const std::vector<std::string>& dirs,
                          const std::function<void(const std::string&)>& progress) {
  namespace ob = ompl::base;
  std::vector<ProblemSpec> specs;
  for (const BenchmarkSpec::Entry& e : benchmark.problems) {
    try {
      specs.push_back(read_problem(e.problem, dirs));
    } catch (const Error& error) {
      throw Error(benchmark.file, "line " + std::to_string(e.line) + ", <Problem>", error.what());
    }
  }
  for (size_t k = 1; k < specs.size(); ++k) {
    std::string difference = body_difference(specs[0].robots, specs[k].robots, "robot");
    if (difference.empty()) difference = body_difference(specs[0].obstacles, specs[k].obstacles, "obstacle");
    if (!difference.empty())
      throw Error(benchmark.file, "line " + std::to_string(benchmark.problems[k].line) + ", <Problem>",
                  specs[k].file + " is another scene: " + difference + " (later problems give only their <Planner>, run on the first one's scene)");
  }
  const Scene scene(specs[0]);
  const Query* query = scene.robot_query();
  if (!query) throw Error(specs[0].file, "<Queries>", "the first problem of a benchmark needs a query");
  std::vector<std::unique_ptr<MotionPlanner>> planners;
  for (size_t k = 0; k < specs.size(); ++k) {
    planners.push_back(std::make_unique<MotionPlanner>(scene));
    try {
      planners.back()->set_planner(specs[k].planner, specs[k].planner_parameters, true);  // an unknown parameter is refused
    } catch (const Error& error) {
      throw Error(benchmark.file, "line " + std::to_string(benchmark.problems[k].line) + ", <Problem>", specs[k].file + ": " + error.what());
    }
  }
  std::unique_ptr<ompl::geometric::SimpleSetup> setup = planners[0]->benchmark_setup();
  ob::ScopedState<> start(setup->getStateSpace()), goal(setup->getStateSpace());
  for (int i = 0; i < scene.num_controls(); ++i) {
    start[i] = query->init[i];
    goal[i] = query->goal[i];
  }
  setup->setStartAndGoalStates(start, goal, 1e-9);
  ompl::tools::Benchmark bench(*setup, benchmark.name);
  for (size_t k = 0; k < planners.size(); ++k) {
    ob::PlannerPtr p = planners[k]->configured_planner(setup->getSpaceInformation());
    if (!benchmark.problems[k].alias.empty()) p->setName(benchmark.problems[k].alias);
    bench.addPlanner(p);
  }
  std::map<std::string, unsigned> runs;
  const auto began = std::chrono::steady_clock::now();
  bench.setPostRunEvent([&](const ob::PlannerPtr& planner, ompl::tools::Benchmark::RunProperties& run) {
    char line[512];
    const auto solved = run.find("solved BOOLEAN");
    const auto time = run.find("time REAL");
    std::snprintf(line, sizeof line, "%s: %s, run %u of %u: %s in %s s (%.1f s so far)", benchmark.name.c_str(), planner->getName().c_str(),
                  ++runs[planner->getName()], benchmark.run_count, solved != run.end() && solved->second == "1" ? "solved" : "not solved",
                  time != run.end() ? time->second.c_str() : "?", std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
    progress(line);
  });
  ompl::tools::Benchmark::Request request(benchmark.max_time, benchmark.max_mem, benchmark.run_count, benchmark.time_between_updates,
                                          benchmark.display_progress, benchmark.save_console_output, false);
  bench.benchmark(request);
  const std::string partial = benchmark.log + ".partial-" + std::to_string(::getpid());
  if (!bench.saveResultsToFile(partial.c_str())) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw Error(benchmark.file, "line " + std::to_string(benchmark.line) + ", <Benchmark>", "cannot write the log " + benchmark.log);
  }
  std::error_code error;
  fs::rename(partial, benchmark.log, error);
  if (error) throw Error(benchmark.file, "line " + std::to_string(benchmark.line) + ", <Benchmark>", "cannot write the log " + benchmark.log + ": " + error.message());
  return benchmark.log;
}

}  // namespace kautham
