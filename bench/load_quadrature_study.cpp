// The load-quadrature study of doc/theory/blade-equations.md ("Load quadrature"): the converged
// point (trim, QL response on 72 azimuths, Floquet exponents) with each number of Gauss points per
// load interval given on the command line, on the benchmark blade of forward_flight_bench.cpp
// (baseline rotor, Lock 5.5, 10 elements, 6 modes, fully implicit, mu 0.3, propulsive trim; trim
// and QL to 1e-10). Environment: NOREV=1 turns reversed flow off, MU=x sets the advance ratio.
// Not a benchmark (no timing): built with the benchmarks, run by hand:
//   build/bin/imra_load_quadrature_study 3 4 5 6 8 12
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include "benchmark_blade.hpp"
#include "fem/rotating_modes.hpp"
#include "solve/blade_equations.hpp"
#include "solve/harmonic_balance_trim.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/stability.hpp"
using namespace imra;
int main(int argc, char** argv) {
  const model::RotorModel r = bench::benchmark_rotor();
  const fem::ModalSolution modes = fem::rotating_modes(r, 10, 0.0);
  const std::vector<int> basis = fem::select_modal_basis(modes, {});
  model::StructuralOptions o;
  o.path = model::StructuralPath::FullyImplicit;
  o.jacobian = model::JacobianMethod::Automatic;
  const model::TrimSpec t = bench::benchmark_trim();
  double mu = 0.3;
  for (int a = 1; a < argc; ++a) {
    solve::AeroOptions ao;
    ao.load_gauss_points = std::atoi(argv[a]);
    if (std::getenv("NOREV")) ao.reverse_flow = false;
    if (std::getenv("MU")) mu = std::atof(std::getenv("MU"));
    solve::BladeEquations eq(r, modes, basis, 10, o, ao);
    const solve::TrimProblem tp(eq, t, mu);
    solve::HarmonicBalanceOptions ho;
    ho.tolerance = 1e-10;
    const solve::TrimResult tr = solve::trim_harmonic_balance(eq, tp, ho);
    solve::QuasilinearizationOptions qo;
    qo.tolerance = 1e-10;
    const solve::PeriodicResponse resp = solve::quasilinearization(eq, tr.flight, solve::resample(tr.response, 72), qo);
    if (!tr.converged || !resp.converged) {
      std::fprintf(stderr, "G=%d: the trim or the response did not converge: %s\n", ao.load_gauss_points,
                   tr.message.c_str());
      return 3;
    }
    const solve::StabilityResult s = solve::floquet_stability(eq, tr.flight, resp, 1e-11);
    std::printf("G=%d trim", ao.load_gauss_points);
    for (int i = 0; i < tr.variables.size(); ++i) std::printf(" %.12e", tr.variables[i]);
    std::printf(" tipw %.12e\n", eq.tip_deflection(resp.y.col(0))[1]);
    for (const auto& m : s.modes) std::printf("G=%d %s %.12e %.12e\n", ao.load_gauss_points, m.mode.c_str(), m.real, m.frequency);
  }
}
