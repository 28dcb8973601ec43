#include "fem/assembly.hpp"

#include "fem/beam_element.hpp"
#include "fem/centrifugal_tension.hpp"
#include "fem/shape_functions.hpp"

namespace imra::fem {

Eigen::VectorXd BladeMatrices::expand(const Eigen::VectorXd& r) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(mesh.n_dofs());
  for (size_t i = 0; i < free_dofs.size(); ++i) g[free_dofs[i]] = r[static_cast<Eigen::Index>(i)];
  return g;
}

namespace {

// Axial prestress of an extensible blade at speed ratio r: the steady axial
// equilibrium (EA u0')' + r^2 m (x + u0) = 0, u0(root) = 0, EA u0'(tip) = 0
// (plus the concentrated masses' point loads), solved on the axial elements.
// Returns u0 at the axial dofs (global numbering) and T0(x) / r^2 = EA u0' / r^2.
struct AxialPrestress {
  Eigen::VectorXd u0;  // global
  const BladeMesh* mesh = nullptr;
  const model::RotorModel* rotor = nullptr;
  double r2 = 1.0;
  double operator()(double x) const {
    const int e = mesh->element_at(x);
    const double l = mesh->length(e), s = (x - mesh->nodes()[static_cast<size_t>(e)]) / l;
    const HermiteValues H = hermite_cubic(s, l);
    const auto d = mesh->axial_element_dofs(e);
    double ux = 0.0;
    for (int i = 0; i < 4; ++i) ux += H.dh[i] * u0[d[static_cast<size_t>(i)]];
    return rotor->blade.at(x).ea * ux / r2;
  }
};

}  // namespace

BladeMatrices assemble_blade(const model::RotorModel& rotor, int n_elements, double pitch, double speed_ratio) {
  const bool axial = rotor.extensible;
  BladeMesh mesh(rotor.root_offset, rotor.radius, n_elements, axial);
  const int n = mesh.n_dofs();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), Ke = M, Kr = M, Kt = M;
  Eigen::VectorXd fax = Eigen::VectorXd::Zero(n);

  // Axial blocks, and the axial prestress that gives an extensible blade its tension.
  AxialPrestress prestress;
  prestress.mesh = &mesh;
  prestress.rotor = &rotor;
  if (axial) {
    for (int e = 0; e < mesh.n_elements(); ++e) {
      const AxialElementMatrices A = axial_element_matrices(rotor, mesh.nodes()[e], mesh.nodes()[e + 1]);
      const auto d = mesh.axial_element_dofs(e);
      for (int i = 0; i < 4; ++i) {
        fax[d[i]] += A.load[i];
        for (int j = 0; j < 4; ++j) {
          M(d[i], d[j]) += A.mass(i, j);
          Ke(d[i], d[j]) += A.elastic(i, j);
          Kr(d[i], d[j]) += A.inertial(i, j);
        }
      }
    }
    for (const auto& cm : rotor.masses) {
      const int e = mesh.element_at(cm.x);
      const double l = mesh.length(e);
      const HermiteValues H = hermite_cubic((cm.x - mesh.nodes()[e]) / l, l);
      const auto d = mesh.axial_element_dofs(e);
      for (int i = 0; i < 4; ++i) {
        fax[d[i]] += cm.mass * cm.x * H.h[i];
        for (int j = 0; j < 4; ++j) {
          M(d[i], d[j]) += cm.mass * H.h[i] * H.h[j];
          Kr(d[i], d[j]) -= cm.mass * H.h[i] * H.h[j];
        }
      }
    }
    // Solve with the root fixed: axial dofs other than the root node.
    const double r2 = speed_ratio * speed_ratio;
    std::vector<int> ax{mesh.axial_slope_dof(0)};  // u(root) = 0; u'(root) is free
    for (int i = 1; i < mesh.n_nodes(); ++i) {
      ax.push_back(mesh.axial_node_dof(i));
      ax.push_back(mesh.axial_slope_dof(i));
    }
    const int na = static_cast<int>(ax.size());
    Eigen::MatrixXd K(na, na);
    Eigen::VectorXd f(na);
    for (int i = 0; i < na; ++i) {
      f[i] = r2 * fax[ax[static_cast<size_t>(i)]];
      for (int j = 0; j < na; ++j)
        K(i, j) = Ke(ax[static_cast<size_t>(i)], ax[static_cast<size_t>(j)]) + r2 * Kr(ax[static_cast<size_t>(i)], ax[static_cast<size_t>(j)]);
    }
    const Eigen::VectorXd u = K.ldlt().solve(f);
    prestress.u0 = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < na; ++i) prestress.u0[ax[static_cast<size_t>(i)]] = u[i];
    prestress.r2 = r2 > 0 ? r2 : 1.0;
  }
  const CentrifugalTension centrifugal(rotor);
  const bool use_prestress = axial && speed_ratio > 0;
  const TensionField tension = use_prestress ? TensionField(std::cref(prestress)) : TensionField(std::cref(centrifugal));

  for (int e = 0; e < mesh.n_elements(); ++e) {
    const ElementMatrices em = beam_element_matrices(rotor, tension, mesh.nodes()[e], mesh.nodes()[e + 1], pitch);
    const auto dofs = mesh.element_dofs(e);
    for (int i = 0; i < kElementDofs; ++i)
      for (int j = 0; j < kElementDofs; ++j) {
        M(dofs[i], dofs[j]) += em.mass(i, j);
        Ke(dofs[i], dofs[j]) += em.elastic(i, j);
        Kr(dofs[i], dofs[j]) += em.tension(i, j) + em.inertial(i, j);
        Kt(dofs[i], dofs[j]) += em.tension(i, j);
      }
  }

  // Concentrated masses on the elastic axis: translation in lag and flap, rotary
  // inertia in torsion, and the lag centrifugal softening -M v^2 (their tension
  // is in the tension field).
  for (const auto& cm : rotor.masses) {
    const int e = mesh.element_at(cm.x);
    const double l = mesh.length(e), s = (cm.x - mesh.nodes()[e]) / l;
    const HermiteValues H = hermite_cubic(s, l);
    const QuadraticValues Q = lagrange_quadratic(s, l);
    const auto d = mesh.element_dofs(e);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const double hh = H.h[i] * H.h[j];
        M(d[i], d[j]) += cm.mass * hh;
        M(d[4 + i], d[4 + j]) += cm.mass * hh;
        Kr(d[i], d[j]) -= cm.mass * hh;
      }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M(d[8 + i], d[8 + j]) += cm.ix * Q.n[i] * Q.n[j];
    // Its rotary inertia in bending, split equally between the two section axes as
    // in the inertia operator (doc/theory/inertia-operator.md): 1/4 I_x (v'dot^2 + w'dot^2)
    // kinetic and -1/4 I_x w'^2 centrifugal.
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const double hh = 0.5 * cm.ix * H.dh[i] * H.dh[j];
        M(d[i], d[j]) += hh;
        M(d[4 + i], d[4 + j]) += hh;
        Kr(d[4 + i], d[4 + j]) -= hh;
      }
  }

  // Root conditions at node 0.
  std::vector<bool> fixed(static_cast<size_t>(n), false);
  auto fix = [&](NodeDof d) { fixed[static_cast<size_t>(mesh.node_dof(0, d))] = true; };
  fix(NodeDof::V);
  fix(NodeDof::W);
  if (axial) fixed[static_cast<size_t>(mesh.axial_node_dof(0))] = true;
  if (rotor.root.type == model::RootType::Hingeless) {
    fix(NodeDof::Vx);
    fix(NodeDof::Wx);
  } else {
    Ke(mesh.node_dof(0, NodeDof::Vx), mesh.node_dof(0, NodeDof::Vx)) += rotor.root.k_lag;
    Ke(mesh.node_dof(0, NodeDof::Wx), mesh.node_dof(0, NodeDof::Wx)) += rotor.root.k_flap;
  }
  if (rotor.root.k_pitch)
    Ke(mesh.node_dof(0, NodeDof::Phi), mesh.node_dof(0, NodeDof::Phi)) += *rotor.root.k_pitch;
  else
    fix(NodeDof::Phi);

  BladeMatrices bm;
  bm.mesh = mesh;
  bm.reduced_of.assign(static_cast<size_t>(n), -1);
  for (int i = 0; i < n; ++i)
    if (!fixed[static_cast<size_t>(i)]) {
      bm.reduced_of[static_cast<size_t>(i)] = static_cast<int>(bm.free_dofs.size());
      bm.free_dofs.push_back(i);
    }
  const int r = static_cast<int>(bm.free_dofs.size());
  bm.mass.resize(r, r);
  bm.elastic.resize(r, r);
  bm.rotational.resize(r, r);
  bm.tension.resize(r, r);
  bm.axial_load = Eigen::VectorXd::Zero(r);
  for (int i = 0; i < r; ++i) {
    bm.axial_load[i] = fax[bm.free_dofs[i]];
    for (int j = 0; j < r; ++j) {
      bm.mass(i, j) = M(bm.free_dofs[i], bm.free_dofs[j]);
      bm.elastic(i, j) = Ke(bm.free_dofs[i], bm.free_dofs[j]);
      bm.rotational(i, j) = Kr(bm.free_dofs[i], bm.free_dofs[j]);
      bm.tension(i, j) = Kt(bm.free_dofs[i], bm.free_dofs[j]);
    }
  }
  bm.prestress = axial ? prestress.u0 : Eigen::VectorXd::Zero(n);
  bm.prestress_speed_ratio = speed_ratio;
  return bm;
}

}  // namespace imra::fem
