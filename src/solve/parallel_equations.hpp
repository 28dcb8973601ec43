#pragma once
// The blade equations on several threads (doc/parallel.md). BladeEquations'
// evaluate / linearize are const but not thread-safe: they set the structural
// operator's pitch for the azimuth (BladeStructuralOperator::set_pitch) before
// each use. So each thread gets its own copy of the equations, built from the
// same inputs (the same numbers, bit for bit), and an azimuth loop runs index i
// on thread i mod T with copy i mod T (solve/parallel_for.hpp). Every body
// writes only its own slot; the callers reduce the slots in index order, so
// the results do not depend on the number of threads.
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "solve/blade_equations.hpp"
#include "solve/parallel_for.hpp"

namespace imra::solve {

class ParallelEquations {
 public:
  ParallelEquations() = default;  // one thread
  // `make` builds one more copy of the caller's equations (called threads - 1 times).
  ParallelEquations(int threads, const std::function<std::unique_ptr<BladeEquations>()>& make) {
    for (int t = 1; t < threads; ++t) copies_.push_back(make());
  }
  int threads() const { return 1 + static_cast<int>(copies_.size()); }

  // body(i, equations) for i in [0, count): `eq` itself on thread 0, a copy on the others.
  template <typename Body>
  void for_each(int count, const BladeEquations& eq, const Body& body) const {
    const int nt = std::max(1, std::min(threads(), count));
    parallel_for(count, nt, [&](int i) {
      const int t = i % nt;
      body(i, t == 0 ? eq : *copies_[static_cast<size_t>(t - 1)]);
    });
  }

 private:
  std::vector<std::unique_ptr<BladeEquations>> copies_;
};

// The hardware threads (at least 1).
inline int hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

// The serial case for callers that pass none.
inline const ParallelEquations& serial_equations() {
  static const ParallelEquations one;
  return one;
}

}  // namespace imra::solve
