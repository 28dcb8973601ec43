#pragma once
// Naming a coupled mode by where its kinetic energy lives: lag (v), flap (w) or
// torsion (phi); the n-th mode of a kind in frequency order is LAG<n>, FLAP<n>,
// TORS<n>.
#include <array>
#include <string>

#include <Eigen/Dense>

#include "fem/assembly.hpp"

namespace imra::fem {

enum class ModeKind { Lag = 0, Flap = 1, Torsion = 2 };

std::string kind_name(ModeKind k);       // "lag", "flap", "torsion"
std::string kind_prefix(ModeKind k);     // "LAG", "FLAP", "TORS"

// Fractions (lag, flap, torsion) of q^T M q carried by the diagonal blocks of
// each field; they sum to 1 (cross terms of the c.g. offset are left out).
std::array<double, 3> kinetic_energy_fractions(const BladeMatrices& bm, const Eigen::VectorXd& reduced_shape);
// Same split of q^T K_elastic q (for the structural damping of a mode).
std::array<double, 3> strain_energy_fractions(const BladeMatrices& bm, const Eigen::VectorXd& reduced_shape);

ModeKind dominant_kind(const std::array<double, 3>& fractions);

}  // namespace imra::fem
