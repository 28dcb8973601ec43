#include "solve/periodic_response.hpp"

#include <cmath>

#include "solve/fourier.hpp"

namespace imra::solve {

Eigen::VectorXd PeriodicResponse::state(int j) const {
  const int n = size(), e = static_cast<int>(w.rows());
  Eigen::VectorXd x(2 * n + e);
  x.head(n) = y.col(j);
  x.segment(n, n) = yd.col(j);
  if (e) x.tail(e) = w.col(j);
  return x;
}

Eigen::VectorXd PeriodicResponse::rate(int j) const {
  const int n = size(), e = static_cast<int>(w.rows());
  Eigen::VectorXd x(2 * n + e);
  x.head(n) = yd.col(j);
  x.segment(n, n) = ydd.col(j);
  if (e) x.tail(e) = wd.col(j);
  return x;
}

void PeriodicResponse::set_state(int j, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot) {
  const int n = size(), e = static_cast<int>(x.size()) - 2 * n;
  y.col(j) = x.head(n);
  yd.col(j) = x.segment(n, n);
  ydd.col(j) = xdot.segment(n, n);
  if (e > 0) {
    if (w.rows() != e) w = Eigen::MatrixXd::Zero(e, points()), wd = w;
    w.col(j) = x.tail(e);
    wd.col(j) = xdot.tail(e);
  }
}

PeriodicResponse resample(const PeriodicResponse& r, int points) {
  PeriodicResponse out = r;
  const int n = r.size(), N = r.points(), H = (N - 1) / 2;
  out.psi = uniform_azimuths(points);
  out.y.resize(n, points), out.yd.resize(n, points), out.ydd.resize(n, points);
  const int e = static_cast<int>(r.w.rows());
  out.w.resize(e, points), out.wd.resize(e, points);
  for (int m = 0; m < e; ++m) {
    const Eigen::VectorXd c = harmonics_of(r.w.row(m).transpose(), H);
    for (int j = 0; j < points; ++j) {
      const HarmonicBasis b = harmonic_basis(H, out.psi[static_cast<size_t>(j)]);
      out.w(m, j) = b.e.dot(c), out.wd(m, j) = b.de.dot(c);
    }
  }
  for (int m = 0; m < n; ++m) {
    const Eigen::VectorXd c = harmonics_of(r.y.row(m).transpose(), H);
    for (int j = 0; j < points; ++j) {
      const HarmonicBasis b = harmonic_basis(H, out.psi[static_cast<size_t>(j)]);
      out.y(m, j) = b.e.dot(c), out.yd(m, j) = b.de.dot(c), out.ydd(m, j) = b.dde.dot(c);
    }
  }
  return out;
}

HubLoads to_shaft_frame(const HubLoads& h, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  auto rot = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]); };
  return {rot(h.force), rot(h.moment)};
}

RotorLoads rotor_loads(const BladeEquations& eq, const PeriodicResponse& r, const FlightState& f) {
  RotorLoads L;
  const int N = r.points();
  const double scale = eq.rotor().n_blades / (N * M_PI * eq.rotor().air_density);
  for (int j = 0; j < N; ++j) {
    const BladeEvaluation e = eq.evaluate_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f);
    const HubLoads s = to_shaft_frame(e.hub, r.psi[static_cast<size_t>(j)]);
    L.force += scale * s.force;
    L.moment += scale * s.moment;
  }
  return L;
}

double max_residual(const BladeEquations& eq, const PeriodicResponse& r, const FlightState& f) {
  double m = 0.0;
  for (int j = 0; j < r.points(); ++j)
    m = std::max(m, eq.evaluate_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f).residual.cwiseAbs().maxCoeff());
  return m;
}

}  // namespace imra::solve
