#pragma once
// Figure specification files (plots/*.spec): card-style files read with the
// deck reader in the PlotSpec context (cards FIGURE, RESULTS, VALCASE,
// SHEAR, BOXSEC, AXES; doc/figures.md). `imra plot SPEC` renders the
// figure a specification describes from files already written; nothing is solved.
#include <optional>
#include <ostream>
#include <string>

#include "deck/diagnostics.hpp"
#include "figures/figure_output.hpp"

namespace imra::figures {

struct PlotSpecOptions {
  std::string out_dir = ".";
  std::string results_dir;  // non-empty: read RESULTS files as <results_dir>/<file name>
};

// Reads and checks a specification and every file it names, and builds the
// figure. Input problems (the spec's own errors, a missing or unreadable
// results file, table or validation case) are reported into `diag` with the
// file:line:col of the card field that names them, and nullopt is returned.
// A figure that cannot be built from data that was read throws FigureError
// whose message is the complete report (figure_failure: names the figure).
std::optional<FigureJob> read_plot_spec(const std::string& spec_path, const PlotSpecOptions& opt,
                                        deck::Diagnostics& diag);

// `imra plot SPEC`: Written; InputError the specification or a file it names
// has errors (all reported, nothing written); OutputError the output folder
// cannot be made; FigureFailed the figure could not be made or written.
FigureOutcome plot_spec(const std::string& spec_path, const PlotSpecOptions& opt, std::ostream& out, std::ostream& err);

}  // namespace imra::figures
