#include "solve/hub_loads.hpp"

#include <algorithm>
#include <cmath>

#include "solve/fourier.hpp"

namespace imra::solve {

namespace {

// A vector of the rotating frame turned into the shaft frame at azimuth psi (as to_shaft_frame).
Eigen::Vector3d to_shaft(const Eigen::Vector3d& v, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]};
}

}  // namespace

VibratoryHubLoads vibratory_hub_loads(const BladeEquations& eq, const PeriodicResponse& r, const FlightState& f,
                                      int multiples) {
  VibratoryHubLoads out;
  const int N = r.points(), B = eq.rotor().n_blades;
  out.blades = B;
  out.psi = r.psi;
  // Per-blade coefficient scale: RotorLoads = (B / (pi rho)) mean of the shaft-frame blade loads.
  const double per_blade = 1.0 / (M_PI * eq.rotor().air_density);
  out.root.resize(6, N);
  for (int j = 0; j < N; ++j) {
    const BladeEvaluation e = eq.evaluate_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f);
    out.root.col(j) << per_blade * e.hub.force, per_blade * e.hub.moment;
  }
  // The root loads of blade k at psi_j + 2 pi k / B: a grid point when B divides N, else the
  // trigonometric interpolant (harmonics up to N / 2, exact at the grid points).
  const bool on_grid = N % B == 0;
  const int H = N / 2;
  std::vector<Eigen::VectorXd> coefficients;
  if (!on_grid)
    for (int c = 0; c < 6; ++c) coefficients.push_back(harmonics_of(out.root.row(c).transpose(), H));
  auto root_at = [&](int j, int k) -> LoadVector {
    if (on_grid) return out.root.col((j + k * (N / B)) % N);
    const double psi = r.psi[static_cast<size_t>(j)] + kTwoPi * k / B;
    const HarmonicBasis b = harmonic_basis(H, psi);
    LoadVector v;
    for (int c = 0; c < 6; ++c) v[c] = b.e.dot(coefficients[static_cast<size_t>(c)]);
    return v;
  };
  out.hub = Eigen::MatrixXd::Zero(6, N);
  for (int j = 0; j < N; ++j) {
    for (int k = 0; k < B; ++k) {
      const double psi_k = r.psi[static_cast<size_t>(j)] + kTwoPi * k / B;
      const LoadVector L = root_at(j, k);
      out.hub.col(j).head<3>() += to_shaft(L.head<3>(), psi_k);
      out.hub.col(j).tail<3>() += to_shaft(L.tail<3>(), psi_k);
    }
  }
  out.scale = out.hub.cwiseAbs().maxCoeff();
  // Harmonics of the hub loads: the steady part, the pN/rev ones kept, the largest other one.
  out.highest_harmonic = std::max(0, (N - 1) / 2);
  std::vector<Eigen::VectorXd> c(6);
  for (int i = 0; i < 6; ++i) c[static_cast<size_t>(i)] = harmonics_of(out.hub.row(i).transpose(), out.highest_harmonic);
  for (int i = 0; i < 6; ++i) out.steady[i] = c[static_cast<size_t>(i)][0];
  for (int h = 1; h <= out.highest_harmonic; ++h) {
    if (h % B == 0) {
      if (h / B > multiples) continue;
      HubHarmonic m;
      m.order = h;
      for (int i = 0; i < 6; ++i) m.cos[i] = c[static_cast<size_t>(i)][2 * h - 1], m.sin[i] = c[static_cast<size_t>(i)][2 * h];
      out.harmonics.push_back(m);
    } else {
      for (int i = 0; i < 6; ++i)
        out.other_harmonics = std::max({out.other_harmonics, std::abs(c[static_cast<size_t>(i)][2 * h - 1]),
                                        std::abs(c[static_cast<size_t>(i)][2 * h])});
    }
  }
  return out;
}

}  // namespace imra::solve
