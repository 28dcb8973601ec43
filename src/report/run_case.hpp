#pragma once
// One analysis from deck to outputs: read and check the deck, build the model,
// tune, solve the rotating modes and the fan plot, write the listing and the
// results file. Used by `imra run` / `imra check` and by the validation harness.
#include <functional>
#include <optional>
#include <ostream>
#include <string>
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

// Exit codes of the `imra` command (doc/user-guide.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitInputError = 1,     // the deck has errors (all reported)
  kExitUsage = 2,          // bad command line
  kExitSolverFailure = 3,  // a solver did not converge (history reported, no results written)
  kExitOutputError = 4,    // outputs could not be written
  kExitFigureError = 5,    // a requested figure could not be made (named; no image left behind)
  kExitInternal = 70,      // a bug
};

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
};

class SolverFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Solves an analysis case (throws SolverFailure with the history on non-convergence).
CaseResults solve_case(deck::Deck deck, model::AnalysisCase analysis);

// Reads a deck; on errors prints them to `err` and returns nullopt.
std::optional<std::pair<deck::Deck, model::AnalysisCase>> load_case(const std::string& path, std::ostream& err);

// Called by run_deck after the listing and results are written (the app uses it
// to render the figures the deck asks for). Returns an exit code; non-zero fails the run.
using AfterWrite = std::function<int(const CaseResults& results, const std::string& out_dir, std::ostream& out,
                                     std::ostream& err)>;

// imra run / imra check. Returns the exit code.
int run_deck(const std::string& deck_path, const std::string& out_dir, bool check_only, std::ostream& out,
             std::ostream& err, const AfterWrite& after_write = {});

}  // namespace imra::report
