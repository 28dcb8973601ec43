// The implicit inertia and aerodynamic operators, through the modal blade
// equations: linearized about the undeformed blade in vacuum they must give the
// foundation's rotating modes (unit modal mass, diagonal omega^2); precone gives
// the gyroscopic Coriolis coupling of its closed form; the AD Jacobians match
// central differences; R is linear in y''.
#include "solve/blade_equations.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fem/assembly.hpp"
#include "fem/displacement_field.hpp"
#include "fem/gauss_quadrature.hpp"
#include "model/uniform_rotor.hpp"

namespace imra::solve {
namespace {

struct BladeSetup {
  model::RotorModel rotor;
  fem::ModalSolution modes;
  std::vector<int> basis;
};

BladeSetup make(model::RotorModel r, double pitch = 0.0, int n_el = 8) {
  BladeSetup s;
  s.rotor = std::move(r);
  s.modes = fem::rotating_modes(s.rotor, n_el, pitch);
  model::ModeSelection sel;
  sel.pitch = pitch;
  s.basis = fem::select_modal_basis(s.modes, sel);
  return s;
}

model::RotorModel coupled_blade(double km1 = 0.0, double km2 = 0.0, double eg = 0.01) {
  // c.g. and aerodynamic centre off the elastic axis, twist: the linear inertial
  // couplings of the foundation are exercised. The mass radii default to zero:
  // the exact kinematics include the rotary inertia of the sections in bending,
  // which the foundation's elements leave out.
  model::RotorModel r = model::baseline_rotor(-0.14);
  auto st = r.blade.stations();
  for (auto& s : st) {
    s.p.eg = eg;
    s.p.km1 = km1;
    s.p.km2 = km2;
    s.p.xa = 0.005;
  }
  r.blade = model::BladeProperties(st);
  r.air_density = 5.5 / 3.0 / (2 * M_PI * 0.055);
  return r;
}

// The section inertia that depends on the mass radii, integrated independently of
// the element routines (doc/theory/rotating-beam-element.md, "Kinetic energy" and
// "Centrifugal potential"; doc/theory/inertia-operator.md, "Linearized check"):
//   kinetic      1/2 int m [km2^2 (a')^2 + km1^2 (b')^2 + km^2 phi'^2],
//   centrifugal  1/2 int m [(km2^2 - km1^2) cos 2 theta_G phi^2 - (km2^2 sin^2 theta_G + km1^2 cos^2 theta_G) w'^2],
//   a = v' cos theta_G + w' sin theta_G,  b = -v' sin theta_G + w' cos theta_G,
// in the modal coordinates of the basis: mass R, stiffness per Omega^2 Rk.
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> radius_of_gyration_terms(const BladeSetup& s, double pitch) {
  const int n = static_cast<int>(s.basis.size());
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, n), Rk = R;
  const auto& q = fem::gauss_legendre(6);
  const fem::BladeMesh& mesh = s.modes.matrices.mesh;
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (size_t g = 0; g < q.points.size(); ++g) {
      const double x = mesh.nodes()[e] + mesh.length(e) * q.points[g], w = mesh.length(e) * q.weights[g];
      const model::SectionProperties p = s.rotor.blade.at(x);
      const double th = pitch + p.twist, c = std::cos(th), sn = std::sin(th);
      Eigen::VectorXd A(n), B(n), Wx(n), Ph(n);
      for (int k = 0; k < n; ++k) {
        const auto f = fem::displacement_field(mesh, s.modes.modes[static_cast<size_t>(s.basis[k])].shape, x);
        A[k] = f[fem::kFieldVx] * c + f[fem::kFieldWx] * sn;
        B[k] = -f[fem::kFieldVx] * sn + f[fem::kFieldWx] * c;
        Wx[k] = f[fem::kFieldWx];
        Ph[k] = f[fem::kFieldPhi];
      }
      const double k1 = p.km1 * p.km1, k2 = p.km2 * p.km2;
      R += w * p.mass * (k2 * A * A.transpose() + k1 * B * B.transpose() + (k1 + k2) * Ph * Ph.transpose());
      Rk += w * p.mass * ((k2 - k1) * std::cos(2 * th) * Ph * Ph.transpose() - (k2 * sn * sn + k1 * c * c) * Wx * Wx.transpose());
    }
  return {R, Rk};
}

// The basis on the free dofs.
Eigen::MatrixXd free_basis(const BladeSetup& s) {
  const fem::BladeMatrices& bm = s.modes.matrices;
  Eigen::MatrixXd P(bm.free_dofs.size(), s.basis.size());
  for (size_t k = 0; k < s.basis.size(); ++k)
    for (size_t i = 0; i < bm.free_dofs.size(); ++i)
      P(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
          s.modes.modes[static_cast<size_t>(s.basis[k])].shape[bm.free_dofs[i]];
  return P;
}

TEST(BladeEquations, RotatingModesCarryTheSectionRotaryInertia) {
  // The element matrices' mass-radius terms (torsional inertia, propeller moment and
  // the bending rotary inertia) equal the independent integrals above: the difference
  // of the foundation's matrices with and without the mass radii, on the same basis.
  for (double pitch : {0.0, 0.2}) {
    const BladeSetup s = make(coupled_blade(0.01, 0.03), pitch);
    model::RotorModel r0 = coupled_blade(0.0, 0.0);
    const fem::BladeMatrices b0 = fem::assemble_blade(r0, 8, pitch, 1.0);
    const fem::BladeMatrices& b1 = s.modes.matrices;
    const Eigen::MatrixXd P = free_basis(s);
    const auto [R, Rk] = radius_of_gyration_terms(s, pitch);
    const Eigen::MatrixXd dM = P.transpose() * (b1.mass - b0.mass) * P;
    const Eigen::MatrixXd dK = P.transpose() * (b1.rotational - b0.rotational) * P;
    EXPECT_GT(R.norm(), 1e-4);
    EXPECT_LT((dM - R).norm(), 1e-12) << "pitch " << pitch;
    EXPECT_LT((dK - Rk).norm(), 1e-12) << "pitch " << pitch;
  }
}

TEST(BladeEquations, VacuumLinearizationRecoversRotatingModes) {
  // Linearized about the undeformed blade in vacuum, the implicit inertia and
  // structural operators give the foundation's modal mass (I) and stiffness
  // (omega^2: centrifugal stiffening, lag softening, propeller moment, c.g.
  // couplings, and the sections' rotary inertia, which both carry).
  for (double pitch : {0.0, 0.2}) {
    const BladeSetup s = make(coupled_blade(0.01, 0.03), pitch);
    AeroOptions ao;
    ao.aerodynamics = false;
    model::StructuralOptions so;
    for (auto path : {model::StructuralPath::Explicit, model::StructuralPath::FullyImplicit}) {
      so.path = path;
      BladeEquations eq(s.rotor, s.modes, s.basis, 8, so, ao);
      const int n = eq.size();
      FlightState f;
      f.controls.theta0 = pitch;
      const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
      const BladeLinearization L = eq.linearize(z, z, z, 0.7, f);
      // The inertia operator's share of the stiffness: L.K minus the structural
      // operator's own Jacobian (the fully implicit one has the pretwist's
      // torsion terms the foundation leaves out; the explicit one is the foundation's).
      structure::BladeStructuralOperator op(s.rotor, 8, so, pitch);
      const fem::BladeMatrices& bm = s.modes.matrices;
      const Eigen::MatrixXd P = free_basis(s);
      const Eigen::MatrixXd KS = P.transpose() * op.jacobian(Eigen::VectorXd::Zero(P.rows())) * P;
      const Eigen::MatrixXd KI = P.transpose() * (bm.rotational - bm.tension) * P;
      EXPECT_GT(KI.norm(), 0.5);
      EXPECT_LT((L.M - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-10) << "pitch " << pitch;
      EXPECT_LT((L.K - KS - KI).norm(), 1e-10 * KI.norm()) << "pitch " << pitch << "\n" << L.K - KS - KI;
      if (path == model::StructuralPath::Explicit) {
        const Eigen::MatrixXd W2 =
            Eigen::VectorXd::Map(eq.mode_frequencies().data(), n).array().square().matrix().asDiagonal();
        EXPECT_LT((L.K - W2).norm(), 1e-9 * W2.norm());
      }
      // Coriolis forces do no work: the linear damping matrix is gyroscopic.
      EXPECT_LT((L.C + L.C.transpose()).norm(), 1e-12);
    }
  }
}

TEST(BladeEquations, PreconeGivesGyroscopicCoriolisCoupling) {
  // No c.g. offset: the linear Coriolis terms of the elastic axis are those of precone;
  // the sections' rotary inertia adds its own (compared on the bending modes only).
  model::RotorModel r = coupled_blade(0.01, 0.03, 0.0);
  r.precone = 0.05;
  const BladeSetup s = make(r);
  AeroOptions ao;
  ao.aerodynamics = false;
  BladeEquations eq(s.rotor, s.modes, s.basis, 8, {}, ao);
  const int n = eq.size();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  const BladeLinearization L = eq.linearize(z, z, z, 0.0, {});
  // Closed form: C_ij = 2 sin(beta_p) int m (w_i v_j - v_i w_j) dx (doc/theory/inertia-operator.md).
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  const auto& q = fem::gauss_legendre(6);
  const fem::BladeMesh& mesh = s.modes.matrices.mesh;
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (size_t g = 0; g < q.points.size(); ++g) {
      const double x = mesh.nodes()[e] + mesh.length(e) * q.points[g], w = mesh.length(e) * q.weights[g];
      std::vector<fem::FieldValues> fv;
      for (int k = 0; k < n; ++k)
        fv.push_back(fem::displacement_field(mesh, s.modes.modes[static_cast<size_t>(s.basis[k])].shape, x));
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          C(i, j) += w * 2.0 * std::sin(r.precone) * (fv[i][fem::kFieldW] * fv[j][fem::kFieldV] - fv[i][fem::kFieldV] * fv[j][fem::kFieldW]);
    }
  // The precone's share: C(beta_p) - C(0); the rotary-inertia terms change only at
  // O(beta_p^2 km^2) relative to it.
  model::RotorModel r0 = r;
  r0.precone = 0.0;
  BladeEquations eq0(r0, s.modes, s.basis, 8, {}, ao);
  Eigen::MatrixXd dC = L.C - eq0.linearize(z, z, z, 0.0, {}).C;
  // Torsion rows and columns carry the sections' own O(beta_p km^2) Coriolis
  // terms: compare the bending modes.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (eq.mode_labels()[i].rfind("TORS", 0) == 0 || eq.mode_labels()[j].rfind("TORS", 0) == 0) dC(i, j) = C(i, j) = 0.0;
  EXPECT_GT(C.norm(), 1e-3);
  EXPECT_LT((dC - C).norm(), 1e-6 * C.norm()) << dC << "\n\n" << C;
}

TEST(BladeEquations, AutomaticJacobiansMatchCentralDifferencesInForwardFlight) {
  const BladeSetup s = make(coupled_blade(0.01, 0.03), 0.1);
  model::StructuralOptions so;
  so.path = model::StructuralPath::FullyImplicit;
  BladeEquations eq(s.rotor, s.modes, s.basis, 8, so, {});
  const int n = eq.size();
  FlightState f;
  f.controls = {0.12, 0.02, -0.05};
  f.stream = {0.3, 0.01, 0.02, 0.04, 0.5, 0.1};
  Eigen::VectorXd y(n), yd(n), ydd(n);
  for (int k = 0; k < n; ++k) y[k] = 0.02 * std::cos(k + 1.0), yd[k] = 0.01 * std::sin(k + 2.0), ydd[k] = 0.01 * std::cos(3.0 * k);
  const double psi = 1.9;
  const BladeLinearization L = eq.linearize(y, yd, ydd, psi, f);
  const BladeEvaluation e0 = eq.evaluate(y, yd, ydd, psi, f);
  EXPECT_LT((L.residual - e0.residual).norm(), 1e-13 * (1 + e0.residual.norm()));
  const double h = 1e-6;
  Eigen::MatrixXd K(n, n), C(n, n), M(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd d = Eigen::VectorXd::Unit(n, j) * h;
    K.col(j) = (eq.evaluate(y + d, yd, ydd, psi, f).residual - eq.evaluate(y - d, yd, ydd, psi, f).residual) / (2 * h);
    C.col(j) = (eq.evaluate(y, yd + d, ydd, psi, f).residual - eq.evaluate(y, yd - d, ydd, psi, f).residual) / (2 * h);
    M.col(j) = (eq.evaluate(y, yd, ydd + d, psi, f).residual - eq.evaluate(y, yd, ydd - d, psi, f).residual) / (2 * h);
  }
  EXPECT_LT((L.K - K).norm(), 1e-6 * K.norm());
  EXPECT_LT((L.C - C).norm(), 1e-6 * (1 + C.norm()));
  EXPECT_LT((L.M - M).norm(), 1e-6 * M.norm());
  // The hub loads' Jacobian (trim): central differences of the hub force and moment.
  auto hub = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
    const BladeEvaluation e = eq.evaluate(a, b, c, psi, f);
    Eigen::VectorXd v(6);
    v << e.hub.force, e.hub.moment;
    return v;
  };
  Eigen::MatrixXd H(6, 3 * n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd d = Eigen::VectorXd::Unit(n, j) * h;
    H.col(j) = (hub(y + d, yd, ydd) - hub(y - d, yd, ydd)) / (2 * h);
    H.col(n + j) = (hub(y, yd + d, ydd) - hub(y, yd - d, ydd)) / (2 * h);
    H.col(2 * n + j) = (hub(y, yd, ydd + d) - hub(y, yd, ydd - d)) / (2 * h);
  }
  EXPECT_GT(H.norm(), 1e-3);
  EXPECT_LT((L.hub_jacobian - H).norm(), 1e-6 * H.norm()) << L.hub_jacobian << "\n\n" << H;
  EXPECT_LT((hub(y, yd, ydd).head(3) - L.hub.force).norm(), 1e-14);
  // R is linear in y'': R(y'') - R(0) = M y''.
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd r0 = eq.evaluate(y, yd, z, psi, f).residual;
  EXPECT_LT((e0.residual - r0 - L.M * ydd).norm(), 1e-12 * (1 + e0.residual.norm()));
}

// The first-order state form (doc/theory/blade-equations.md, "First-order state form"):
// f solves R(y, y', f's y'') = 0; its Jacobian equals central differences of f; the
// linearization about a point on the equations passes through it (A x + b = x', rate(x) = x'),
// and about an off-equation iterate its b carries the residual: A x + b - x' = (0, -M^-1 R).
TEST(BladeEquations, StateFormIsTheEquationsInFirstOrder) {
  const BladeSetup s = make(coupled_blade(0.01, 0.03), 0.1);
  model::StructuralOptions so;
  so.path = model::StructuralPath::FullyImplicit;
  BladeEquations eq(s.rotor, s.modes, s.basis, 8, so, {});
  const int n = eq.size();
  ASSERT_EQ(eq.extra_states(), 0);
  ASSERT_EQ(eq.state_size(), 2 * n);
  FlightState f;
  f.controls = {0.12, 0.02, -0.05};
  f.stream = {0.3, 0.01, 0.02, 0.04, 0.5, 0.1};
  Eigen::VectorXd y(n), yd(n);
  for (int k = 0; k < n; ++k) y[k] = 0.02 * std::cos(k + 1.0), yd[k] = 0.01 * std::sin(k + 2.0);
  const double psi = 1.9;
  const Eigen::VectorXd x = eq.state(y, yd);
  const Eigen::VectorXd xd = eq.state_rate(x, psi, f);
  EXPECT_EQ((xd.head(n) - yd).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::VectorXd R = eq.evaluate_state(x, xd, psi, f).residual;
  EXPECT_LT(R.cwiseAbs().maxCoeff(), 1e-12);
  // Jacobian against central differences of f.
  const Eigen::MatrixXd J = eq.state_jacobian(x, psi, f);
  const double h = 1e-6;
  Eigen::MatrixXd Jfd(2 * n, 2 * n);
  for (int j = 0; j < 2 * n; ++j) {
    const Eigen::VectorXd d = Eigen::VectorXd::Unit(2 * n, j) * h;
    Jfd.col(j) = (eq.state_rate(x + d, psi, f) - eq.state_rate(x - d, psi, f)) / (2 * h);
  }
  EXPECT_LT((J - Jfd).norm(), 1e-6 * Jfd.norm());
  // On the equations: the linearization passes through the point.
  const StateLinearization on = eq.linearize_state(x, xd, psi, f);
  EXPECT_LT((on.A * x + on.b - xd).norm(), 1e-10 * xd.norm());
  EXPECT_LT((on.rate(x) - xd).norm(), 1e-10 * xd.norm());
  // Off the equations (another y''): the defect is -M^-1 R in the acceleration rows.
  Eigen::VectorXd xd_off = xd;
  xd_off.tail(n) += 0.05 * Eigen::VectorXd::Ones(n);
  const StateLinearization off = eq.linearize_state(x, xd_off, psi, f);
  const Eigen::VectorXd defect = off.A * x + off.b - xd_off;
  const Eigen::VectorXd expected = -off.blade.M.partialPivLu().solve(off.blade.residual);
  EXPECT_LT(defect.head(n).norm(), 1e-14);
  EXPECT_LT((defect.tail(n) - expected).norm(), 1e-9 * expected.norm());
  EXPECT_THROW(eq.state(y, yd, Eigen::VectorXd::Ones(1)), std::invalid_argument);
}

}  // namespace
}  // namespace imra::solve

namespace imra::solve {
namespace {
// The aerodynamic operator with a C81 table: the synthetic table (tools/make_c81_table.py) is
// cl = 2 pi alpha, cd = 0.008, cm = 0 below stall at Mach 0, so in hover at moderate pitch it must
// give the linear airfoil's loads to the table's precision (C81 fields of 7 characters: 4 decimals,
// 5e-5 in cl, about 2e-4 of the lift at 2 deg); past stall it must give less thrust.
TEST(BladeEquations, C81TableEqualsTheLinearAirfoilBelowStallAndStallsAbove) {
  model::RotorModel r = model::baseline_rotor();
  r.air_density = 5.5 / 3.0 / (2 * M_PI * 0.055);
  r.airfoil = {2 * M_PI, 0.008, 0.0};
  const fem::ModalSolution modes = fem::rotating_modes(r, 6, 0.0);
  const std::vector<int> basis = fem::select_modal_basis(modes, {});
  const aero::AirfoilTable table =
      aero::AirfoilTable::read_c81(std::string(IMRA_SOURCE_DIR) + "/decks/airfoils/synthetic0012.c81");
  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  so.jacobian = model::JacobianMethod::Analytic;
  AeroOptions with_table;
  with_table.table = &table;
  BladeEquations linear(r, modes, basis, 6, so, {}), tabulated(r, modes, basis, 6, so, with_table);
  const int n = linear.size();
  // Undeformed, no inflow: the angle of attack is the pitch at every station (with inflow or coning
  // the stations near the axis, where U_T -> 0, reach stall angles and the two models differ there).
  const Eigen::VectorXd y = Eigen::VectorXd::Zero(n), yd = y, ydd = y;
  FlightState f;
  f.controls.theta0 = 0.08;
  const BladeEvaluation a = linear.evaluate(y, yd, ydd, 0.3, f), b = tabulated.evaluate(y, yd, ydd, 0.3, f);
  EXPECT_LT((a.residual - b.residual).norm(), 5e-4 * a.residual.norm());
  EXPECT_NEAR(a.hub.force[2], b.hub.force[2], 5e-4 * std::abs(a.hub.force[2]));
  EXPECT_GT(std::abs(a.hub.force[2] - b.hub.force[2]), 0.0);  // the table is really used
  f.controls.theta0 = 0.45;  // 26 deg everywhere: stalled
  const double t_lin = linear.evaluate(y, yd, ydd, 0.3, f).hub.force[2];
  const double t_tab = tabulated.evaluate(y, yd, ydd, 0.3, f).hub.force[2];
  EXPECT_LT(t_tab, 0.8 * t_lin);
  EXPECT_GT(t_tab, 0.0);
}
}  // namespace
}  // namespace imra::solve
