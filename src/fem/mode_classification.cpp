#include "fem/mode_classification.hpp"

#include <algorithm>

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

EnergyFractions block_fractions(const BladeMatrices& bm, const Eigen::MatrixXd& A, const Eigen::VectorXd& q) {
  EnergyFractions e{0, 0, 0, 0};
  const int n = static_cast<int>(bm.free_dofs.size());
  std::vector<int> f(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) f[static_cast<size_t>(i)] = field_of(bm.mesh, bm.free_dofs[static_cast<size_t>(i)]);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (f[static_cast<size_t>(i)] == f[static_cast<size_t>(j)]) e[static_cast<size_t>(f[static_cast<size_t>(i)])] += q[i] * A(i, j) * q[j];
  double s = std::max(1e-300, std::abs(e[0]) + std::abs(e[1]) + std::abs(e[2]) + std::abs(e[3]));
  for (auto& v : e) v = std::abs(v) / s;
  return e;
}
}  // namespace

EnergyFractions kinetic_energy_fractions(const BladeMatrices& bm, const Eigen::VectorXd& q) {
  return block_fractions(bm, bm.mass, q);
}

EnergyFractions strain_energy_fractions(const BladeMatrices& bm, const Eigen::VectorXd& q) {
  return block_fractions(bm, bm.elastic, q);
}

ModeKind dominant_kind(const EnergyFractions& f) {
  return static_cast<ModeKind>(std::max_element(f.begin(), f.end()) - f.begin());
}

}  // namespace imra::fem
