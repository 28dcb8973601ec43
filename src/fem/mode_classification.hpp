#pragma once
#include <vector>
// Naming a coupled mode by where its kinetic energy lives: lag (v), flap (w) or
// torsion (phi); the n-th mode of a kind in frequency order is LAG<n>, FLAP<n>,
// TORS<n>.
#include <array>
#include <string>

#include <Eigen/Dense>

#include "fem/assembly.hpp"

namespace imra::fem {

enum class ModeKind { Lag = 0, Flap = 1, Torsion = 2, Axial = 3 };
inline constexpr int kModeKinds = 4;
using EnergyFractions = std::array<double, kModeKinds>;  // lag, flap, torsion, axial

std::string kind_name(ModeKind k);       // "lag", "flap", "torsion", "axial"
std::string kind_prefix(ModeKind k);     // "LAG", "FLAP", "TORS", "AXIAL"

// Fractions (lag, flap, torsion, axial) of q^T M q carried by the diagonal blocks
// of each field; they sum to 1 (cross terms of the c.g. offset are left out).
EnergyFractions kinetic_energy_fractions(const BladeMatrices& bm, const Eigen::VectorXd& reduced_shape);
// Same split of q^T K_elastic q (for the structural damping of a mode).
EnergyFractions strain_energy_fractions(const BladeMatrices& bm, const Eigen::VectorXd& reduced_shape);

// The same for every column of `shapes` at once (the rotating modes classify all of
// them): per field f the block A_ff of the dofs in f, E_f = colsum(Q_f .* (A_ff Q_f)),
// dense products instead of a loop over all n^2 entries per mode.
std::vector<EnergyFractions> kinetic_energy_fractions(const BladeMatrices& bm, const Eigen::MatrixXd& shapes);
std::vector<EnergyFractions> strain_energy_fractions(const BladeMatrices& bm, const Eigen::MatrixXd& shapes);
ModeKind dominant_kind(const EnergyFractions& fractions);

}  // namespace imra::fem
