// The linearizations' local pass by tangents (the hand-derived chain rule in doubles,
// doc/theory/blade-equations.md, "The local pass by tangents") against its reference, the forward-AD
// pass of session 7 (AeroOptions::reference_local_pass): K, C, M, the residual, the hub loads and their
// Jacobian, and the state form's A and b with inflow and airfoil states, on the explicit and fully
// implicit paths, a warped composite box and a tabulated shear law, with the linear airfoil and a C81
// table, the strip-theory variants, and reversed flow on the retreating side.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "aero/airfoil_table.hpp"
#include "deck/shear_table.hpp"
#include "solve/blade_equations.hpp"
#include "solve/extra_states_check.hpp"
#include "solve/test_blade.hpp"
#include "structure/composite_lamina.hpp"

namespace imra::solve {
namespace {

// The largest entry of a - b against the largest of a (each block its own scale).
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double s = a.cwiseAbs().maxCoeff();
  return (a - b).cwiseAbs().maxCoeff() / (s > 0 ? s : 1.0);
}

// Forward flight at mu = 0.35 with cyclic pitch, Drees inflow and the inflow states' equations.
FlightState flight(const test::Blade& b) { return test::flight_with_inflow_equations(b, 0.35); }

// The two routes at a deflected, moving state (and nonzero extra states) at four azimuths, one of them
// with the retreating blade's root in reversed flow.
void expect_same_linearizations(const test::Blade& b, const model::StructuralOptions& so, AeroOptions ao) {
  ao.reference_local_pass = false;
  const BladeEquations eq(b.rotor, b.modes, b.basis, 8, so, ao);
  ao.reference_local_pass = true;
  const BladeEquations ref(b.rotor, b.modes, b.basis, 8, so, ao);
  const FlightState f = flight(b);
  const int n = eq.size(), N = eq.state_size();
  Eigen::VectorXd y(n), yd(n), ydd(n), x(N), xd(N);
  for (int k = 0; k < n; ++k)
    y[k] = 0.03 * std::cos(k + 1.0), yd[k] = 0.02 * std::sin(k + 2.0), ydd[k] = 0.02 * std::cos(3.0 * k);
  for (int i = 0; i < N; ++i) x[i] = 0.01 * std::sin(1.0 + 2.3 * i), xd[i] = 0.01 * std::cos(0.4 + 1.7 * i);
  for (double psi : {0.4, 1.9, 3.3, 4.6}) {
    SCOPED_TRACE("psi = " + std::to_string(psi));
    const BladeLinearization L = eq.linearize(y, yd, ydd, psi, f), R = ref.linearize(y, yd, ydd, psi, f);
    EXPECT_LT(relative(R.residual, L.residual), 1e-12);
    EXPECT_LT(relative(R.K, L.K), 1e-12);
    EXPECT_LT(relative(R.C, L.C), 1e-12);
    EXPECT_LT(relative(R.M, L.M), 1e-12);
    EXPECT_LT(relative(R.hub_jacobian, L.hub_jacobian), 1e-12);
    EXPECT_LT((R.hub.force - L.hub.force).norm() + (R.hub.moment - L.hub.moment).norm(),
              1e-13 * (R.hub.force.norm() + R.hub.moment.norm()));
    // The derivatives are not trivially equal: the aerodynamic damping is in C.
    EXPECT_GT(R.C.cwiseAbs().maxCoeff(), 1e-3);
    const StateLinearization s = eq.linearize_state(x, xd, psi, f), t = ref.linearize_state(x, xd, psi, f);
    EXPECT_LT(relative(t.A.middleRows(n, N - n), s.A.middleRows(n, N - n)), 1e-12);
    EXPECT_LT(relative(t.b, s.b), 1e-12);
  }
}

model::StructuralOptions path(model::StructuralPath p, model::JacobianMethod m = model::JacobianMethod::Automatic) {
  model::StructuralOptions so;
  so.path = p;
  so.jacobian = m;
  return so;
}

}  // namespace

TEST(LocalPass, TangentsEqualTheAdReferenceOnTheStructuralPaths) {
  const test::Blade b = test::baseline();
  {
    SCOPED_TRACE("explicit, analytic structural Jacobian");
    expect_same_linearizations(b, path(model::StructuralPath::Explicit, model::JacobianMethod::Analytic), {});
  }
  {
    SCOPED_TRACE("fully implicit");
    expect_same_linearizations(b, path(model::StructuralPath::FullyImplicit), {});
  }
  {
    SCOPED_TRACE("fully implicit, composite box with warping");
    model::StructuralOptions so = path(model::StructuralPath::FullyImplicit);
    so.section.shape = model::SectionChoice::Shape::Box;
    so.section.composite = true;
    const structure::LaminaProperties L = structure::t300_5208();
    so.section.e1 = L.E1, so.section.e2 = L.E2, so.section.g12 = L.G12, so.section.nu12 = L.nu12;
    so.section.ply_angle = 30.0 * M_PI / 180.0;
    so.section.warping = true;
    expect_same_linearizations(b, so, {});
  }
  {
    SCOPED_TRACE("fully implicit, tabulated shear law");
    model::StructuralOptions so = path(model::StructuralPath::FullyImplicit);
    deck::Diagnostics diag;
    so.section.shear_table =
        deck::read_shear_table_file(std::string(IMRA_SOURCE_DIR) + "/decks/shear_law_table.dat", diag).points;
    ASSERT_FALSE(diag.has_errors());
    expect_same_linearizations(b, so, {});
  }
}

TEST(LocalPass, TangentsEqualTheAdReferenceWithStatesTablesAndVariants) {
  test::Blade b = test::baseline();
  // Centre of mass and aerodynamic centre off the elastic axis, mass radii, precone and a root offset.
  auto st = b.rotor.blade.stations();
  for (auto& s : st) s.p.eg = 0.01, s.p.xa = 0.005, s.p.km1 = 0.01, s.p.km2 = 0.03;
  b.rotor.blade = model::BladeProperties(st);
  b.rotor.precone = 0.03;
  const aero::AirfoilTable table =
      aero::AirfoilTable::read_c81(std::string(IMRA_SOURCE_DIR) + "/decks/airfoils/synthetic0012.c81");
  const model::StructuralOptions implicit = path(model::StructuralPath::FullyImplicit);
  {
    SCOPED_TRACE("inflow states and airfoil states, C81 table");
    AeroOptions ao;
    ao.inflow_states = aero::pitt_peters_labels();
    ao.airfoil_states = 3;
    ao.table = &table;
    ao.tip_mach = 0.6;
    expect_same_linearizations(b, implicit, ao);
  }
  {
    SCOPED_TRACE("quarter chord, radial drag, no reversed flow, tip loss");
    AeroOptions ao;
    ao.quarter_chord = true;
    ao.radial_drag = true;
    ao.reverse_flow = false;
    ao.tip_loss = 0.97;
    expect_same_linearizations(b, implicit, ao);
  }
  {
    SCOPED_TRACE("no apparent mass, airfoil states, explicit path");
    AeroOptions ao;
    ao.noncirculatory = false;
    ao.airfoil_states = 2;
    expect_same_linearizations(b, path(model::StructuralPath::Explicit, model::JacobianMethod::Analytic), ao);
  }
}

}  // namespace imra::solve
