// Benchmarks of the constant-coefficient stability route in hover (doc/benchmarks.md,
// "Hover: exponents from one eigenproblem"; solve/constant_coefficient.hpp).
//
// The blade is the baseline blade (model::baseline_rotor(), Lock number 5.5) on the fully
// implicit structural path (AD Jacobian), in hover: mu = 0, collective 8 deg, uniform
// induced inflow 0.04, no cyclic. Two bases:
//   6modes:  10 elements, 2 lag, 3 flap, 1 torsion (the paper's basis, state 12)
//   17modes: 20 elements, 6 lag, 7 flap, 4 torsion (the converged-basis blade of issue 12, state 34)
// The setup (not timed) finds the steady response by the harmonic-balance trim (prescribed
// controls, 2 harmonics) and resamples it to 72 azimuths.
//   BM_HoverLinearization/<basis>   one linearize_state about the steady response
//   BM_HoverEigenproblem/<basis>    eig(A) and the identification of the exponents with the modes
//   BM_HoverEigenRoute/<basis>/threads:T  floquet_stability, ROUTE AUTO: 2 linearizations (A and
//                                   the constancy check, on T threads) + eig(A) + identification
//   BM_HoverFloquetRoute/<basis>    floquet_stability, ROUTE FLOQUET: 72 linearizations + the
//                                   transition matrix (2n columns on 2 threads, rtol 1e-11)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "fem/rotating_modes.hpp"
#include "model/uniform_rotor.hpp"
#include "solve/blade_equations.hpp"
#include "solve/constant_coefficient.hpp"
#include "solve/exponent_labels.hpp"
#include "solve/fourier.hpp"
#include "solve/harmonic_balance_trim.hpp"
#include "solve/stability.hpp"

namespace {

using namespace imra;

struct Basis {
  const char* name;
  int elements;
  model::ModeSelection selection;
};
const Basis kBases[] = {{"6modes", 10, {2, 3, 1}}, {"17modes", 20, {6, 7, 4}}};

struct Setup {
  model::RotorModel rotor = model::baseline_rotor();
  fem::ModalSolution modes;
  std::vector<int> basis;
  std::unique_ptr<solve::BladeEquations> eq;
  solve::FlightState flight;
  solve::PeriodicResponse response;
};

const Setup& setup(const Basis& b) {
  static std::map<std::string, std::unique_ptr<Setup>> cache;
  auto& s = cache[b.name];
  if (s) return *s;
  s = std::make_unique<Setup>();
  s->rotor.air_density = 5.5 / 3.0 / (2 * M_PI * 0.055);
  s->modes = fem::rotating_modes(s->rotor, b.elements, 0.0);
  s->basis = fem::select_modal_basis(s->modes, b.selection);
  model::StructuralOptions so;
  so.path = model::StructuralPath::FullyImplicit;
  so.jacobian = model::JacobianMethod::Automatic;
  s->eq = std::make_unique<solve::BladeEquations>(s->rotor, s->modes, s->basis, b.elements, so, solve::AeroOptions{});
  s->flight.controls.theta0 = 8.0 * M_PI / 180.0;
  s->flight.stream.inflow.lambda_induced = 0.04;
  solve::HarmonicBalanceOptions ho;
  ho.harmonics = 2;
  const solve::TrimResult t = solve::trim_harmonic_balance(*s->eq, solve::TrimProblem(s->flight), ho);
  if (!t.converged) throw std::runtime_error("hover bench: the steady response did not converge: " + t.message);
  s->response = solve::resample(t.response, 72);
  return *s;
}

int fixed_iterations() {
  const char* s = std::getenv("IMRA_BENCH_ITERATIONS");
  return s ? std::max(0, std::atoi(s)) : 0;
}

void bm_linearization(benchmark::State& st, const Basis* b) {
  const Setup& s = setup(*b);
  const Eigen::VectorXd x = s.response.state(0), xd = s.response.rate(0);
  for (auto _ : st) benchmark::DoNotOptimize(s.eq->linearize_state(x, xd, 0.0, s.flight).A.data());
}

void bm_eigenproblem(benchmark::State& st, const Basis* b) {
  const Setup& s = setup(*b);
  const solve::ConstantSystem c = solve::constant_state_matrix(*s.eq, s.flight, s.response);
  if (!c.constant) throw std::runtime_error("hover bench: A is not constant: " + c.reason);
  for (auto _ : st) {
    const auto all =
        solve::identify_all_exponents(solve::constant_system_exponents(c.A), c.A, s.eq->mode_frequencies());
    benchmark::DoNotOptimize(solve::mode_exponents(all, s.eq->mode_labels()).data());
  }
}

void bm_route(benchmark::State& st, const Basis* b, solve::StabilityRoute route, int threads) {
  const Setup& s = setup(*b);
  const solve::ParallelEquations par(threads);
  solve::StabilityOptions o;
  o.route = route;
  o.parallel = &par;
  for (auto _ : st) {
    const solve::StabilityResult r = solve::floquet_stability(*s.eq, s.flight, s.response, o);
    if (r.eigen_route() != (route == solve::StabilityRoute::Automatic))
      throw std::runtime_error("hover bench: unexpected route: " + r.route + " " + r.route_note);
    benchmark::DoNotOptimize(r.modes.data());
  }
  st.counters["modes"] = static_cast<double>(s.basis.size());
}

void add(benchmark::internal::Benchmark* bm, bool slow) {
  bm->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
  if (const int n = fixed_iterations(); n > 0)
    bm->Iterations(n);
  else if (slow)
    bm->Iterations(1);
}

}  // namespace

int main(int argc, char** argv) {
  for (const Basis& b : kBases) {
    const std::string n = b.name;
    add(benchmark::RegisterBenchmark(("BM_HoverLinearization/" + n).c_str(), bm_linearization, &b), false);
    add(benchmark::RegisterBenchmark(("BM_HoverEigenproblem/" + n).c_str(), bm_eigenproblem, &b), false);
    for (int t : {1, 2})
      add(benchmark::RegisterBenchmark(("BM_HoverEigenRoute/" + n + "/threads:" + std::to_string(t)).c_str(),
                                       bm_route, &b, solve::StabilityRoute::Automatic, t),
          false);
    add(benchmark::RegisterBenchmark(("BM_HoverFloquetRoute/" + n + "/threads:2").c_str(), bm_route, &b,
                                     solve::StabilityRoute::Floquet, 2),
        true);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
