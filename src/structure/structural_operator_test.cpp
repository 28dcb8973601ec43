// Tests of the three structural paths (doc/theory/structural-operator.md): agreement of the
// explicit and semi-implicit paths, Jacobians, the small-deflection limit of
// the fully implicit path, linearisation against the foundation's stiffness,
// sections, and statics against linear beam theory.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fem/assembly.hpp"
#include "model/uniform_rotor.hpp"
#include "solve/static_solution.hpp"
#include "structure/blade_structural_operator.hpp"
#include "structure/coordinate_transformation.hpp"
#include "structure/curvatures_and_twist.hpp"
#include "structure/composite_lamina.hpp"
#include "structure/generalized_strains.hpp"

namespace imra::structure {

namespace {

model::RotorModel baseline(double twist = 0.0) { return model::baseline_rotor(twist); }

model::StructuralOptions options(model::StructuralPath path,
                                 model::JacobianMethod jac = model::JacobianMethod::Automatic) {
  model::StructuralOptions o;
  o.path = path;
  o.jacobian = jac;
  return o;
}

const model::StructuralPath kPaths[] = {model::StructuralPath::Explicit,
                                              model::StructuralPath::SemiImplicit,
                                              model::StructuralPath::FullyImplicit};

// A smooth deflected shape of amplitude `eps` on the free dofs: nodal values and
// slopes of v = eps a x^2, w = eps b x^2 (1 + x), phi = eps c x.
Eigen::VectorXd shape(const fem::BladeMatrices& bm, double eps) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(bm.mesh.n_dofs());
  const auto& x = bm.mesh.nodes();
  for (int i = 0; i < bm.mesh.n_nodes(); ++i) {
    const double s = x[static_cast<size_t>(i)];
    g[bm.mesh.node_dof(i, fem::NodeDof::V)] = eps * 0.3 * s * s;
    g[bm.mesh.node_dof(i, fem::NodeDof::Vx)] = eps * 0.6 * s;
    g[bm.mesh.node_dof(i, fem::NodeDof::W)] = eps * 0.5 * s * s * (1 + s);
    g[bm.mesh.node_dof(i, fem::NodeDof::Wx)] = eps * 0.5 * (2 * s + 3 * s * s);
    g[bm.mesh.node_dof(i, fem::NodeDof::Phi)] = eps * 0.8 * s;
  }
  for (int e = 0; e < bm.mesh.n_elements(); ++e)
    g[bm.mesh.mid_dof(e)] = eps * 0.8 * 0.5 * (x[static_cast<size_t>(e)] + x[static_cast<size_t>(e) + 1]);
  Eigen::VectorXd q(static_cast<Eigen::Index>(bm.free_dofs.size()));
  for (size_t i = 0; i < bm.free_dofs.size(); ++i) q[static_cast<Eigen::Index>(i)] = g[bm.free_dofs[i]];
  return q;
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / std::max(1e-300, b.norm()); }

}  // namespace

// The exact generalised strains of the inextensional blade equal the curvatures
// computed from [S] and [S],x (an independent second method), and tau_x equals a
// central difference of tau along a smooth field.
TEST(GeneralizedStrains, AgreeWithTransformationMatrix) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int n = 0; n < 200; ++n) {
    LocalKinematics<double> e;
    for (auto& v : e) v = u(rng);
    GeometricPitch g{u(rng), 0.3 * u(rng), 0.0};
    const auto s = exact_generalized_strains(e, g);
    AxisKinematics<double> k;
    const double a = std::sqrt(1 - e[kVx] * e[kVx] - e[kWx] * e[kWx]);
    k.u_x = a - 1;
    k.u_xx = -(e[kVx] * e[kVxx] + e[kWx] * e[kWxx]) / a;
    k.v_x = e[kVx], k.v_xx = e[kVxx], k.w_x = e[kWx], k.w_xx = e[kWxx];
    k.phi = g.theta + e[kPhi], k.phi_x = g.theta_x + e[kPhix];
    const auto c = curvatures_and_twist(k);
    EXPECT_NEAR(s.kappa_y, c.kappa_y, 1e-12);
    EXPECT_NEAR(s.kappa_z, c.kappa_z, 1e-12);
    EXPECT_NEAR(s.tau, c.tau, 1e-12);
  }
  // tau_x along v = 0.3 sin x, w = 0.2 x^2, phi = 0.1 x^3 at x = 0.6
  auto at = [](double x) {
    LocalKinematics<double> e{0.3 * std::cos(x), -0.3 * std::sin(x), -0.3 * std::cos(x), 0.4 * x, 0.4, 0.0,
                              0.1 * x * x * x, 0.3 * x * x, 0.6 * x};
    return exact_generalized_strains(e, GeometricPitch{0.1, 0.0, 0.0});
  };
  const double h = 1e-5;
  EXPECT_NEAR(at(0.6).tau_x, (at(0.6 + h).tau - at(0.6 - h).tau) / (2 * h), 1e-8);
}

// Explicit and semi-implicit are the same theory: loads equal to round-off;
// the explicit analytic Jacobian equals AD to 1e-10 and FD to 1e-5 (relative).
TEST(StructuralOperator, ExplicitEqualsSemiImplicitAndJacobiansAgree) {
  const model::RotorModel r = baseline(-8.0 * std::numbers::pi / 180);
  const double pitch = 0.15;
  const BladeStructuralOperator ex(r, 10, options(model::StructuralPath::Explicit), pitch);
  const BladeStructuralOperator si(r, 10, options(model::StructuralPath::SemiImplicit), pitch);
  for (double eps : {0.01, 0.1, 0.3}) {
    const Eigen::VectorXd q = shape(ex.matrices(), eps);
    const Eigen::VectorXd fe = ex.loads(q), fs = si.loads(q);
    EXPECT_LT((fe - fs).norm(), 1e-14 * fe.norm()) << eps;
    const Eigen::MatrixXd Ka = ex.jacobian(q, JacobianMethod::Analytic);
    const Eigen::MatrixXd Kd = ex.jacobian(q, JacobianMethod::Automatic);
    const Eigen::MatrixXd Kf = ex.jacobian(q, JacobianMethod::FiniteDifference);
    EXPECT_LT(rel(Ka, Kd), 1e-10) << eps;
    EXPECT_LT(rel(Kf, Ka), 1e-5) << eps;
    EXPECT_LT(rel(si.jacobian(q, JacobianMethod::Automatic), Ka), 1e-10) << eps;
  }
}

// The structured exact Jacobian of the fully implicit path equals the brute-force
// Jet through the whole element to round-off, for every section variant.
TEST(StructuralOperator, FullyImplicitStructuredJacobianEqualsJet) {
  const model::RotorModel r = baseline(-8.0 * std::numbers::pi / 180);
  for (int variant = 0; variant < 3; ++variant) {
    model::StructuralOptions o = options(model::StructuralPath::FullyImplicit);
    if (variant > 0) {
      o.section.shape = model::SectionChoice::Shape::Box;
      o.section.composite = true;
      const LaminaProperties L = t300_5208();
      o.section.e1 = L.E1, o.section.e2 = L.E2, o.section.g12 = L.G12, o.section.nu12 = L.nu12;
      o.section.ply_angle = 0.5;
      o.section.warping = variant == 2;
    }
    const BladeStructuralOperator fi(r, 4, o, 0.15);
    const Eigen::VectorXd qf = shape(fi.matrices(), 0.2);
    for (size_t e = 0; e < fi.element_geometry().size(); ++e) {
      double q[kElementDofs], F1[kElementDofs], F2[kElementDofs], K1[kElementDofs * kElementDofs],
          K2[kElementDofs * kElementDofs];
      const auto dofs = fi.matrices().mesh.element_dofs(static_cast<int>(e));
      for (int i = 0; i < kElementDofs; ++i) {
        const int rdx = i < kAxialDof0 ? fi.matrices().reduced_of[static_cast<size_t>(dofs[i])] : -1;
        q[i] = rdx >= 0 ? qf[rdx] : 0.0;  // inextensional: no axial dofs
      }
      fi.element_operator().loads_and_jacobian(fi.element_geometry()[e], q, F1, K1, JacobianMethod::Automatic);
      fi.element_operator().jet_jacobian(fi.element_geometry()[e], q, F2, K2);
      double kn = 0, dk = 0, fn = 0, df = 0;
      for (int i = 0; i < kElementDofs * kElementDofs; ++i) kn += K2[i] * K2[i], dk += (K1[i] - K2[i]) * (K1[i] - K2[i]);
      for (int i = 0; i < kElementDofs; ++i) fn += F2[i] * F2[i], df += (F1[i] - F2[i]) * (F1[i] - F2[i]);
      EXPECT_LT(std::sqrt(dk / kn), 1e-12) << "variant " << variant << " element " << e;
      EXPECT_LT(std::sqrt(df / fn), 1e-13) << "variant " << variant << " element " << e;
    }
  }
}

// AD and FD Jacobians of the fully implicit path agree (FD to 1e-5).
TEST(StructuralOperator, FullyImplicitJacobians) {
  const model::RotorModel r = baseline(-8.0 * std::numbers::pi / 180);
  const BladeStructuralOperator fi(r, 6, options(model::StructuralPath::FullyImplicit), 0.15);
  const Eigen::VectorXd q = shape(fi.matrices(), 0.2);
  EXPECT_LT(rel(fi.jacobian(q, JacobianMethod::FiniteDifference), fi.jacobian(q, JacobianMethod::Automatic)), 1e-5);
}

// Linearised at zero displacement every path gives the foundation's stiffness
// K_elastic + K_tension (untwisted blade; with pitch, so flap-lag coupling is on).
TEST(StructuralOperator, LinearisationIsTheFoundationStiffness) {
  const model::RotorModel r = baseline();
  for (double pitch : {0.0, 0.2}) {
    const fem::BladeMatrices bm = fem::assemble_blade(r, 10, pitch);
    const Eigen::MatrixXd K0 = bm.elastic + bm.tension;
    for (auto path : kPaths) {
      const BladeStructuralOperator op(r, 10, options(path), pitch);
      const Eigen::VectorXd z = Eigen::VectorXd::Zero(op.size());
      EXPECT_LT(rel(op.jacobian(z), K0), 1e-12) << structure::path_name(path) << " pitch " << pitch;
      EXPECT_LT(op.loads(z).norm(), 1e-15);
    }
  }
}

// The fully implicit path tends to the semi-implicit one as the amplitude eps
// goes to 0. The moderate-deflection energy keeps every term up to cubic order
// in eps, so the forces differ at O(eps^3) and the relative difference of the
// loads falls like eps^2 (slope 2; doc/theory/structural-operator.md).
TEST(StructuralOperator, FullyImplicitTendsToSemiImplicit) {
  const model::RotorModel r = baseline();
  const BladeStructuralOperator fi(r, 10, options(model::StructuralPath::FullyImplicit), 0.1);
  const BladeStructuralOperator si(r, 10, options(model::StructuralPath::SemiImplicit), 0.1);
  std::vector<double> d;
  for (double eps : {0.04, 0.02, 0.01, 0.005}) {
    const Eigen::VectorXd q = shape(fi.matrices(), eps);
    d.push_back((fi.loads(q) - si.loads(q)).norm() / si.loads(q).norm());
  }
  for (size_t i = 1; i < d.size(); ++i) {
    const double slope = std::log(d[i - 1] / d[i]) / std::log(2.0);
    EXPECT_NEAR(slope, 2.0, 0.1) << "pair " << i;
  }
  EXPECT_GT(d.front(), 1e-6);  // the paths do differ
}

}  // namespace imra::structure
