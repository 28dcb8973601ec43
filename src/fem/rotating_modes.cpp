#include "fem/rotating_modes.hpp"

#include <cmath>
#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace imra::fem {

namespace {
constexpr Eigen::Index kCheckedModes = 40;  // residuals are checked for the lowest modes
}  // namespace

ModalSolution rotating_modes(const model::RotorModel& rotor, int n_elements, double pitch, double speed_ratio) {
  return rotating_modes(rotor, assemble_blade(rotor, n_elements, pitch, speed_ratio), speed_ratio);
}

ModalSolution rotating_modes(const model::RotorModel& rotor, BladeMatrices matrices, double speed_ratio) {
  ModalSolution sol{std::move(matrices), speed_ratio, {}};
  const BladeMatrices& bm = sol.matrices;
  const Eigen::MatrixXd K = bm.stiffness(speed_ratio);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, bm.mass);
  if (es.info() != Eigen::Success)
    throw EigenproblemFailure(
        "rotating modes: the generalised eigenproblem K q = omega^2 M q failed: the mass matrix is not positive "
        "definite (check KM1, KM2 against EG between the BLSTA stations, and CONM masses)");
  // Residual check of the modes the analyses use (the lowest ones): a badly conditioned
  // K (stiffnesses many decades apart) gives modes that do not satisfy their equation.
  {
    const Eigen::Index n = std::min<Eigen::Index>(es.eigenvalues().size(), kCheckedModes);
    const Eigen::MatrixXd Q = es.eigenvectors().leftCols(n);
    const Eigen::MatrixXd KQ = K * Q, MQ = bm.mass * Q;
    std::ostringstream worst;
    bool bad = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double lambda = es.eigenvalues()[k];
      const double r = (KQ.col(k) - lambda * MQ.col(k)).norm() / (KQ.col(k).norm() + std::abs(lambda) * MQ.col(k).norm());
      if (!(r <= kModeResidualTolerance)) bad = true;
      worst << "\n    mode " << k + 1 << "  omega^2 = " << lambda << "  residual = " << r;
    }
    if (bad) {
      std::ostringstream o;
      o << "rotating modes: the eigenproblem is too badly conditioned to solve to working accuracy (a relative "
           "residual above "
        << kModeResidualTolerance
        << "; stiffnesses many decades above the centrifugal stiffness?)\n  mode residuals ||K q - omega^2 M q|| / "
           "(||K q|| + |omega^2| ||M q||):"
        << worst.str();
      throw EigenproblemFailure(o.str());
    }
  }

  std::array<int, kModeKinds> count{0, 0, 0, 0};
  const auto& g = rotor.damping;
  // The energy fractions of every mode at once (fem/mode_classification.hpp).
  const std::vector<EnergyFractions> kinetic = kinetic_energy_fractions(bm, es.eigenvectors());
  const std::vector<EnergyFractions> strain = strain_energy_fractions(bm, es.eigenvectors());
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    Mode m;
    m.omega_squared = es.eigenvalues()[k];
    m.frequency = std::copysign(std::sqrt(std::abs(m.omega_squared)), m.omega_squared);
    Eigen::VectorXd q = es.eigenvectors().col(k);  // unit generalised mass (Eigen normalises q^T M q = 1)
    m.kinetic_fractions = kinetic[static_cast<size_t>(k)];
    m.kind = dominant_kind(m.kinetic_fractions);
    m.order = ++count[static_cast<size_t>(m.kind)];
    m.label = kind_prefix(m.kind) + std::to_string(m.order);
    const EnergyFractions& se = strain[static_cast<size_t>(k)];
    m.structural_damping_ratio = 0.5 * (g.g_lag * se[0] + g.g_flap * se[1] + g.g_torsion * se[2]);
    Eigen::VectorXd full = bm.expand(q);
    // Sign: the dominant field's tip displacement (or largest entry) positive.
    const int tip = bm.mesh.n_nodes() - 1;
    const NodeDof d = m.kind == ModeKind::Lag ? NodeDof::V : m.kind == ModeKind::Flap ? NodeDof::W : NodeDof::Phi;
    double ref = m.kind == ModeKind::Axial ? full[bm.mesh.axial_node_dof(tip)] : full[bm.mesh.node_dof(tip, d)];
    if (std::abs(ref) < 1e-8 * full.cwiseAbs().maxCoeff()) {
      Eigen::Index imax;
      full.cwiseAbs().maxCoeff(&imax);
      ref = full[imax];
    }
    if (ref < 0) full = -full;
    m.shape = full;
    sol.modes.push_back(std::move(m));
  }
  return sol;
}

std::vector<int> select_modal_basis(const ModalSolution& s, const model::ModeSelection& sel) {
  std::array<int, kModeKinds> want{sel.n_lag, sel.n_flap, sel.n_torsion, 0}, have{0, 0, 0, 0};
  std::vector<int> basis;
  for (size_t i = 0; i < s.modes.size(); ++i) {
    const size_t k = static_cast<size_t>(s.modes[i].kind);
    if (have[k] < want[k]) {
      ++have[k];
      basis.push_back(static_cast<int>(i));
    }
  }
  for (size_t k = 0; k < kModeKinds; ++k)
    if (have[k] < want[k])
      throw std::runtime_error("modal basis: " + std::to_string(want[k]) + " " + kind_name(static_cast<ModeKind>(k)) +
                               " modes requested but the mesh has only " + std::to_string(have[k]) +
                               "; refine MESH NELEM or lower MODES");
  return basis;
}

Eigen::MatrixXd modal_matrix(const ModalSolution& s, const std::vector<int>& basis) {
  Eigen::MatrixXd phi(s.matrices.mesh.n_dofs(), static_cast<Eigen::Index>(basis.size()));
  for (size_t j = 0; j < basis.size(); ++j) phi.col(static_cast<Eigen::Index>(j)) = s.modes[static_cast<size_t>(basis[j])].shape;
  return phi;
}

const Mode* find_mode(const ModalSolution& s, const std::string& label) {
  for (const auto& m : s.modes)
    if (m.label == label) return &m;
  return nullptr;
}

}  // namespace imra::fem
