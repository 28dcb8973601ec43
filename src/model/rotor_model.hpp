#pragma once
// The rotor and blade model as the solvers see it: nondimensional, built by the
// deck layer (deck/model_builder), never by the solvers themselves.
#include <optional>
#include <string>
#include <vector>

#include "model/blade_properties.hpp"

namespace imra::model {

// Dimensional reference scales (SI) used to make the model nondimensional.
// For a NONDIM deck `dimensional` is false and the scales are 1.
struct ReferenceScales {
  bool dimensional = true;
  double radius = 1.0;           // R, m
  double omega = 1.0;            // Omega, rad/s
  double mass_per_length = 1.0;  // m0, kg/m
};

enum class RootType { Hingeless, Articulated };

struct RootCondition {
  RootType type = RootType::Hingeless;
  double k_flap = 0.0, c_flap = 0.0;  // flap hinge spring / (m0 Omega^2 R^3), damper / (m0 Omega R^3)
  double k_lag = 0.0, c_lag = 0.0;
  std::optional<double> k_pitch;      // pitch-link spring / (m0 Omega^2 R^3); empty = rigid
};

struct ConcentratedMass {
  double x = 1.0;      // / R
  double mass = 0.0;   // / (m0 R)
  double ix = 0.0;     // rotary inertia about the elastic axis / (m0 R^3)
};

struct StructuralDamping {
  double g_flap = 0.0, g_lag = 0.0, g_torsion = 0.0;
};

struct LinearAirfoil {
  double lift_slope = 6.283185307;  // per rad
  double cd0 = 0.01;
  double cm0 = 0.0;
};

struct FlightCondition {
  double advance_ratio = 0.0;
  std::optional<double> thrust_coefficient;
};

struct RotorModel {
  int n_blades = 4;
  double radius = 1.0;        // always 1 (lengths are / R)
  double root_offset = 0.0;   // e / R: start of the flexible span
  double precone = 0.0;       // rad
  RootCondition root;
  BladeProperties blade;
  std::vector<ConcentratedMass> masses;
  StructuralDamping damping;
  LinearAirfoil airfoil;
  FlightCondition flight;
  double air_density = 0.0;   // rho R^2 / m0 (derived from the Lock number when given)
  // Axial degree of freedom (STRUCT TENSION AXIAL): the blade stretches and the
  // tension comes from the axial strain; false: inextensional, T of Eq. 53.
  bool extensible = false;
  ReferenceScales scales;

  double flexible_length() const { return radius - root_offset; }
  // Reference chord: the chord at 0.75 R.
  double reference_chord() const { return blade.at(0.75).chord; }
  // Flap inertia about the rotation axis: I_b = int m x^2 dx + sum M x^2, / (m0 R^3).
  double blade_inertia() const;
  // Blade mass: int m dx + sum M, / (m0 R).
  double blade_mass() const;
  // gamma = rho a c R^4 / I_b
  double lock_number() const;
  // sigma = N c / (pi R)
  double solidity() const;
};

}  // namespace imra::model
