#include "app/point_archive.hpp"

#include <gtest/gtest.h>

#include "aero/peters_he.hpp"

#include <stdexcept>

namespace imra::app {

// Two points (one converged with its exponents, one failed) survive the trip through
// bytes: every field compared, and the bytes of the copy equal the original's.
TEST(PointArchive, RoundTripKeepsEveryField) {
  std::vector<solve::FlightPoint> pts(2);
  solve::FlightPoint& a = pts[0];
  a.value = 0.25, a.label = "mu = 0.250", a.advance_ratio = 0.25;
  a.trim.converged = true, a.trim.message = "ok";
  a.trim.history = {{0, 1.5, 2.5, 3.5}, {1, 1e-19, 2e-9, 3e-7}};
  a.trim.variables = Eigen::VectorXd::LinSpaced(6, 0.1, 0.6);
  a.trim.reduced_jacobian = Eigen::MatrixXd::Random(6, 6);
  a.flight.controls.theta1s = -0.03, a.flight.stream.mu_x = 0.25, a.flight.stream.inflow.kx = 0.7;
  a.response.method = "quasilinearization", a.response.psi = {0.0, 3.14};
  a.response.y = Eigen::MatrixXd::Random(6, 2), a.response.history = {{1, 1e-9, 2e-9, "converged"}};
  a.tip = Eigen::MatrixXd::Random(3, 2);
  a.loads.force = {1e-3, 2e-3, 5e-3};
  a.checks = {{"harmonic balance", true, 1e-7, 0.1, "3 iterations"}};
  a.corrections = {{0, 1e-9, 2e-9}};
  solve::StabilityResult s;
  s.labels = {"LAG1"};
  s.route = "eigenvalues of the constant A (axisymmetric condition)";
  solve::IdentifiedExponent e;
  e.exponent.multiplier = {0.5, -0.25}, e.exponent.eigenvector = Eigen::VectorXcd::Random(2);
  e.participation = {1.0}, e.damping = -0.01, e.frequency = 0.73;
  s.all = {e};
  s.modes.resize(1);
  s.modes[0].mode = "LAG1", s.modes[0].real = -0.01, s.modes[0].found = true, s.modes[0].continued = true;
  a.stability = s;
  pts[1].status = "trim failed", pts[1].failure = "the trim did not converge:\n  iter ...";
  const std::string bytes = pack_points(pts);
  const std::vector<solve::FlightPoint> back = unpack_points(bytes);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(pack_points(back), bytes);
  EXPECT_EQ(back[0].label, a.label);
  EXPECT_EQ(back[0].trim.reduced_jacobian, a.trim.reduced_jacobian);
  EXPECT_EQ(back[0].trim.history[1].cost, 1e-19);
  EXPECT_EQ(back[0].response.y, a.response.y);
  EXPECT_EQ(back[0].flight.stream.inflow.kx, 0.7);
  ASSERT_TRUE(back[0].stability.has_value());
  EXPECT_EQ(back[0].stability->all[0].exponent.eigenvector, e.exponent.eigenvector);
  EXPECT_EQ(back[0].stability->route, s.route);
  EXPECT_TRUE(back[0].stability->modes[0].continued);
  EXPECT_FALSE(back[1].ok());
  EXPECT_EQ(back[1].failure, pts[1].failure);
  EXPECT_FALSE(back[1].stability.has_value());
}

// The optional results of a point (hub loads, dynamic inflow, the rotor's inflow stability, the
// timing) travel too: a distributed run's rank 0 writes them for the other ranks' points.
TEST(PointArchive, OptionalResultsTravel) {
  std::vector<solve::FlightPoint> pts(1);
  solve::FlightPoint& a = pts[0];
  solve::VibratoryHubLoads h;
  h.blades = 4, h.psi = {0.0, 1.0}, h.root = Eigen::MatrixXd::Random(6, 2), h.hub = Eigen::MatrixXd::Random(6, 2);
  h.steady[2] = 5e-3, h.harmonics = {{4, solve::LoadVector::Constant(1e-5), solve::LoadVector::Constant(-2e-5)}};
  h.highest_harmonic = 17, h.other_harmonics = 1e-15, h.scale = 6e-3;
  a.hub = h;
  solve::DynamicInflowPoint d;
  d.spec.model = model::DynamicInflowModel::PittPeters, d.spec.closure = model::InflowClosure::Collective;
  d.spec.steady_base = false, d.spec.rotor = true, d.spec.mass_scale = 0.5;
  d.model = aero::pitt_peters({0.2, 0.03, 0.02});
  // The stability's states: a Peters-He model (any finite-state model's fields) with its closure group.
  d.spec.model = model::DynamicInflowModel::PetersHe;
  d.equations.model = aero::peters_he({0.2, 0.03, 0.02}, 2, 3);
  d.equations.reference = Eigen::VectorXd::LinSpaced(d.equations.model.size(), 1e-3, -1e-3);
  d.equations.thrust_weight = 4, d.equations.moment_weight = 2, d.equations.group = 2, d.equations.blades = 4;
  d.spec.harmonics = 2, d.spec.highest_power = 3;
  d.mean_loads = {5e-3, 1e-6, 2e-6}, d.trim_states = {0.02, 0.01, 0.0}, d.steady_states = {0.021, 0.011, 1e-4};
  a.inflow = d;
  solve::RotorInflowStability r;
  r.blades = 4, r.modes = 1, r.states = 11, r.state_labels = {"LAG1", "INFL0", "INFL1C", "INFL1S"}, r.steps = 99;
  solve::RotorExponent e;
  e.exponent.exponent = {-0.01, 0.28}, e.frequency = 0.72, e.mode = 0, e.group = 1, e.label = "LAG1 p=1";
  e.participation = {0.9, 0.1, 0.0, 0.0}, e.group_share = {0.0, 1.0, 0.0, 0.0};
  r.exponents = {e};
  a.rotor_inflow = r;
  a.timing.point_cpu = 1.25, a.timing.response_iterations = 7;
  const std::string bytes = pack_points(pts);
  const std::vector<solve::FlightPoint> back = unpack_points(bytes);
  EXPECT_EQ(pack_points(back), bytes);
  ASSERT_TRUE(back[0].hub && back[0].inflow && back[0].rotor_inflow);
  EXPECT_EQ(back[0].hub->root, h.root);
  EXPECT_EQ(back[0].hub->harmonics[0].sin, h.harmonics[0].sin);
  EXPECT_EQ(back[0].inflow->spec.closure, model::InflowClosure::Collective);
  EXPECT_FALSE(back[0].inflow->spec.steady_base);
  EXPECT_EQ(back[0].inflow->model.L, d.model.L);
  EXPECT_EQ(back[0].inflow->steady_states, d.steady_states);
  // Every field of the stability's states, explicitly (a field left out of both the writer and the
  // reader would still round-trip the bytes).
  const aero::InflowStateEquations& q = back[0].inflow->equations;
  EXPECT_EQ(back[0].inflow->spec.model, model::DynamicInflowModel::PetersHe);
  EXPECT_EQ(back[0].inflow->spec.harmonics, 2);
  EXPECT_EQ(back[0].inflow->spec.highest_power, 3);
  EXPECT_EQ(q.group, 2);
  EXPECT_EQ(q.blades, 4);
  EXPECT_EQ(q.thrust_weight, 4.0);
  EXPECT_EQ(q.moment_weight, 2.0);
  EXPECT_EQ(q.reference, d.equations.reference);
  EXPECT_EQ(q.model.apparent_mass, d.equations.model.apparent_mass);
  EXPECT_EQ(q.model.gain_inverse, d.equations.model.gain_inverse);
  EXPECT_EQ(q.model.hub_loads_drive, d.equations.model.hub_loads_drive);
  ASSERT_EQ(q.model.size(), d.equations.model.size());
  for (int j = 0; j < q.model.size(); ++j) {
    const auto &x = q.model.states[static_cast<size_t>(j)], &y = d.equations.model.states[static_cast<size_t>(j)];
    EXPECT_EQ(x.harmonic, y.harmonic);
    EXPECT_EQ(x.sine, y.sine);
    EXPECT_EQ(x.shape, y.shape);
    EXPECT_EQ(x.drive, y.drive);
    EXPECT_EQ(x.label, y.label);
  }
  EXPECT_EQ(back[0].rotor_inflow->exponents[0].group_share, e.group_share);
  EXPECT_EQ(back[0].rotor_inflow->exponents[0].label, e.label);
  EXPECT_EQ(back[0].timing.point_cpu, 1.25);
  EXPECT_EQ(back[0].timing.response_iterations, 7);
}

TEST(PointArchive, TruncatedOrForeignBytesAreRejected) {
  const std::string bytes = pack_points(std::vector<solve::FlightPoint>(1));
  EXPECT_THROW(unpack_points(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
  EXPECT_THROW(unpack_points(bytes + "x"), std::runtime_error);
  EXPECT_THROW(unpack_points("not an archive"), std::runtime_error);
}

}  // namespace imra::app
