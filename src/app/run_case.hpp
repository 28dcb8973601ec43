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

// Told each stage of a run as it starts ("rotating modes: 200 elements").
using Progress = std::function<void(const std::string& stage)>;

// Solves an analysis case (throws solve::SolverError with the history on non-convergence).
CaseResults solve_case(deck::Deck deck, model::AnalysisCase analysis, const Progress& progress = {});

// Reads a deck; on errors prints them to `err` and returns nullopt.
std::optional<std::pair<deck::Deck, model::AnalysisCase>> load_case(const std::string& path, std::ostream& err);

// Called by run_deck after the listing, results and tables are staged, before the output
// set is committed (report/output_set.hpp): the app renders the deck's figures into
// `out_dir`, the staging folder, so that they are part of the set. Returns an exit code;
// non-zero fails the run.
using AfterWrite = std::function<int(const CaseResults& results, const std::string& out_dir, std::ostream& out,
                                     std::ostream& err)>;

// imra run / imra check. Returns the exit code. With `progress` set, a line per stage
// of the run ("imra: <deck>: rotating modes ...") goes there (imra run prints it on stderr).
int run_deck(const std::string& deck_path, const std::string& out_dir, bool check_only, std::ostream& out,
             std::ostream& err, const AfterWrite& after_write = {}, std::ostream* progress = nullptr);

}  // namespace imra::app
