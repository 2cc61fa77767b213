// `ff_validate DOMAIN PROBLEM PLAN`: re-simulates a plan on the lifted PDDL task.
// PLAN holds one step per line, "(ACTION ARG ...)" or "ACTION ARG ..."; ';' starts a comment.
// Exit status: 0 valid, 1 invalid, 2 input error.
#include <cstdio>
#include <sstream>
#include <string>

#include "ff/pddl.h"
#include "ff/validator.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: ff_validate DOMAIN PROBLEM PLAN\n");
    return 2;
  }
  try {
    const ff::pddl::Task task = ff::pddl::parse(ff::pddl::read_file(argv[1]), argv[1], ff::pddl::read_file(argv[2]), argv[2]);
    std::istringstream in(ff::pddl::read_file(argv[3]));  // a regular file, as the PDDL files
    std::vector<std::string> plan;
    for (std::string line; std::getline(in, line);) {
      line = line.substr(0, line.find(';'));
      std::string step;
      for (char c : line) step += (c == '(' || c == ')') ? ' ' : c;
      if (step.find_first_not_of(" \t\r") != std::string::npos) plan.push_back(step);
    }
    const ff::Validation v = ff::validate_plan(task, plan);
    std::printf("%s\n", v.message.c_str());
    return v.valid ? 0 : 1;
  } catch (const ff::Error& e) {
    std::fprintf(stderr, "ff_validate: error: %s\n", e.what());
    return 2;
  }
}
