#include "fem/mode_classification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace imra::fem {

std::string kind_name(ModeKind k) {
  switch (k) {
    case ModeKind::Lag: return "lag";
    case ModeKind::Flap: return "flap";
    case ModeKind::Torsion: return "torsion";
    case ModeKind::Axial: return "axial";
  }
  return "?";
}

std::string kind_prefix(ModeKind k) {
  switch (k) {
    case ModeKind::Lag: return "LAG";
    case ModeKind::Flap: return "FLAP";
    case ModeKind::Torsion: return "TORS";
    case ModeKind::Axial: return "AXIAL";
  }
  return "?";
}

namespace {
// Field of a global dof: 0 lag (v, v'), 1 flap (w, w'), 2 torsion (phi, mid
// nodes), 3 axial (u, after the torsion mid nodes).
int field_of(const BladeMesh& mesh, int g) {
  if (g >= 5 * mesh.n_nodes() + mesh.n_elements()) return 3;
  if (g >= 5 * mesh.n_nodes()) return 2;
  switch (g % 5) {
    case 0:
    case 1: return 0;
    case 2:
    case 3: return 1;
    default: return 2;
  }
}

// The free dofs of each field.
std::array<std::vector<int>, 4> field_dofs(const BladeMatrices& bm) {
  std::array<std::vector<int>, 4> out;
  const int n = static_cast<int>(bm.free_dofs.size());
  for (int i = 0; i < n; ++i) out[static_cast<size_t>(field_of(bm.mesh, bm.free_dofs[static_cast<size_t>(i)]))].push_back(i);
  return out;
}

// E_f(k) = q_k,f^T A_ff q_k,f for each column k, normalised to sum 1 in absolute value.
std::vector<EnergyFractions> block_fractions(const BladeMatrices& bm, const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const auto fields = field_dofs(bm);
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(4, Q.cols());
  for (size_t f = 0; f < fields.size(); ++f) {
    const std::vector<int>& idx = fields[f];
    if (idx.empty()) continue;
    const Eigen::MatrixXd Qf = Q(idx, Eigen::all);
    const Eigen::MatrixXd Aff = A(idx, idx);
    E.row(static_cast<Eigen::Index>(f)) = Qf.cwiseProduct(Aff * Qf).colwise().sum();
  }
  std::vector<EnergyFractions> out(static_cast<size_t>(Q.cols()));
  for (Eigen::Index k = 0; k < Q.cols(); ++k) {
    EnergyFractions& e = out[static_cast<size_t>(k)];
    const double s = std::max(1e-300, E.col(k).cwiseAbs().sum());
    for (int f = 0; f < 4; ++f) e[static_cast<size_t>(f)] = std::abs(E(f, k)) / s;
  }
  return out;
}
}  // namespace

EnergyFractions kinetic_energy_fractions(const BladeMatrices& bm, const Eigen::VectorXd& q) {
  return block_fractions(bm, bm.mass, q).front();
}

EnergyFractions strain_energy_fractions(const BladeMatrices& bm, const Eigen::VectorXd& q) {
  return block_fractions(bm, bm.elastic, q).front();
}

std::vector<EnergyFractions> kinetic_energy_fractions(const BladeMatrices& bm, const Eigen::MatrixXd& Q) {
  return block_fractions(bm, bm.mass, Q);
}

std::vector<EnergyFractions> strain_energy_fractions(const BladeMatrices& bm, const Eigen::MatrixXd& Q) {
  return block_fractions(bm, bm.elastic, Q);
}

ModeKind dominant_kind(const EnergyFractions& f) {
  return static_cast<ModeKind>(std::max_element(f.begin(), f.end()) - f.begin());
}

}  // namespace imra::fem
