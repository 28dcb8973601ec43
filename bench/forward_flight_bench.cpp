// Benchmarks of the forward-flight analysis (doc/benchmarks.md, "Forward flight"): the building
// blocks of one quasilinearization iteration and of one stability point, on
// each structural path.
//
// The blade is the baseline blade (model::baseline_rotor(), untwisted) with
// Lock number 5.5 (air density 5.5 / 3 / (2 pi c), c = 0.055), 10 beam
// elements and the default modal basis fem::select_modal_basis(modes, {}):
// 2 lag, 3 flap and 1 torsion rotating modes (6 modal coordinates). The flight
// condition is mu = 0.3, propulsive trim with C_W 0.005, f/A 0.01, h_cg 0.2 R,
// uniform Glauert inflow, the linear airfoil. For each path the setup (once,
// not timed) trims the rotor by coupled harmonic balance
// (trim_harmonic_balance, 6 harmonics) and converges the quasilinearization
// response on 72 azimuths at the trimmed flight state.
//
// Names (<path>: explicit = EXPLICIT with the ANALYTIC structural Jacobian,
// semi_implicit = SEMIIMP with AD, fully_implicit = IMPLICIT with AD):
//   BM_BladeEvaluate/<path>         BladeEquations::evaluate at one azimuth (R and hub loads)
//   BM_MassMatrix/<path>            BladeEquations::mass_matrix at one azimuth (M and R(y, y', 0))
//   BM_BladeLinearization/<path>    BladeEquations::linearize at one azimuth (R, K, C, M, hub Jacobian)
//   BM_StateMatrices/<path>         state_matrices on 72 azimuths (72 linearizations + A = [0 I; -M^-1 K -M^-1 C])
//   BM_LinearPeriodicSolve/<path>   solve_linear_periodic on the 72 sampled A, b of one QL iteration
//   BM_QuasilinearizationIteration/<path>  quasilinearization, max_iterations = 1, from the trim response
//   BM_TransitionMatrix/<path>      transition_matrix on the interpolated A(psi) (rtol 1e-11)
//   BM_FloquetTransitionMatrix/<path>  floquet_stability on the converged response (72 azimuths),
//                                   given as y, y', y'' only: its 72 linearizations + the transition matrix
//   BM_HarmonicBalanceTrim/<path>   trim_harmonic_balance from the problem's initial guess (the
//                                   first stage of a stability point)
//   BM_StabilityPoint/<path>        solve_forward_flight of one point: trim + QL response with the
//                                   trim corrections + Floquet, from a cold start
//
// The solvers that integrate with CVODE use 2 threads (the transition matrix
// columns), so those benchmarks report wall-clock (real) time and the CPU time
// of the whole process. See doc/benchmarks.md.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchmark_blade.hpp"
#include "fem/rotating_modes.hpp"
#include "model/analysis_case.hpp"
#include "model/forward_flight.hpp"
#include "model/structural_options.hpp"
#include "model/uniform_rotor.hpp"
#include "solve/blade_equations.hpp"
#include "solve/floquet.hpp"
#include "solve/forward_flight.hpp"
#include "solve/fourier.hpp"
#include "solve/linear_periodic.hpp"
#include "solve/periodic_response.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/stability.hpp"
#include "solve/harmonic_balance_trim.hpp"

namespace {

using namespace imra;

constexpr int kElements = 10;
constexpr int kAzimuths = 72;
constexpr double kAdvanceRatio = 0.3;
// The azimuth of the single-azimuth benchmarks: sample 9 of 72 (psi = 45 deg).
constexpr int kSample = 9;
constexpr double kStabilityTolerance = 1e-11;  // FLOQUET default (model::StabilitySpec)

enum class Path { Explicit, SemiImplicit, FullyImplicit };
const Path kAllPaths[] = {Path::Explicit, Path::SemiImplicit, Path::FullyImplicit};

std::string path_name(Path p) {
  switch (p) {
    case Path::Explicit:
      return "explicit";
    case Path::SemiImplicit:
      return "semi_implicit";
    case Path::FullyImplicit:
      return "fully_implicit";
  }
  return "?";
}

model::StructuralOptions options_for(Path p) {
  model::StructuralOptions o;
  switch (p) {
    case Path::Explicit:
      o.path = model::StructuralPath::Explicit;
      o.jacobian = model::JacobianMethod::Analytic;
      break;
    case Path::SemiImplicit:
      o.path = model::StructuralPath::SemiImplicit;
      o.jacobian = model::JacobianMethod::Automatic;
      break;
    case Path::FullyImplicit:
      o.path = model::StructuralPath::FullyImplicit;
      o.jacobian = model::JacobianMethod::Automatic;
      break;
  }
  return o;
}

model::RotorModel rotor() { return bench::benchmark_rotor(); }
model::TrimSpec trim_spec() { return bench::benchmark_trim(); }

// The linear periodic system of one quasilinearization iteration about the
// response r, as quasilinearization() builds it (src/solve/quasilinearization.cpp):
// x' = A x + b with A = [0 I; -M^-1 K  -M^-1 C] and b = (0, M^-1 (K y + C y' + M y'' - R)).
void linear_system(const solve::BladeEquations& eq, const solve::FlightState& f, const solve::PeriodicResponse& r,
                   std::vector<Eigen::MatrixXd>& A, std::vector<Eigen::VectorXd>& b) {
  A.clear(), b.clear();
  for (int j = 0; j < r.points(); ++j) {
    const solve::StateLinearization s = eq.linearize_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f);
    A.push_back(s.A);
    b.push_back(s.b);
  }
}

// Everything a path's benchmarks need, built once (not timed).
struct Setup {
  model::RotorModel rotor;
  fem::ModalSolution modes;
  std::vector<int> basis;
  model::StructuralOptions structure;
  std::unique_ptr<solve::BladeEquations> eq;
  solve::TrimResult trim;
  solve::FlightState flight;
  solve::PeriodicResponse start;         // the trim's response resampled to 72 azimuths
  solve::PeriodicResponse converged;     // QL response at the trimmed flight state
  std::vector<Eigen::MatrixXd> A_start;  // one QL iteration's linear system about `start`
  std::vector<Eigen::VectorXd> b_start;
  std::vector<Eigen::MatrixXd> A_converged;  // state matrices about `converged`
  std::unique_ptr<solve::PeriodicInterpolant> interpolant;

  explicit Setup(Path p) : rotor(::rotor()), structure(options_for(p)) {
    modes = fem::rotating_modes(rotor, kElements, 0.0);
    basis = fem::select_modal_basis(modes, {});
    eq = std::make_unique<solve::BladeEquations>(rotor, modes, basis, kElements, structure, solve::AeroOptions{});
    const solve::TrimProblem tp(*eq, trim_spec(), kAdvanceRatio);
    trim = solve::trim_harmonic_balance(*eq, tp, solve::HarmonicBalanceOptions{});
    if (!trim.converged) throw std::runtime_error("setup: the trim did not converge: " + trim.message);
    flight = trim.flight;
    start = solve::resample(trim.response, kAzimuths);
    solve::QuasilinearizationOptions qo;
    qo.azimuths = kAzimuths;
    converged = solve::quasilinearization(*eq, flight, start, qo);
    if (!converged.converged) throw std::runtime_error("setup: the quasilinearization did not converge");
    linear_system(*eq, flight, start, A_start, b_start);
    A_converged = solve::state_matrices(*eq, flight, converged);
    interpolant = std::make_unique<solve::PeriodicInterpolant>(A_converged);
  }
};

const Setup& setup(Path p) {
  static std::map<Path, std::unique_ptr<Setup>> cache;
  auto& s = cache[p];
  if (!s) s = std::make_unique<Setup>(p);
  return *s;
}

// --- one azimuth -------------------------------------------------------------

void bm_evaluate(benchmark::State& state, Path p) {
  const Setup& s = setup(p);
  const auto& r = s.converged;
  for (auto _ : state) {
    solve::BladeEvaluation e =
        s.eq->evaluate(r.y.col(kSample), r.yd.col(kSample), r.ydd.col(kSample), r.psi[kSample], s.flight);
    benchmark::DoNotOptimize(e.residual.data());
    benchmark::ClobberMemory();
  }
  state.counters["modes"] = s.eq->size();
}

void bm_mass_matrix(benchmark::State& state, Path p) {
  const Setup& s = setup(p);
  const auto& r = s.converged;
  Eigen::VectorXd R0;
  for (auto _ : state) {
    Eigen::MatrixXd M = s.eq->mass_matrix(r.y.col(kSample), r.yd.col(kSample), r.psi[kSample], s.flight, &R0);
    benchmark::DoNotOptimize(M.data());
    benchmark::DoNotOptimize(R0.data());
    benchmark::ClobberMemory();
  }
}

void bm_linearize(benchmark::State& state, Path p) {
  const Setup& s = setup(p);
  const auto& r = s.converged;
  for (auto _ : state) {
    solve::BladeLinearization L =
        s.eq->linearize(r.y.col(kSample), r.yd.col(kSample), r.ydd.col(kSample), r.psi[kSample], s.flight);
    benchmark::DoNotOptimize(L.K.data());
    benchmark::ClobberMemory();
  }
}

// --- one quasilinearization iteration ------------------------------------------

void bm_state_matrices(benchmark::State& state, Path p) {
  const Setup& s = setup(p);
  for (auto _ : state) {
    std::vector<Eigen::MatrixXd> A = solve::state_matrices(*s.eq, s.flight, s.start);
    benchmark::DoNotOptimize(A.data());
    benchmark::ClobberMemory();
  }
}

solve::OdeOptions ql_ode_options() {
  // As quasilinearization() sets them from QuasilinearizationOptions::ode_tolerance.
  const solve::QuasilinearizationOptions qo;
  solve::OdeOptions o;
  o.relative_tolerance = qo.ode_tolerance;
  o.absolute_tolerance = 1e-3 * qo.ode_tolerance;
  return o;
}

void bm_linear_periodic(benchmark::State& state, Path p) {
  const Setup& s = setup(p);
  const solve::OdeOptions o = ql_ode_options();
  long steps = 0;
  for (auto _ : state) {
    solve::LinearPeriodicSolution sol = solve::solve_linear_periodic(s.A_start, s.b_start, o);
    steps = sol.steps;
    benchmark::DoNotOptimize(sol.x.data());
    benchmark::ClobberMemory();
  }
  state.counters["cvode_steps"] = static_cast<double>(steps);
}

void bm_ql_iteration(benchmark::State& state, Path p) {
  const Setup& s = setup(p);
  solve::QuasilinearizationOptions o;
  o.azimuths = kAzimuths;
  o.max_iterations = 1;
  double residual = 0.0;
  for (auto _ : state) {
    solve::PeriodicResponse r = solve::quasilinearization(*s.eq, s.flight, s.start, o);
    if (r.history.size() != 1) state.SkipWithError("not exactly one quasilinearization iteration");
    residual = r.history.empty() ? 0.0 : r.history.back().residual;
    benchmark::DoNotOptimize(r.y.data());
    benchmark::ClobberMemory();
  }
  state.counters["max_R"] = residual;  // max |R| of the start (the trim response on 72 azimuths)
}

// --- Floquet stability -----------------------------------------------------------

void bm_transition(benchmark::State& state, Path p) {
  const Setup& s = setup(p);
  solve::TransitionOptions o;
  o.relative_tolerance = kStabilityTolerance;
  o.absolute_tolerance = 1e-2 * kStabilityTolerance;  // as floquet_stability()
  const solve::PeriodicInterpolant& interp = *s.interpolant;
  long steps = 0;
  for (auto _ : state) {
    solve::TransitionMatrix T = solve::transition_matrix(
        [&interp](double psi, Eigen::MatrixXd& M) { interp.evaluate(psi, M); }, 2 * s.eq->size(), o);
    steps = T.steps;
    benchmark::DoNotOptimize(T.phi.data());
    benchmark::ClobberMemory();
  }
  state.counters["cvode_steps"] = static_cast<double>(steps);
}

// Floquet on the converged response: its own 72 linearizations and the transition matrix.
void bm_floquet(benchmark::State& state, Path p) {
  const Setup& s = setup(p);
  const solve::PeriodicResponse& r0 = s.converged;
  long steps = 0;
  for (auto _ : state) {
    solve::StabilityResult r = solve::floquet_stability(*s.eq, s.flight, r0, kStabilityTolerance);
    steps = r.steps;
    benchmark::DoNotOptimize(r.modes.data());
    benchmark::ClobberMemory();
  }
  state.counters["cvode_steps"] = static_cast<double>(steps);
}

// --- one complete stability point --------------------------------------------------

void bm_trim(benchmark::State& state, Path p) {
  const Setup& s = setup(p);
  const solve::TrimProblem tp(*s.eq, trim_spec(), kAdvanceRatio);
  double iterations = 0;
  for (auto _ : state) {
    solve::TrimResult t = solve::trim_harmonic_balance(*s.eq, tp, solve::HarmonicBalanceOptions{});
    if (!t.converged) state.SkipWithError("the trim did not converge");
    iterations = static_cast<double>(t.history.size());
    benchmark::DoNotOptimize(t.variables.data());
    benchmark::ClobberMemory();
  }
  state.counters["trim_iters"] = iterations;
}

model::AnalysisCase stability_case(Path p) {
  model::AnalysisCase ac;
  ac.name = "bench";
  ac.rotor = rotor();
  ac.n_elements = kElements;
  ac.structure = options_for(p);
  model::ForwardFlightCase& ff = ac.forward;
  ff.requested = true;
  ff.advance_ratio = kAdvanceRatio;
  ff.trim = trim_spec();
  ff.response.method = model::ResponseMethod::Quasilinearization;
  ff.response.azimuths = kAzimuths;
  ff.stability.requested = true;
  ff.stability.tolerance = kStabilityTolerance;
  return ac;
}

void bm_stability_point(benchmark::State& state, Path p) {
  const model::AnalysisCase ac = stability_case(p);
  const fem::ModalSolution modes = fem::rotating_modes(ac.rotor, kElements, 0.0);
  const std::vector<int> basis = fem::select_modal_basis(modes, {});
  double trim_iterations = 0, ql_iterations = 0, corrections = 0, ql_total = 0;
  for (auto _ : state) {
    solve::ForwardFlightResults res = solve::solve_forward_flight(ac, ac.rotor, modes, basis);
    if (res.points.size() != 1 || !res.points.front().ok() || !res.points.front().stability) {
      state.SkipWithError(
          ("the stability point failed: " + (res.points.empty() ? std::string("no point") : res.points.front().failure))
              .c_str());
      break;
    }
    const solve::FlightPoint& fp = res.points.front();
    trim_iterations = static_cast<double>(fp.trim.history.size());
    ql_iterations = static_cast<double>(fp.response.history.size());
    corrections = static_cast<double>(fp.corrections.size());
    ql_total = static_cast<double>(fp.timing.response_iterations);
    benchmark::DoNotOptimize(res.points.data());
    benchmark::ClobberMemory();
  }
  state.counters["trim_iters"] = trim_iterations;
  state.counters["ql_iters_last"] = ql_iterations;  // of the last response solve
  state.counters["ql_solves"] = corrections;        // response solves (1 + trim corrections)
  state.counters["ql_iters"] = ql_total;            // QL iterations of all the solves (chord and Newton)
}

// --- registration ----------------------------------------------------------------

// IMRA_BENCH_ITERATIONS=N fixes every benchmark's iteration count (no
// calibration runs), so that instruction counts under valgrind --tool=callgrind
// divide exactly by N (doc/benchmarks.md).
int fixed_iterations() {
  const char* s = std::getenv("IMRA_BENCH_ITERATIONS");
  return s ? std::max(0, std::atoi(s)) : 0;
}

enum class Speed { Fast, Slow, VerySlow };

template <typename Fn>
void add(const std::string& name, Fn fn, Path p, Speed speed, bool threaded) {
  benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(name.c_str(), fn, p);
  b->Unit(speed == Speed::Fast ? benchmark::kMicrosecond : benchmark::kMillisecond);
  if (threaded) b->UseRealTime()->MeasureProcessCPUTime();
  if (const int n = fixed_iterations(); n > 0)
    b->Iterations(n);
  else if (speed == Speed::Slow)
    b->MinTime(2.0);
  else if (speed == Speed::VerySlow)
    b->Iterations(3);
}

void register_all() {
  for (Path p : kAllPaths) add("BM_BladeEvaluate/" + path_name(p), bm_evaluate, p, Speed::Fast, false);
  for (Path p : kAllPaths) add("BM_MassMatrix/" + path_name(p), bm_mass_matrix, p, Speed::Fast, false);
  for (Path p : kAllPaths) add("BM_BladeLinearization/" + path_name(p), bm_linearize, p, Speed::Fast, false);
  for (Path p : kAllPaths) add("BM_StateMatrices/" + path_name(p), bm_state_matrices, p, Speed::Slow, false);
  for (Path p : kAllPaths) add("BM_LinearPeriodicSolve/" + path_name(p), bm_linear_periodic, p, Speed::Slow, true);
  for (Path p : kAllPaths) add("BM_QuasilinearizationIteration/" + path_name(p), bm_ql_iteration, p, Speed::Slow, true);
  for (Path p : kAllPaths) add("BM_TransitionMatrix/" + path_name(p), bm_transition, p, Speed::Slow, true);
  for (Path p : kAllPaths) add("BM_FloquetTransitionMatrix/" + path_name(p), bm_floquet, p, Speed::Slow, true);
  for (Path p : kAllPaths) add("BM_HarmonicBalanceTrim/" + path_name(p), bm_trim, p, Speed::VerySlow, false);
  for (Path p : kAllPaths) add("BM_StabilityPoint/" + path_name(p), bm_stability_point, p, Speed::VerySlow, true);
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
