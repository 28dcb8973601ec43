#pragma once
// Nonlinear static solution of the blade under tip and distributed loads:
//   F_S(q) + r^2 K_inertial q = lambda P + r^2 f_axial,   lambda = 1/n, 2/n, ..., 1
// by Newton's method with the structural operator's Jacobian, for any path
// (r = 1 rotating, with the centrifugal tension in F_S and the inertial
// centrifugal terms of the foundation's K_inertial; r = 0 not rotating). An
// extensible blade's centrifugal axial load f_axial is applied in full (not
// incremented); inextensional blades have f_axial = 0.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "model/analysis_case.hpp"

namespace imra::solve {

struct NewtonIteration {
  int step = 0, iteration = 0;
  double residual = 0.0;  // ||R|| / ||P||
};

struct StaticResult {
  bool converged = false;
  std::string path;
  std::vector<NewtonIteration> history;
  Eigen::VectorXd q;                 // all global dofs of the mesh
  double tip_v = 0, tip_w = 0, tip_phi = 0;
};

inline constexpr double kStaticTolerance = 1e-10;      // on ||R|| / ||P||, or
inline constexpr double kStaticStepTolerance = 1e-10;  // a Newton correction ||dq|| <= this ||q||
inline constexpr int kStaticMaxIterations = 30;     // per load step

StaticResult solve_static(const model::RotorModel& rotor, int n_elements, const model::StructuralOptions& options,
                          double pitch, const model::StaticLoadCase& loads);

}  // namespace imra::solve
