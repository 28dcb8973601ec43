#pragma once
// A rotor whose blade has the same section properties from root to tip (the
// uniform blades of the closed-form checks, tests and benchmarks).
#include "model/rotor_model.hpp"

namespace imra::model {

inline RotorModel uniform_rotor(const SectionProperties& p, double root_offset = 0.0) {
  RotorModel r;
  r.root_offset = root_offset;
  r.blade = BladeProperties({{root_offset, p}, {1.0, p}});
  return r;
}

}  // namespace imra::model
