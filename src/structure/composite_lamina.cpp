#include "structure/composite_lamina.hpp"

#include <stdexcept>

namespace imra::structure {

void validate(const LaminaProperties& p) {
  if (!(p.E1 > 0.0) || !(p.E2 > 0.0) || !(p.G12 > 0.0)) {
    throw std::invalid_argument("LaminaProperties: E1, E2, G12 must be > 0");
  }
  if (!(p.nu12 * p.nu12 < p.E1 / p.E2)) {
    throw std::invalid_argument("LaminaProperties: need nu12^2 < E1/E2 (positive-definite compliance)");
  }
}

LaminaProperties t300_5208() {
  // Tsai & Hahn (1980), Introduction to Composite Materials, typical unidirectional properties.
  return {181.0e9, 10.3e9, 7.17e9, 0.28};
}

}  // namespace imra::structure
