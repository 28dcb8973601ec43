#pragma once
// The blade equations on several threads (doc/parallel.md). BladeEquations'
// evaluate / linearize are thread-safe: each call leases a structural operator of
// its own (BladeEquations::StructuralOperators), since set_pitch changes one. An
// azimuth loop runs index i on thread i mod T (solve/parallel_for.hpp); every body
// writes only its own slot and the callers reduce the slots in index order, so the
// results do not depend on the number of threads.
#include <algorithm>
#include <thread>

#include "solve/blade_equations.hpp"
#include "solve/parallel_for.hpp"

namespace imra::solve {

class ParallelEquations {
 public:
  ParallelEquations() = default;  // one thread
  explicit ParallelEquations(int threads) : threads_(std::max(1, threads)) {}
  int threads() const { return threads_; }

  // body(i, eq) for i in [0, count) on up to threads() threads.
  template <typename Body>
  void for_each(int count, const BladeEquations& eq, const Body& body) const {
    const int nt = std::max(1, std::min(threads_, count));
    parallel_for(count, nt, [&](int i) { body(i, eq); });
  }

 private:
  int threads_ = 1;
};

// The hardware threads (at least 1).
inline int hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

// The serial case for callers that pass none.
inline const ParallelEquations& serial_equations() {
  static const ParallelEquations one;
  return one;
}

}  // namespace imra::solve
