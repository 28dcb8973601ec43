#pragma once
// The main job's converged point for the benchmarks that time work on it (threads_bench,
// dynamic_inflow_bench): decks/baseline.deck read and tuned, its rotating modes and basis, and its
// forward-flight point solved on one thread. Not timed. IMRA_SOURCE_DIR names the source tree
// (bench/CMakeLists.txt).
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/run_case.hpp"
#include "fem/rotating_modes.hpp"
#include "solve/forward_flight.hpp"
#include "solve/frequency_tuning.hpp"

#ifndef IMRA_SOURCE_DIR
#error "IMRA_SOURCE_DIR must name the source tree (bench/CMakeLists.txt)"
#endif

namespace imra::bench {

struct BaselinePoint {
  model::AnalysisCase ac;
  fem::ModalSolution modes;
  std::vector<int> basis;
  solve::FlightPoint point;  // the converged point (one thread)
};

// Throws std::runtime_error naming `who` when the deck does not load, TUNE or the point fails.
inline void solve_baseline_point(BaselinePoint& b, const std::string& who) {
  auto loaded = app::load_case(std::string(IMRA_SOURCE_DIR) + "/decks/baseline.deck", std::cerr);
  if (!loaded) throw std::runtime_error(who + ": decks/baseline.deck did not load");
  b.ac = std::move(loaded->second);
  if (!solve::tune_frequencies(b.ac.rotor, b.ac.tune, b.ac.n_elements, b.ac.modes.pitch).converged)
    throw std::runtime_error(who + ": TUNE did not converge");
  b.modes = fem::rotating_modes(b.ac.rotor, b.ac.n_elements, b.ac.modes.pitch);
  b.basis = fem::select_modal_basis(b.modes, b.ac.modes);
  b.ac.threads = 1;
  solve::ForwardFlightResults r = solve::solve_forward_flight(b.ac, b.ac.rotor, b.modes, b.basis);
  if (r.points.size() != 1 || !r.points.front().ok()) throw std::runtime_error(who + ": the point failed");
  b.point = std::move(r.points.front());
}

}  // namespace imra::bench
