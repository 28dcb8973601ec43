#pragma once
// Assembly of the element matrices over the blade, concentrated masses, and
// the root conditions (hingeless clamp, or flap/lag hinges with springs; the
// pitch bearing with a rigid or elastic pitch link). Constrained dofs are
// removed; `free_dofs` maps reduced indices back to the global numbering.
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

  // K(r) = K_elastic + r^2 K_rotational for rotor speed ratio r = Omega / Omega_0.
  Eigen::MatrixXd stiffness(double speed_ratio = 1.0) const {
    return elastic + speed_ratio * speed_ratio * rotational;
  }
  // A reduced vector expanded to all global dofs (zeros at constraints).
  Eigen::VectorXd expand(const Eigen::VectorXd& reduced) const;
};

BladeMatrices assemble_blade(const model::RotorModel& rotor, int n_elements, double pitch);

}  // namespace imra::fem
