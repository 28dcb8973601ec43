#pragma once
// How the structural operator is built (STRUCT and SECTION cards) and the
// static load cases (STATIC cards).
#include <optional>
#include <utility>
#include <vector>

namespace imra::model {

// The structural path and the Jacobian method (STRUCT PATH, JACOBIAN): one enum each,
// used by the deck builder, the structural operator (structure/) and the solvers.
enum class StructuralPath { Explicit, SemiImplicit, FullyImplicit };
enum class JacobianMethod { Automatic, FiniteDifference, Analytic };

inline const char* path_name(StructuralPath p) {
  switch (p) {
    case StructuralPath::Explicit: return "explicit";
    case StructuralPath::SemiImplicit: return "semi-implicit";
    case StructuralPath::FullyImplicit: return "fully implicit";
  }
  return "?";
}
inline const char* jacobian_name(JacobianMethod j) {
  switch (j) {
    case JacobianMethod::Automatic: return "automatic differentiation";
    case JacobianMethod::FiniteDifference: return "finite differences";
    case JacobianMethod::Analytic: return "analytic";
  }
  return "?";
}
inline const char* jacobian_abbreviation(JacobianMethod j) {
  switch (j) {
    case JacobianMethod::Automatic: return "AD";
    case JacobianMethod::FiniteDifference: return "FD";
    case JacobianMethod::Analytic: return "analytic";
  }
  return "?";
}

// The cross section of the fully implicit path, calibrated at every station to
// the station's EI_flap, EI_lag and GJ (doc/theory/structural-operator.md).
struct SectionChoice {
  enum class Shape { Rectangle, Ellipse, Box } shape = Shape::Rectangle;
  double width_ratio = 0.5;            // section (spar) width / chord
  double t1_ratio = 0.02, t2_ratio = 0.02;  // box wall thicknesses / chord (top-bottom, sides)
  bool composite = false;              // box of laminae (COMPMAT card) instead of isotropic
  double e1 = 0, e2 = 0, g12 = 0, nu12 = 0;  // lamina (any consistent unit: only ratios matter)
  double ply_angle = 0.0;              // rad, inner halves of the side walls
  bool warping = false;                // phi~ = beta y0 z0 (Eq. 62)
  std::optional<double> warping_beta;  // beta given (SECTION BETA); none: Eq. 63 on the box
  std::optional<std::vector<std::pair<double, double>>> shear_table;  // (gamma, tau) pairs (SHEARTB)
};

struct StructuralOptions {
  StructuralPath path = StructuralPath::FullyImplicit;
  JacobianMethod jacobian = JacobianMethod::Automatic;
  double fd_step = 0.0;  // 0: the default rule
  SectionChoice section;
};

// A static load case: tip forces and torque, uniform distributed loads
// (nondimensional: forces / (m0 Omega^2 R^2), moments / (m0 Omega^2 R^3),
// distributed / (m0 Omega^2 R)), solved rotating (centrifugal effects at the
// nominal speed) or not, in `steps` equal load increments.
struct StaticLoadCase {
  double tip_fy = 0, tip_fz = 0, tip_mx = 0;
  double py = 0, pz = 0;
  bool rotating = false;
  int steps = 1;
  bool compare_paths = false;  // also solve with the other two paths
};

}  // namespace imra::model
