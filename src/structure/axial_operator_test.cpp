// The structural operator with the axial degree of freedom (STRUCT TENSION AXIAL).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fem/assembly.hpp"
#include "model/uniform_rotor.hpp"
#include "solve/static_solution.hpp"
#include "structure/blade_structural_operator.hpp"

namespace imra::structure {

namespace {
model::RotorModel extensible(double ea, double twist = 0.0) {
  model::RotorModel r = model::baseline_rotor(twist);
  model::SectionProperties a = r.blade.at(0.0), b = r.blade.at(1.0);
  a.ea = b.ea = ea;
  r.blade = model::BladeProperties({{0.0, a}, {1.0, b}});
  r.extensible = true;
  return r;
}
model::StructuralOptions options(model::StructuralPath p) {
  model::StructuralOptions o;
  o.path = p;
  return o;
}
double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

// A deflected state with axial, lag, flap and torsion displacements.
Eigen::VectorXd state(const fem::BladeMatrices& bm, double eps) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(bm.mesh.n_dofs());
  for (int i = 0; i < bm.mesh.n_nodes(); ++i) {
    const double x = bm.mesh.nodes()[static_cast<size_t>(i)];
    g[bm.mesh.node_dof(i, fem::NodeDof::V)] = eps * 0.3 * x * x;
    g[bm.mesh.node_dof(i, fem::NodeDof::Vx)] = eps * 0.6 * x;
    g[bm.mesh.node_dof(i, fem::NodeDof::W)] = eps * 0.5 * x * x;
    g[bm.mesh.node_dof(i, fem::NodeDof::Wx)] = eps * x;
    g[bm.mesh.node_dof(i, fem::NodeDof::Phi)] = eps * 0.8 * x;
    g[bm.mesh.axial_node_dof(i)] = eps * 0.01 * x;
    g[bm.mesh.axial_slope_dof(i)] = eps * 0.01;
  }
  for (int e = 0; e < bm.mesh.n_elements(); ++e) {
    const double xm = 0.5 * (bm.mesh.nodes()[static_cast<size_t>(e)] + bm.mesh.nodes()[static_cast<size_t>(e) + 1]);
    g[bm.mesh.mid_dof(e)] = eps * 0.8 * xm;
  }
  Eigen::VectorXd q(static_cast<Eigen::Index>(bm.free_dofs.size()));
  for (size_t i = 0; i < bm.free_dofs.size(); ++i) q[static_cast<Eigen::Index>(i)] = g[bm.free_dofs[i]];
  return q;
}
}  // namespace

// Same theory, two paths: explicit and semi-implicit loads agree to round-off;
// analytic, AD and FD Jacobians agree; the fully implicit AD (structured) and FD
// Jacobians agree.
TEST(AxialOperator, PathsAndJacobiansAgree) {
  const model::RotorModel r = extensible(300.0, -0.14);
  const BladeStructuralOperator ex(r, 8, options(model::StructuralPath::Explicit), 0.15);
  const BladeStructuralOperator si(r, 8, options(model::StructuralPath::SemiImplicit), 0.15);
  const BladeStructuralOperator fi(r, 8, options(model::StructuralPath::FullyImplicit), 0.15);
  const Eigen::VectorXd q = state(ex.matrices(), 0.2);
  EXPECT_LT((ex.loads(q) - si.loads(q)).norm(), 1e-14 * si.loads(q).norm());
  const Eigen::MatrixXd Ka = ex.jacobian(q, JacobianMethod::Analytic);
  EXPECT_LT(rel(ex.jacobian(q, JacobianMethod::Automatic), Ka), 1e-10);
  EXPECT_LT(rel(ex.jacobian(q, JacobianMethod::FiniteDifference), Ka), 1e-5);
  EXPECT_LT(rel(fi.jacobian(q, JacobianMethod::FiniteDifference), fi.jacobian(q, JacobianMethod::Automatic)), 1e-5);
}

// Linearised about the centrifugally stretched state u0, the moderate-deflection
// operator gives exactly the foundation's stiffness of the extensible blade:
// EA u'^2 for the axial dofs and the prestress tension T0 = EA u0' in bending; and
// u0 is a static equilibrium: F_S(u0) + K_inertial u0 = f_axial.
TEST(AxialOperator, StretchedStateIsTheFoundationsPrestress) {
  const model::RotorModel r = extensible(300.0);
  for (auto path : {model::StructuralPath::Explicit, model::StructuralPath::SemiImplicit}) {
    const BladeStructuralOperator op(r, 10, options(path), 0.1, 1.0);
    const fem::BladeMatrices& bm = op.matrices();
    Eigen::VectorXd q0(op.size());
    for (size_t i = 0; i < bm.free_dofs.size(); ++i) q0[static_cast<Eigen::Index>(i)] = bm.prestress[bm.free_dofs[i]];
    EXPECT_LT(rel(op.jacobian(q0), bm.elastic + bm.tension), 1e-10);
    const Eigen::VectorXd R = op.loads(q0) + (bm.rotational - bm.tension) * q0 - bm.axial_load;
    EXPECT_LT(R.norm(), 1e-12 * bm.axial_load.norm());
  }
}

// Statics of the extensible blade: small tip loads give linear beam theory on every
// path; a stiff extensible blade (EA L^2 / EI = 1e5) under a large tip load is the
// inextensible elastica (reference/elastica_tip_load.csv: w/L = 0.301720774 at
// P L^2 / EI = 1) up to its axial strain, at most P / EA = 1e-5: tolerance 5e-5.
TEST(AxialOperator, StaticsLinearAndElastica) {
  model::SectionProperties p;
  p.ei_flap = 1.0, p.ei_lag = 4.0, p.gj = 0.5, p.km2 = 0.025, p.ea = 1e5, p.chord = 0.055;
  model::RotorModel r = model::uniform_rotor(p);
  r.extensible = true;
  model::StaticLoadCase small;
  small.tip_fz = 1e-5;
  for (auto path : {model::StructuralPath::Explicit, model::StructuralPath::SemiImplicit,
                    model::StructuralPath::FullyImplicit}) {
    const solve::StaticResult s = solve::solve_static(r, 20, options(path), 0.0, small);
    ASSERT_TRUE(s.converged);
    EXPECT_NEAR(s.tip_w, 1e-5 / 3.0, 1e-7 * 1e-5 / 3.0);
  }
  model::StaticLoadCase big;
  big.tip_fz = 1.0;
  big.steps = 5;
  const solve::StaticResult s = solve::solve_static(r, 20, options(model::StructuralPath::FullyImplicit), 0.0, big);
  ASSERT_TRUE(s.converged);
  EXPECT_NEAR(s.tip_w, 0.301720774, 5e-5 * 0.301720774);
}

}  // namespace imra::structure
