#pragma once
// The benchmark blade and flight condition of forward_flight_bench.cpp (doc/benchmarks.md,
// "Forward flight"), shared with the load-quadrature study: the baseline rotor with Lock number
// 5.5 (air density 5.5 / 3 / (2 pi c), c = 0.055), propulsive trim with C_W 0.005, f/A 0.01,
// h_cg 0.2 R and uniform Glauert inflow.
#include <cmath>

#include "model/forward_flight.hpp"
#include "model/uniform_rotor.hpp"

namespace imra::bench {

inline constexpr double kLock = 5.5;
inline constexpr double kChord = 0.055;

inline model::RotorModel benchmark_rotor() {
  model::RotorModel r = model::baseline_rotor();
  r.air_density = kLock / 3.0 / (2 * M_PI * kChord);
  return r;
}

inline model::TrimSpec benchmark_trim() {
  model::TrimSpec t;
  t.kind = model::TrimKind::Propulsive;
  t.inflow = model::InflowModel::Uniform;
  t.weight_coefficient = 0.005;
  t.flat_plate = 0.01;
  t.h_cg = 0.2;
  return t;
}

}  // namespace imra::bench
