// Independent work spread over the machine's cores.
#pragma once
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace kautham {

// Runs `work` on as many threads as there are cores (the calling one included), at most `tasks`;
// `work` takes its tasks itself (from an atomic counter) until none is left.
template <class Work>
void on_every_core(size_t tasks, const Work& work) {
  const size_t threads = std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), tasks);
  std::vector<std::thread> helpers;
  for (size_t t = 1; t < threads; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers) t.join();
}

}  // namespace kautham
