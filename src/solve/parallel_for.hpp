#pragma once
// The one thread pool of IMRA: runs body(i) for i in [0, count) on `threads`
// threads (the calling one included), index i on thread i mod threads. Each
// body writes only its own slot of the caller's output, so the results do not
// depend on the number of threads (transition_matrix_test checks it).
// Exceptions are caught per index and the first (lowest index) is rethrown
// after all threads have joined.
#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace imra::solve {

template <typename Body>
void parallel_for(int count, int threads, const Body& body) {
  std::vector<std::exception_ptr> errors(static_cast<size_t>(std::max(count, 0)));
  const int nt = std::max(1, std::min(threads, count));
  auto worker = [&](int first) {
    for (int i = first; i < count; i += nt) {
      try {
        body(i);
      } catch (...) {
        errors[static_cast<size_t>(i)] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < nt; ++k) pool.emplace_back(worker, k);
  worker(0);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace imra::solve
