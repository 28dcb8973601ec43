#pragma once
// Rotating coupled normal modes in vacuum (generalised symmetric eigenproblem
// K(r) q = omega^2 M q), sorted, normalised to unit generalised mass, classified,
// and the modal basis [Phi] of Eq. 46 chosen from them.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fem/assembly.hpp"
#include "fem/mode_classification.hpp"
#include "model/analysis_case.hpp"

namespace imra::fem {

// The eigenproblem could not be solved to working accuracy (a mass matrix that is
// not positive definite, or residuals too large for the conditioning): a solver
// failure reported with the residuals, not a bug (doc/theory/rotating-modes-check.md).
class EigenproblemFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Largest relative residual ||K q - lambda M q|| / (||K q|| + |lambda| ||M q||) accepted:
// the mode shapes to about this accuracy, the frequencies (Rayleigh quotients of a symmetric
// problem) to about its square. The articulated rigid blade (EIFLAP = 2000) has 1.2e-5;
// EIFLAP = 1e6 gives 4e-4, and the decks' limit EIFLAP <= 1e4 stays below 1e-5.
inline constexpr double kModeResidualTolerance = 1e-4;

struct Mode {
  std::string label;          // FLAP1, LAG2, TORS1, ...
  ModeKind kind = ModeKind::Flap;
  int order = 1;              // n-th mode of its kind
  double omega_squared = 0;   // (omega / Omega_0)^2; negative = divergent
  double frequency = 0;       // omega / Omega_0 (per nominal rev); sign of omega_squared kept
  EnergyFractions kinetic_fractions{};  // lag, flap, torsion, axial
  double structural_damping_ratio = 0;        // zeta from the DAMP card, g/2 weighted by strain energy
  Eigen::VectorXd shape;      // global dofs (zeros at constraints), unit generalised mass
};

struct ModalSolution {
  BladeMatrices matrices;
  double speed_ratio = 1.0;
  std::vector<Mode> modes;    // ascending frequency
};

// Solves at rotor speed ratio r (1 = nominal) and collective `pitch` (rad).
ModalSolution rotating_modes(const model::RotorModel& rotor, int n_elements, double pitch, double speed_ratio = 1.0);
// The same from matrices already assembled (the fan plot reuses them: K(r) = K_e + r^2 K_r;
// an extensible blade's prestress is exact only at the matrices' own speed ratio).
ModalSolution rotating_modes(const model::RotorModel& rotor, BladeMatrices matrices, double speed_ratio);

// The modes kept in the basis [Phi]: the lowest n_lag lag, n_flap flap and
// n_torsion torsion modes, in frequency order. Throws std::runtime_error naming
// the kind when the mesh has fewer modes of a kind than asked for.
std::vector<int> select_modal_basis(const ModalSolution& s, const model::ModeSelection& sel);

// [Phi]: columns are the kept mode shapes over the global dofs.
Eigen::MatrixXd modal_matrix(const ModalSolution& s, const std::vector<int>& basis);

const Mode* find_mode(const ModalSolution& s, const std::string& label);

}  // namespace imra::fem
