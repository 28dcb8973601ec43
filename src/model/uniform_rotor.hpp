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

// The baseline blade of decks/baseline.deck with the stiffnesses its TUNE cards
// find, nondimensional (the validation case baseline_units runs the same numbers
// as decks), with a linear built-in twist from 0 at the root to `tip_twist` (rad).
inline RotorModel baseline_rotor(double tip_twist = 0.0) {
  SectionProperties p;
  p.mass = 1.0;
  p.ei_flap = 0.009963734922;
  p.ei_lag = 0.03001056074;
  p.gj = 0.002292111211;
  p.km2 = 0.025;
  p.chord = 0.055;
  SectionProperties tip = p;
  tip.twist = tip_twist;
  RotorModel r;
  r.blade = BladeProperties({{0.0, p}, {1.0, tip}});
  return r;
}

}  // namespace imra::model
