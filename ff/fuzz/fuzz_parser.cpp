// libFuzzer harness for the PDDL parser and grounder: any crash, hang or sanitizer report is a bug.
#include <cstdint>

#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ff::fuzz::parse_and_ground(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
