#include "solve/static_solution.hpp"

#include <cmath>

#include "fem/shape_functions.hpp"
#include "structure/blade_structural_operator.hpp"

namespace imra::solve {

namespace {
// Work-equivalent load vector on the free dofs.
Eigen::VectorXd load_vector(const fem::BladeMatrices& bm, const model::StaticLoadCase& L) {
  const fem::BladeMesh& mesh = bm.mesh;
  Eigen::VectorXd P = Eigen::VectorXd::Zero(mesh.n_dofs());
  const int tip = mesh.n_nodes() - 1;
  P[mesh.node_dof(tip, fem::NodeDof::V)] += L.tip_fy;
  P[mesh.node_dof(tip, fem::NodeDof::W)] += L.tip_fz;
  P[mesh.node_dof(tip, fem::NodeDof::Phi)] += L.tip_mx;
  // uniform py, pz: int p H_i dx = p l (1/2, l/12, 1/2, -l/12)
  for (int e = 0; e < mesh.n_elements(); ++e) {
    const double l = mesh.length(e);
    const auto d = mesh.element_dofs(e);
    const double h[4] = {0.5 * l, l * l / 12.0, 0.5 * l, -l * l / 12.0};
    for (int i = 0; i < 4; ++i) {
      P[d[i]] += L.py * h[i];
      P[d[4 + i]] += L.pz * h[i];
    }
  }
  Eigen::VectorXd Pf(static_cast<Eigen::Index>(bm.free_dofs.size()));
  for (size_t i = 0; i < bm.free_dofs.size(); ++i) Pf[static_cast<Eigen::Index>(i)] = P[bm.free_dofs[i]];
  return Pf;
}
}  // namespace

StaticResult solve_static(const model::RotorModel& rotor, int n_elements, const model::StructuralOptions& options,
                          double pitch, const model::StaticLoadCase& loads) {
  const double r = loads.rotating ? 1.0 : 0.0;
  const structure::BladeStructuralOperator op(rotor, n_elements, options, pitch, r);
  const fem::BladeMatrices& bm = op.matrices();
  const Eigen::MatrixXd Kin = r * r * (bm.rotational - bm.tension);  // inertial centrifugal part
  const Eigen::VectorXd P = load_vector(bm, loads);
  const double pn = std::max(P.norm(), 1e-300);
  StaticResult out;
  out.path = structure::path_name(op.path());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(op.size());
  bool ok = true;
  for (int step = 1; step <= loads.steps && ok; ++step) {
    const double lambda = double(step) / loads.steps;
    ok = false;
    for (int it = 0; it < kStaticMaxIterations; ++it) {
      Eigen::VectorXd F;
      const Eigen::MatrixXd K = op.jacobian(q, &F) + Kin;
      // an extensible blade carries the centrifugal axial load as an applied load
      const Eigen::VectorXd R = F + Kin * q - r * r * bm.axial_load - lambda * P;
      const double res = R.norm() / pn;
      out.history.push_back({step, it, res});
      if (!std::isfinite(res)) break;
      if (res < kStaticTolerance) {
        ok = true;
        break;
      }
      const Eigen::VectorXd dq = K.partialPivLu().solve(R);
      q -= dq;
      // A stiff axial field puts a round-off floor (about eps ||K|| ||q||) under
      // ||R||: a Newton correction ten orders of magnitude below the solution is
      // converged in displacement (the history shows the residual floor).
      if (dq.norm() <= kStaticStepTolerance * q.norm()) {
        out.history.push_back({step, it + 1, res});
        ok = true;
        break;
      }
    }
  }
  out.converged = ok;
  out.q = bm.expand(q);
  const int tip = bm.mesh.n_nodes() - 1;
  out.tip_v = out.q[bm.mesh.node_dof(tip, fem::NodeDof::V)];
  out.tip_w = out.q[bm.mesh.node_dof(tip, fem::NodeDof::W)];
  out.tip_phi = out.q[bm.mesh.node_dof(tip, fem::NodeDof::Phi)];
  return out;
}

}  // namespace imra::solve
