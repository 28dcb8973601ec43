// Threads inside a case (doc/benchmarks.md, "Threads inside a case"; doc/parallel.md): one
// stability point of the main job, decks/baseline.deck (6 modes, fully implicit, mu = 0.3,
// propulsive trim, QL on 72 azimuths, Floquet), on 1 and on 2 threads, side by side.
// The setup (not timed) reads the deck, tunes the blade and computes its rotating modes.
//   BM_StabilityPoint/threads:T   solve_forward_flight of the deck's point (trim + QL + Floquet)
//   BM_StateMatrices/threads:T    state_matrices at the 72 azimuths of the converged response
//   BM_Floquet/threads:T          floquet_stability on the converged response (72 linearizations +
//                                 the 12-column transition matrix)
// Wall-clock (real) time; the CPU time of the whole process is reported beside it.
#include <benchmark/benchmark.h>

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/run_case.hpp"
#include "baseline_point.hpp"
#include "solve/forward_flight.hpp"
#include "solve/parallel_equations.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/stability.hpp"

namespace {

using namespace imra;

struct Setup : bench::BaselinePoint {
  std::unique_ptr<solve::BladeEquations> eq;
};

const Setup& setup() {
  static std::unique_ptr<Setup> s;
  if (s) return *s;
  s = std::make_unique<Setup>();
  bench::solve_baseline_point(*s, "threads bench");
  solve::AeroOptions ao;
  s->eq = std::make_unique<solve::BladeEquations>(s->ac.rotor, s->modes, s->basis, s->ac.n_elements, s->ac.structure,
                                                  ao);
  return *s;
}

solve::ParallelEquations on_threads(int threads) { return solve::ParallelEquations(threads); }

void bm_point(benchmark::State& st) {
  const Setup& s = setup();
  model::AnalysisCase ac = s.ac;
  ac.threads = static_cast<int>(st.range(0));
  for (auto _ : st) {
    const solve::ForwardFlightResults r = solve::solve_forward_flight(ac, ac.rotor, s.modes, s.basis);
    if (!r.points.front().ok()) throw std::runtime_error("threads bench: the point failed");
    benchmark::DoNotOptimize(r.points.data());
  }
}

void bm_state_matrices(benchmark::State& st) {
  const Setup& s = setup();
  const solve::ParallelEquations par = on_threads(static_cast<int>(st.range(0)));
  for (auto _ : st)
    benchmark::DoNotOptimize(solve::state_matrices(*s.eq, s.point.flight, s.point.response, &par).data());
}

void bm_floquet(benchmark::State& st) {
  const Setup& s = setup();
  const solve::ParallelEquations par = on_threads(static_cast<int>(st.range(0)));
  solve::StabilityOptions o;
  o.parallel = &par;
  for (auto _ : st) benchmark::DoNotOptimize(solve::floquet_stability(*s.eq, s.point.flight, s.point.response, o).modes.data());
}

}  // namespace

BENCHMARK(bm_point)->Name("BM_StabilityPoint")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)
    ->UseRealTime()->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK(bm_state_matrices)->Name("BM_StateMatrices")->ArgName("threads")->Arg(1)->Arg(2)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(bm_floquet)->Name("BM_Floquet")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)
    ->UseRealTime()->MeasureProcessCPUTime();

BENCHMARK_MAIN();
