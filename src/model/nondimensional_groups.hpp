#pragma once
// The nondimensional groups a rotor dynamicist checks first, with their
// definitions, for the listing and the results file.
#include <string>
#include <vector>

#include "model/rotor_model.hpp"

namespace imra::model {

struct NondimensionalGroup {
  std::string key;         // JSON key: "lock_number"
  std::string symbol;      // "gamma"
  std::string definition;  // "rho a c R^4 / I_b"
  double value = 0.0;
};

std::vector<NondimensionalGroup> nondimensional_groups(const RotorModel& rotor);

}  // namespace imra::model
