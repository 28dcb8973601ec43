#pragma once
// Assembly of the element matrices over the blade, concentrated masses, and
// the root conditions (hingeless clamp, or flap/lag hinges with springs; the
// pitch bearing with a rigid or elastic pitch link). Constrained dofs are
// removed; `free_dofs` maps reduced indices back to the global numbering.
// An extensible blade (RotorModel::extensible) adds the axial dofs and takes its
// tension from the axial prestress (doc/theory/rotating-beam-element.md,
// "Axial degree of freedom").
#include <Eigen/Dense>
#include <vector>

#include "fem/blade_mesh.hpp"
#include "model/rotor_model.hpp"

namespace imra::fem {

struct BladeMatrices {
  BladeMesh mesh;
  std::vector<int> free_dofs;   // reduced index -> global dof
  std::vector<int> reduced_of;  // global dof -> reduced index, -1 if constrained
  Eigen::MatrixXd mass, elastic, rotational;  // reduced, symmetric
  Eigen::MatrixXd tension;                    // the centrifugal-tension part of `rotational` (reduced)
  // Extensible blades: the centrifugal axial load per Omega^2 (reduced) and the
  // axial prestress u0 (global dofs) at the assembly's speed ratio; zero otherwise.
  Eigen::VectorXd axial_load, prestress;
  double prestress_speed_ratio = 1.0;

  // K(r) = K_elastic + r^2 K_rotational for rotor speed ratio r = Omega / Omega_0
  // (for an extensible blade exact at the assembly's speed ratio only).
  Eigen::MatrixXd stiffness(double speed_ratio = 1.0) const {
    return elastic + speed_ratio * speed_ratio * rotational;
  }
  // A reduced vector expanded to all global dofs (zeros at constraints).
  Eigen::VectorXd expand(const Eigen::VectorXd& reduced) const;
};

// `speed_ratio` fixes the axial prestress of an extensible blade (its tension
// T0 = EA u0' is per Omega^2 in `tension`); it is not used otherwise.
BladeMatrices assemble_blade(const model::RotorModel& rotor, int n_elements, double pitch, double speed_ratio = 1.0);

}  // namespace imra::fem
