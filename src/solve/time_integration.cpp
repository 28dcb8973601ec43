#include "solve/time_integration.hpp"

#include <cmath>

#include "solve/fourier.hpp"
#include "solve/linear_periodic.hpp"
#include "solve/cvode_integrator.hpp"
#include "solve/quasilinearization.hpp"

namespace imra::solve {

PeriodicResponse time_integration(const BladeEquations& eq, const FlightState& f, const TimeIntegrationOptions& o,
                                  const Eigen::VectorXd* start) {
  const int n = eq.size(), ns = eq.state_size(), N = o.azimuths;
  PeriodicResponse r;
  r.method = "time integration";
  r.tolerance = o.tolerance;
  r.psi = uniform_azimuths(N);

  // Chord Jacobian: the monodromy of the equations linearized about the undeformed blade.
  PeriodicResponse zero;
  zero.psi = r.psi;
  zero.y = Eigen::MatrixXd::Zero(n, N), zero.yd = zero.y, zero.ydd = zero.y;
  zero.w = Eigen::MatrixXd::Zero(ns - 2 * n, N), zero.wd = zero.w;
  const std::vector<Eigen::MatrixXd> A0 = state_matrices(eq, f, zero);
  const std::vector<Eigen::VectorXd> b0(static_cast<size_t>(N), Eigen::VectorXd::Zero(ns));
  OdeOptions lo;
  lo.relative_tolerance = 1e-9;
  const Eigen::MatrixXd P = solve_linear_periodic(A0, b0, lo).monodromy;
  const Eigen::PartialPivLU<Eigen::MatrixXd> chord(Eigen::MatrixXd::Identity(ns, ns) - P);

  // The state form x' = f(psi, x) with its Jacobian (BladeEquations).
  OdeProblem p;
  p.size = ns;
  p.rhs = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) { dx = eq.state_rate(x, t, f); };
  p.jacobian = [&](double t, const Eigen::VectorXd& x, Eigen::MatrixXd& J) { J = eq.state_jacobian(x, t, f); };
  OdeOptions ode;
  ode.stiff = false;  // Adams: the blade's modes are lightly damped oscillators, not stiff
  ode.relative_tolerance = o.ode_tolerance;
  ode.absolute_tolerance = 1e-3 * o.ode_tolerance;
  std::vector<double> times;
  for (int j = 1; j <= N; ++j) times.push_back(kTwoPi * j / N);

  Eigen::VectorXd x0 = start && start->size() == ns ? *start : Eigen::VectorXd::Zero(ns);
  for (int rev = 1; rev <= o.max_revolutions; ++rev) {
    const OdeSolution s = integrate_ode(p, 0.0, x0, times, ode);
    const Eigen::VectorXd gap = s.states.back() - x0;
    const double g = gap.cwiseAbs().maxCoeff();
    r.history.push_back({rev, g, 0.0, "revolution " + std::to_string(rev) + ", " + std::to_string(s.steps) + " steps"});
    if (g <= o.tolerance) {
      r.y.resize(n, N), r.yd.resize(n, N), r.ydd.resize(n, N);
      for (int j = 0; j < N; ++j) {
        const Eigen::VectorXd& x = j == 0 ? x0 : s.states[static_cast<size_t>(j - 1)];
        r.set_state(j, x, eq.state_rate(x, r.psi[static_cast<size_t>(j)], f));
      }
      r.converged = true;
      return r;
    }
    const Eigen::VectorXd dx = chord.solve(gap);
    r.history.back().correction = dx.cwiseAbs().maxCoeff();
    x0 += dx;
  }
  return r;
}

}  // namespace imra::solve
