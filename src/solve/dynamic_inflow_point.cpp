#include "solve/dynamic_inflow_point.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

#include "aero/peters_he.hpp"

namespace imra::solve {

Eigen::Vector2d closure_weights(model::InflowClosure c, int n) {
  switch (c) {
    case model::InflowClosure::Coincident: return {n, n};
    case model::InflowClosure::Collective: return {n, 0.0};
    case model::InflowClosure::Cyclic: return {0.0, 0.5 * n};
    case model::InflowClosure::Differential: return {0.0, n};
  }
  return {0.0, 0.0};
}

int closure_group(model::InflowClosure c, int n) {
  switch (c) {
    case model::InflowClosure::Coincident: return -1;
    case model::InflowClosure::Collective: return 0;
    case model::InflowClosure::Cyclic: return 1;
    case model::InflowClosure::Differential:
      if (n % 2 != 0) throw std::invalid_argument("closure_group: an odd rotor has no differential group");
      return n / 2;
  }
  return -1;
}

aero::FiniteStateInflow dynamic_inflow_model(const model::DynamicInflowSpec& spec, const aero::DiskFlow& flow) {
  aero::FiniteStateInflow m;
  switch (spec.model) {
    case model::DynamicInflowModel::PittPeters: m = aero::pitt_peters_states(aero::pitt_peters(flow)); break;
    case model::DynamicInflowModel::PetersHe: m = aero::peters_he(flow, spec.harmonics, spec.highest_power); break;
    case model::DynamicInflowModel::None: throw std::invalid_argument("dynamic_inflow_model: no model");
  }
  m.apparent_mass *= spec.mass_scale;
  return m;
}

aero::DiskFlow disk_flow(const FlightState& f) {
  const aero::Inflow& in = f.stream.inflow;
  return {std::hypot(f.stream.mu_x, f.stream.mu_y), in.total(), in.lambda_induced};
}

namespace {
// The blade's aerodynamic hub loads at every azimuth of the response (with the response's own extra
// states, e.g. the airfoil states of AIRSTAT RESPONSE YES, in the flight state).
std::vector<HubLoads> aerodynamic_loads(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r) {
  std::vector<HubLoads> a(static_cast<size_t>(r.points()));
  for (int j = 0; j < r.points(); ++j)
    a[static_cast<size_t>(j)] = eq.aerodynamic_hub_loads(r.y.col(j), r.yd.col(j), r.ydd.col(j), r.psi[static_cast<size_t>(j)],
                                                         r.w.rows() ? eq.with_extra_states(f, r.state(j)) : f);
  return a;
}
// The inflow loads (10) of every azimuth with the closure weights (k_T, k_M).
std::vector<Eigen::Vector3d> weighted_loads(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                            const std::vector<HubLoads>& a, double kT, double kM) {
  FlightState w = f;
  w.inflow_states.thrust_weight = kT, w.inflow_states.moment_weight = kM;
  std::vector<Eigen::Vector3d> c(a.size());
  for (size_t j = 0; j < a.size(); ++j) c[j] = eq.inflow_loads(a[j], r.psi[j], w);
  return c;
}
Eigen::Vector3d mean(const std::vector<Eigen::Vector3d>& c) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& x : c) m += x / static_cast<double>(c.size());
  return m;
}
}  // namespace

Eigen::Vector3d mean_inflow_loads(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r) {
  const double N = eq.rotor().n_blades;
  return mean(weighted_loads(eq, f, r, aerodynamic_loads(eq, f, r), N, N));
}

double steady_inflow_mismatch(const FlightState& f, const Eigen::Vector3d& C, double lambda_ref) {
  const aero::Inflow& in = f.stream.inflow;
  const Eigen::Vector3d steady =
      aero::steady_pitt_peters(std::hypot(f.stream.mu_x, f.stream.mu_y), in.lambda_free, C).lambda;
  const Eigen::Vector3d trim = in.lambda_induced * Eigen::Vector3d(1.0, in.kx, in.ky);
  return (steady - trim).cwiseAbs().maxCoeff() / lambda_ref;
}

DynamicInflowPoint dynamic_inflow_point(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                        const model::DynamicInflowSpec& spec) {
  DynamicInflowPoint p;
  p.spec = spec;
  const aero::Inflow& in = f.stream.inflow;
  const double mu = std::hypot(f.stream.mu_x, f.stream.mu_y);
  p.model = aero::pitt_peters(disk_flow(f));
  p.model.M *= spec.mass_scale;
  p.trim_states = in.lambda_induced * Eigen::Vector3d(1.0, in.kx, in.ky);

  // The rotor's mean aerodynamic loads over the response (the N blades at their own azimuths) and the
  // pN/rev loads of the rotor with the states' periodic answer to them (the harmonics the response leaves
  // out), by the Pitt–Peters model whatever the stability's.
  const int N = eq.rotor().n_blades, J = r.points();
  const Eigen::Vector2d k = closure_weights(spec.closure, N);
  const std::vector<HubLoads> a = aerodynamic_loads(eq, f, r);
  p.mean_loads = mean(weighted_loads(eq, f, r, a, N, N));
  const std::vector<Eigen::Vector3d> one = weighted_loads(eq, f, r, a, 1.0, 1.0);
  for (int order = N; 2 * order < J; order += N) {
    DynamicInflowPoint::Harmonic h;
    h.order = order;
    for (int j = 0; j < J; ++j)
      h.loads += (2.0 * N / J) * std::polar(1.0, -order * r.psi[static_cast<size_t>(j)]) *
                 one[static_cast<size_t>(j)].cast<std::complex<double>>();
    const Eigen::Matrix3cd K = std::complex<double>(0.0, order) * p.model.M.cast<std::complex<double>>() +
                               p.model.L_inverse.cast<std::complex<double>>();
    h.states = K.partialPivLu().solve(h.loads);
    p.harmonics.push_back(h);
  }
  p.steady_states = aero::steady_pitt_peters(mu, in.lambda_free, p.mean_loads).lambda;

  // The stability's states: the model's M a' + L^-1 a = tau - tau_ref, tau_ref the closure's mean drive over
  // the response (so that a = 0 is the response's own inflow on average).
  p.equations.model = dynamic_inflow_model(spec, disk_flow(f));
  p.equations.thrust_weight = k[0];
  p.equations.moment_weight = k[1];
  p.equations.blades = N;
  p.equations.group = closure_group(spec.closure, N);
  p.equations.reference = Eigen::VectorXd::Zero(p.equations.size());
  FlightState g = f;
  g.inflow_states = p.equations;
  for (int j = 0; j < J; ++j)
    p.equations.reference += eq.inflow_drive(r.y.col(j), r.yd.col(j), r.ydd.col(j), r.psi[static_cast<size_t>(j)],
                                             r.w.rows() ? eq.with_extra_states(g, r.state(j)) : g) /
                             static_cast<double>(J);
  return p;
}

}  // namespace imra::solve
