#include "fem/assembly.hpp"

#include "fem/beam_element.hpp"
#include "fem/shape_functions.hpp"

namespace imra::fem {

Eigen::VectorXd BladeMatrices::expand(const Eigen::VectorXd& r) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(mesh.n_dofs());
  for (size_t i = 0; i < free_dofs.size(); ++i) g[free_dofs[i]] = r[static_cast<Eigen::Index>(i)];
  return g;
}

BladeMatrices assemble_blade(const model::RotorModel& rotor, int n_elements, double pitch) {
  BladeMesh mesh(rotor.root_offset, rotor.radius, n_elements);
  const int n = mesh.n_dofs();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), Ke = M, Kr = M, Kt = M;
  CentrifugalTension tension(rotor);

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
  // is in CentrifugalTension).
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
  }

  // Root conditions at node 0.
  std::vector<bool> fixed(static_cast<size_t>(n), false);
  auto fix = [&](NodeDof d) { fixed[static_cast<size_t>(mesh.node_dof(0, d))] = true; };
  fix(NodeDof::V);
  fix(NodeDof::W);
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

  BladeMatrices bm{mesh, {}, std::vector<int>(static_cast<size_t>(n), -1), {}, {}, {}, {}};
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
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) {
      bm.mass(i, j) = M(bm.free_dofs[i], bm.free_dofs[j]);
      bm.elastic(i, j) = Ke(bm.free_dofs[i], bm.free_dofs[j]);
      bm.rotational(i, j) = Kr(bm.free_dofs[i], bm.free_dofs[j]);
      bm.tension(i, j) = Kt(bm.free_dofs[i], bm.free_dofs[j]);
    }
  return bm;
}

}  // namespace imra::fem
