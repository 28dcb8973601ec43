#pragma once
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

ModeKind dominant_kind(const EnergyFractions& fractions);

}  // namespace imra::fem
