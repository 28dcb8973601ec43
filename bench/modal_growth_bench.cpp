// Growth with the number of modes (issue "Speed and scale", goal 2): the building blocks of a
// periodic response and its Floquet exponents on a 20-element blade, for bases of 6 to 17
// rotating modes, on the fully implicit path. Doc: doc/benchmarks.md, "Growth with the number
// of modes".
//
// The case: the baseline blade (model::baseline_rotor, Lock number 5.5), 20 elements, prescribed
// controls theta0 = 8 deg, theta1c = 1 deg, theta1s = -3 deg, mu = 0.3, uniform inflow
// lambda = 0.02, at rest (y = 0): no trim and no response solve, so that only the per-azimuth
// and per-column work is timed, whose growth with n decides the cost of a converged basis.
//   BM_Linearization/<n>       one BladeEquations::linearize (R, K, C, M, hub Jacobian)
//   BM_StateMatrices72/<n>     72 linearizations and A = [0 I; -M^-1 K  -M^-1 C]
//   BM_TransitionMatrixColumns/<n>  Phi(2 pi) of the interpolated A column by column (2n CVODE
//                              instances, Adams + Newton, 2 threads, rtol 1e-11): the session-4 integrator
//   BM_TransitionMatrix/<n>    the same in two column blocks (matrix ODEs, Adams + functional
//                              iteration): today's integrator; counter dphi = max |Phi - Phi_columns|
//   BM_TransitionMatrixMagnus/<n>  the same by the sixth-order Magnus integrator (solve/magnus_transition,
//                              step doubling to rtol 1e-11, two segments on 2 threads): counter magnus_steps
//                              (all tries); BM_TransitionMatrixMagnus4/<n> the fourth-order one
//   BM_ResponseAndExponents/<n>  goal 2 itself: the periodic response by quasilinearization from rest
//                              (72 azimuths, tolerance 1e-8) and all its Floquet exponents (route AUTO,
//                              rtol 1e-11), 2 threads, the default integrator (Magnus); counters ql_iters,
//                              magnus_steps (Floquet's); BM_ResponseAndExponentsAdams/<n> the same with both
//                              periodic solves by CVODE Adams (the default before session 8), counter cvode_steps
// With IMRA_BENCH_REFERENCE set, counter err = max |Phi - Phi_ref|, Phi_ref column by column at rtol 1e-13,
// phi_max = max |Phi_ref|, deta = max |Lambda - Lambda_ref| / (2 pi |Lambda_ref|) (the exponent error, per rev).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <vector>

#include "fem/rotating_modes.hpp"
#include "model/analysis_case.hpp"
#include "model/structural_options.hpp"
#include "model/uniform_rotor.hpp"
#include "solve/blade_equations.hpp"
#include "solve/floquet.hpp"
#include "solve/fourier.hpp"
#include "solve/magnus_transition.hpp"
#include "solve/parallel_equations.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/stability.hpp"
#include "solve/transition_matrix.hpp"

namespace imra {
namespace {

constexpr int kElements = 20;
constexpr int kAzimuths = 72;

// (lag, flap, torsion) per basis size.
model::ModeSelection selection(int n) {
  model::ModeSelection s;
  switch (n) {
    case 6: s.n_lag = 2, s.n_flap = 3, s.n_torsion = 1; break;
    case 9: s.n_lag = 3, s.n_flap = 4, s.n_torsion = 2; break;
    case 12: s.n_lag = 4, s.n_flap = 5, s.n_torsion = 3; break;
    default: s.n_lag = 5, s.n_flap = 7, s.n_torsion = 5; break;  // 17
  }
  return s;
}

struct Setup {
  std::unique_ptr<solve::BladeEquations> eq;
  solve::FlightState flight;
  std::vector<Eigen::MatrixXd> A;
  explicit Setup(int n) {
    model::RotorModel r = model::baseline_rotor();
    r.air_density = 5.5 / 3.0 / (2 * M_PI * 0.055);
    const fem::ModalSolution modes = fem::rotating_modes(r, kElements, 0.0);
    const std::vector<int> basis = fem::select_modal_basis(modes, selection(n));
    model::StructuralOptions so;
    so.path = model::StructuralPath::FullyImplicit;
    so.jacobian = model::JacobianMethod::Automatic;
    eq = std::make_unique<solve::BladeEquations>(r, modes, basis, kElements, so, solve::AeroOptions{});
    const double deg = M_PI / 180;
    flight.controls = {8 * deg, 1 * deg, -3 * deg};
    flight.stream.mu_x = 0.3;
    flight.stream.inflow.lambda_induced = 0.02;
  }
};

Setup& setup(int n) {
  static std::map<int, std::unique_ptr<Setup>> cache;
  auto& s = cache[n];
  if (!s) s = std::make_unique<Setup>(n);
  return *s;
}

// A(psi) = [0 I; -M^-1 K  -M^-1 C] at the 72 azimuths, about the rest state.
std::vector<Eigen::MatrixXd> state_matrices(const Setup& s) {
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(s.eq->state_size());
  std::vector<Eigen::MatrixXd> A;
  for (int j = 0; j < kAzimuths; ++j) A.push_back(s.eq->linearize_state(x, x, 2 * M_PI * j / kAzimuths, s.flight).A);
  return A;
}

void bm_linearization(benchmark::State& state) {
  Setup& s = setup(static_cast<int>(state.range(0)));
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(s.eq->size());
  for (auto _ : state) {
    solve::BladeLinearization L = s.eq->linearize(z, z, z, 0.7, s.flight);
    benchmark::DoNotOptimize(L.K.data());
  }
  state.counters["modes"] = s.eq->size();
}

void bm_state_matrices(benchmark::State& state) {
  Setup& s = setup(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::vector<Eigen::MatrixXd> A = state_matrices(s);
    benchmark::DoNotOptimize(A.data());
  }
  state.counters["modes"] = s.eq->size();
}

Eigen::MatrixXd monodromy(const Setup& s, const solve::PeriodicInterpolant& interp, const solve::TransitionLayout& layout,
                          long* steps, double rtol = 1e-11) {
  solve::OdeOptions o;
  o.relative_tolerance = rtol;
  o.absolute_tolerance = rtol * 1e-2;
  const solve::TransitionHistory h = solve::transition_history(
      [&interp](double t, Eigen::MatrixXd& M) { interp.evaluate(t, M); }, 2 * s.eq->size(), {2 * M_PI}, o, 2, layout);
  if (steps) *steps = h.steps;
  return h.phi.front();
}

solve::TransitionLayout column_by_column(const Setup& s) { return {.column_blocks = 2 * s.eq->size(), .newton = true}; }

enum class Integrator { Columns, Blocks, Magnus };

void bm_transition(benchmark::State& state, Integrator method, int order = 6) {
  Setup& s = setup(static_cast<int>(state.range(0)));
  if (s.A.empty()) s.A = state_matrices(s);
  const solve::PeriodicInterpolant interp(s.A);
  const bool columns = method == Integrator::Columns;
  const solve::TransitionLayout layout = columns ? column_by_column(s) : solve::TransitionLayout{};
  const double rtol = std::getenv("RTOL") ? std::atof(std::getenv("RTOL")) : 1e-11;
  long steps = 0;
  Eigen::MatrixXd phi;
  for (auto _ : state) {
    if (method == Integrator::Magnus) {
      solve::OdeOptions o;
      o.relative_tolerance = rtol;
      o.absolute_tolerance = rtol * 1e-2;
      solve::MagnusOptions mo;
      mo.order = order;
      const solve::TransitionHistory h = solve::magnus_transition_history(
          [&interp](double t, Eigen::MatrixXd& M) { interp.evaluate(t, M); }, 2 * s.eq->size(), {2 * M_PI}, o, mo);
      phi = h.phi.front();
      steps = h.steps;
    } else {
      phi = monodromy(s, interp, layout, &steps, rtol);
    }
    benchmark::DoNotOptimize(phi.data());
  }
  state.counters["modes"] = s.eq->size();
  state.counters[method == Integrator::Magnus ? "magnus_steps" : "cvode_steps"] = static_cast<double>(steps);
  if (!columns) state.counters["dphi"] = (phi - monodromy(s, interp, column_by_column(s), nullptr)).cwiseAbs().maxCoeff();
  if (std::getenv("IMRA_BENCH_REFERENCE")) {
    const Eigen::MatrixXd ref = monodromy(s, interp, column_by_column(s), nullptr, 1e-13);
    state.counters["err"] = (phi - ref).cwiseAbs().maxCoeff();
    state.counters["phi_max"] = ref.cwiseAbs().maxCoeff();
    // Largest change of a characteristic exponent (both sorted least stable first), per rev.
    const auto a = solve::characteristic_exponents(phi), b = solve::characteristic_exponents(ref);
    double d = 0.0;
    for (size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k].multiplier - b[k].multiplier) /
                                                           (2 * M_PI * std::abs(b[k].multiplier)));
    state.counters["deta"] = d;
  }
}
void bm_transition_columns(benchmark::State& state) { bm_transition(state, Integrator::Columns); }
void bm_transition_blocks(benchmark::State& state) { bm_transition(state, Integrator::Blocks); }
void bm_transition_magnus(benchmark::State& state) { bm_transition(state, Integrator::Magnus); }
void bm_transition_magnus4(benchmark::State& state) { bm_transition(state, Integrator::Magnus, 4); }

// Goal 2: response + all exponents at the prescribed controls, from rest; `magnus` false: both
// periodic solves by CVODE Adams in column blocks (the default before session 8).
void bm_response_and_exponents(benchmark::State& state, bool magnus) {
  Setup& s = setup(static_cast<int>(state.range(0)));
  const solve::ParallelEquations par(2);
  solve::QuasilinearizationOptions qo;
  qo.azimuths = kAzimuths;
  qo.parallel = &par;
  solve::PeriodicResponse rest;
  rest.psi = solve::uniform_azimuths(kAzimuths);
  rest.y = Eigen::MatrixXd::Zero(s.eq->size(), kAzimuths), rest.yd = rest.y, rest.ydd = rest.y;
  solve::StabilityOptions so;
  so.parallel = &par;
  qo.magnus = so.magnus = magnus;
  double iterations = 0, steps = 0;
  for (auto _ : state) {
    const solve::PeriodicResponse r = solve::quasilinearization(*s.eq, s.flight, rest, qo);
    if (!r.converged) state.SkipWithError("the response did not converge");
    const solve::StabilityResult st = solve::floquet_stability(*s.eq, s.flight, r, so);
    iterations = static_cast<double>(r.history.size());
    steps = static_cast<double>(st.steps);
    benchmark::DoNotOptimize(st.modes.data());
  }
  state.counters["modes"] = s.eq->size();
  state.counters["ql_iters"] = iterations;
  state.counters[magnus ? "magnus_steps" : "cvode_steps"] = steps;
}
void bm_response_and_exponents_magnus(benchmark::State& state) { bm_response_and_exponents(state, true); }
void bm_response_and_exponents_adams(benchmark::State& state) { bm_response_and_exponents(state, false); }

}  // namespace
}  // namespace imra

BENCHMARK(imra::bm_response_and_exponents_magnus)->Name("BM_ResponseAndExponents")->Arg(6)->Arg(9)->Arg(12)->Arg(17)
    ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(imra::bm_response_and_exponents_adams)->Name("BM_ResponseAndExponentsAdams")->Arg(6)->Arg(9)->Arg(12)->Arg(17)
    ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(imra::bm_linearization)->Name("BM_Linearization")->Arg(6)->Arg(9)->Arg(12)->Arg(17)->Unit(benchmark::kMillisecond);
BENCHMARK(imra::bm_state_matrices)->Name("BM_StateMatrices72")->Arg(6)->Arg(9)->Arg(12)->Arg(17)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(imra::bm_transition_columns)->Name("BM_TransitionMatrixColumns")->Arg(6)->Arg(9)->Arg(12)->Arg(17)->Unit(benchmark::kMillisecond)
    ->Iterations(3)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(imra::bm_transition_blocks)->Name("BM_TransitionMatrix")->Arg(6)->Arg(9)->Arg(12)->Arg(17)
    ->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(imra::bm_transition_magnus)->Name("BM_TransitionMatrixMagnus")->Arg(6)->Arg(9)->Arg(12)->Arg(17)
    ->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(imra::bm_transition_magnus4)->Name("BM_TransitionMatrixMagnus4")->Arg(6)->Arg(9)->Arg(12)->Arg(17)
    ->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK_MAIN();
