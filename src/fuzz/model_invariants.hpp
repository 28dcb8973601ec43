#pragma once
// What the model builder promises for a deck without errors (checked by the
// deck fuzzer): every nondimensional number is finite, masses and stiffnesses
// are positive where the checker says so. Returns "" or the first violation.
#include <cmath>
#include <string>

#include "model/analysis_case.hpp"

namespace imra::fuzz {

inline std::string model_invariant_violation(const model::AnalysisCase& ac) {
  auto finite = [](double v) { return std::isfinite(v); };
  const model::RotorModel& r = ac.rotor;
  if (!finite(r.root_offset) || !(r.root_offset >= 0.0) || !(r.root_offset < 1.0)) return "root offset";
  if (!finite(r.air_density) || r.air_density < 0.0) return "air density";
  if (!finite(r.precone)) return "precone";
  for (const auto& s : r.blade.stations()) {
    const auto& p = s.p;
    for (double v : {s.x, p.mass, p.ei_flap, p.ei_lag, p.gj, p.ea, p.km1, p.km2, p.eg, p.xa, p.chord, p.twist})
      if (!finite(v)) return "a non-finite station property";
    if (!(p.mass > 0.0) || !(p.ei_flap > 0.0) || !(p.ei_lag > 0.0) || !(p.gj > 0.0)) return "a non-positive mass or stiffness";
  }
  for (const auto& m : r.masses)
    if (!finite(m.x) || !finite(m.mass) || !finite(m.ix)) return "a concentrated mass";
  for (double v : {r.root.k_flap, r.root.c_flap, r.root.k_lag, r.root.c_lag})
    if (!finite(v)) return "a root spring";
  if (ac.n_elements < 1) return "no elements";
  return {};
}

}  // namespace imra::fuzz
