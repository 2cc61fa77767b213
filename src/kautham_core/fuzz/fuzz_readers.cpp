// libFuzzer harness for the motion core's readers (problem XML, URDF, meshes, control sets, task
// files, planners) and the Scene built from them: any crash, sanitizer report, exception other than
// kautham::Error, hang or runaway memory is a bug. The input format is described in fuzz_target.h.
#include <console_bridge/console.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_target.h"

namespace {
std::filesystem::path case_dir;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // urdfdom's messages
  // <dir>/../../models is on the search path: keep it inside the fuzzer's own folder.
  case_dir = std::filesystem::temp_directory_path() / "flextamp-core-fuzz" / std::to_string(::getpid()) / "cases" / "case";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  kautham::fuzz::run_readers(std::string(reinterpret_cast<const char*>(data), size), case_dir);
  return 0;
}
