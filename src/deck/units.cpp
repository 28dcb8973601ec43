#include "deck/units.hpp"

#include <cmath>
#include <numbers>

namespace imra::deck {

namespace {
// Exact definitions of the English engineering units in SI.
constexpr double kFoot = 0.3048;                    // m
constexpr double kPoundForce = 4.4482216152605;     // N
constexpr double kSlug = kPoundForce / kFoot;       // kg (1 lbf s^2/ft) = 14.5939029...
}  // namespace

std::optional<UnitSystem> parse_unit_system(std::string_view s) {
  if (s == "SI") return UnitSystem::SI;
  if (s == "ENGLISH") return UnitSystem::English;
  if (s == "NONDIM") return UnitSystem::Nondim;
  return std::nullopt;
}

std::string_view unit_system_name(UnitSystem u) {
  switch (u) {
    case UnitSystem::SI: return "SI";
    case UnitSystem::English: return "ENGLISH";
    case UnitSystem::Nondim: return "NONDIM";
  }
  return "?";
}

double to_si_factor(UnitSystem u, Dimension d) {
  if (d == Dimension::Angle) return std::numbers::pi / 180.0;
  if (u != UnitSystem::English) return 1.0;
  const double L = kFoot, M = kSlug, F = kPoundForce;
  switch (d) {
    case Dimension::None: return 1.0;
    case Dimension::Angle: return std::numbers::pi / 180.0;
    case Dimension::Length: return L;
    case Dimension::Mass: return M;
    case Dimension::MassPerLength: return M / L;
    case Dimension::MassInertia: return M * L * L;
    case Dimension::Force: return F;
    case Dimension::BendingStiffness: return F * L * L;
    case Dimension::RotationalSpring: return F * L;
    case Dimension::RotationalDamper: return F * L;
    case Dimension::AngularVelocity: return 1.0;
    case Dimension::Density: return M / (L * L * L);
    case Dimension::Moment: return F * L;
    case Dimension::ForcePerLength: return F / L;
  }
  return 1.0;
}

std::string unit_label(UnitSystem u, Dimension d) {
  if (d == Dimension::Angle) return "deg";
  if (d == Dimension::None) return "-";
  if (u == UnitSystem::Nondim) return "nondim";
  const bool si = u == UnitSystem::SI;
  switch (d) {
    case Dimension::Length: return si ? "m" : "ft";
    case Dimension::Mass: return si ? "kg" : "slug";
    case Dimension::MassPerLength: return si ? "kg/m" : "slug/ft";
    case Dimension::MassInertia: return si ? "kg m^2" : "slug ft^2";
    case Dimension::Force: return si ? "N" : "lbf";
    case Dimension::BendingStiffness: return si ? "N m^2" : "lbf ft^2";
    case Dimension::RotationalSpring: return si ? "N m/rad" : "lbf ft/rad";
    case Dimension::RotationalDamper: return si ? "N m s/rad" : "lbf ft s/rad";
    case Dimension::AngularVelocity: return "rad/s";
    case Dimension::Density: return si ? "kg/m^3" : "slug/ft^3";
    case Dimension::Moment: return si ? "N m" : "lbf ft";
    case Dimension::ForcePerLength: return si ? "N/m" : "lbf/ft";
    default: return "-";
  }
}

std::string_view dimension_name(Dimension d) {
  switch (d) {
    case Dimension::None: return "dimensionless";
    case Dimension::Angle: return "angle";
    case Dimension::Length: return "length";
    case Dimension::Mass: return "mass";
    case Dimension::MassPerLength: return "mass/length";
    case Dimension::MassInertia: return "mass*length^2";
    case Dimension::Force: return "force";
    case Dimension::BendingStiffness: return "force*length^2";
    case Dimension::RotationalSpring: return "moment/rad";
    case Dimension::RotationalDamper: return "moment*time/rad";
    case Dimension::AngularVelocity: return "angular velocity";
    case Dimension::Density: return "mass/length^3";
    case Dimension::Moment: return "moment";
    case Dimension::ForcePerLength: return "force/length";
  }
  return "?";
}

}  // namespace imra::deck
