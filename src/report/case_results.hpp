#pragma once
// The results of one analysis case, as the run driver (app/run_case.hpp) hands
// them to the report layer (listing, results file) and the figures.
#include <optional>
#include <vector>

#include "deck/deck_checker.hpp"
#include "fem/fan_plot.hpp"
#include "fem/rotating_modes.hpp"
#include "model/analysis_case.hpp"
#include "solve/basis_convergence.hpp"
#include "solve/forward_flight.hpp"
#include "solve/frequency_tuning.hpp"
#include "solve/static_solution.hpp"

namespace imra::report {

struct CaseResults {
  deck::Deck deck;
  model::AnalysisCase analysis;
  std::optional<solve::TuningResult> tuning;
  fem::ModalSolution modes;
  std::vector<int> basis;
  std::optional<fem::FanPlotData> fan;
  struct StaticCase {
    model::StaticLoadCase loads;
    solve::StaticResult result;                // with the deck's structural path
    std::vector<solve::StaticResult> others;   // COMPARE YES: the other two paths
  };
  std::vector<StaticCase> statics;
  std::optional<solve::ForwardFlightResults> forward;  // TRIM card
  std::optional<solve::BasisConvergence> basis_check;  // MODES CHECK YES (with FLOQUET)
  // SUBCASE cards: the forward-flight analysis of every subcase, in ID order (`forward` is then empty).
  struct SubcaseResult {
    model::Subcase subcase;
    solve::ForwardFlightResults forward;
    double cpu_seconds = 0.0, wall_seconds = 0.0;  // the whole subcase (every point)
  };
  std::vector<SubcaseResult> subcases;
  bool all_converged() const {
    if (forward && !forward->all_converged()) return false;
    for (const auto& s : subcases)
      if (!s.forward.all_converged()) return false;
    return true;
  }
};

}  // namespace imra::report
