#pragma once
// Unit systems of the UNITS card and the physical dimension of every deck field.
// Dimensional decks are converted to SI once, at read time (deck_checker); the
// model builder then makes everything nondimensional with R, Omega and m0
// (doc/theory/nondimensionalization.md).
#include <optional>
#include <string>
#include <string_view>

namespace imra::deck {

enum class UnitSystem { SI, English, Nondim };

enum class Dimension {
  None,             // pure number
  Angle,            // degrees in every system (converted to radians)
  Length,
  Mass,
  MassPerLength,
  MassInertia,      // mass * length^2 (rotary inertia of a concentrated mass)
  Force,            // e.g. axial stiffness EA
  BendingStiffness, // force * length^2 (EI, GJ)
  RotationalSpring, // moment per radian = force * length
  RotationalDamper, // moment per (radian/s) = force * length * time
  AngularVelocity,  // rad/s
  Density,          // mass / length^3
  Moment,           // force * length
  ForcePerLength,   // distributed load
};

std::optional<UnitSystem> parse_unit_system(std::string_view s);
std::string_view unit_system_name(UnitSystem u);

// Multiply a deck value by this to get SI (radians for angles).
// For Nondim decks the factor is 1 except for angles (deg -> rad).
double to_si_factor(UnitSystem u, Dimension d);

// The unit a deck value carries, for messages and the listing ("m", "slug/ft", "-").
std::string unit_label(UnitSystem u, Dimension d);

// Name of the dimension, for the card reference ("length", "mass/length", ...).
std::string_view dimension_name(Dimension d);

}  // namespace imra::deck
