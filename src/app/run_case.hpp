#pragma once
// The run driver (application layer): one analysis from deck to outputs: read
// and check the deck, build the model, tune, solve the rotating modes and the
// fan plot, the statics and forward flight, write the listing and the results
// file. Used by `imra run` / `imra check` and by the validation harness.
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"
#include "report/case_results.hpp"
#include "solve/solver_error.hpp"

namespace imra::app {

using report::CaseResults;

// Solves an analysis case (throws solve::SolverError with the history on non-convergence).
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

}  // namespace imra::app
