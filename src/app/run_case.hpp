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

// A distributed run (app/distributed_sweep.hpp): this process is rank `rank` of `ranks`.
// A sweep's points are split into `ranks` contiguous blocks (solve::block_of); each rank
// solves its own, and `gather` (called on every rank with its block's points, in order)
// returns on rank 0 every point of the sweep in order (elsewhere: anything). Only rank 0
// solves the rest of the case (statics, fan plot, a single point, the basis check) and
// writes the output set.
struct Distribution {
  int rank = 0, ranks = 1;
  std::function<std::vector<solve::FlightPoint>(const std::vector<solve::FlightPoint>& mine)> gather;
  bool root() const { return rank == 0; }
};

// Solves an analysis case (throws solve::SolverError with the history on non-convergence).
CaseResults solve_case(deck::Deck deck, model::AnalysisCase analysis, const Progress& progress = {},
                       const Distribution* distribution = nullptr);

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
// With `distribution` (ranks > 1), ranks other than 0 solve their block and write nothing.
int run_deck(const std::string& deck_path, const std::string& out_dir, bool check_only, std::ostream& out,
             std::ostream& err, const AfterWrite& after_write = {}, std::ostream* progress = nullptr,
             const Distribution* distribution = nullptr);

}  // namespace imra::app
