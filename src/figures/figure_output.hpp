#pragma once
// Rendering figures to files: one FigureJob per PNG, and the hook `imra run`
// uses to render the figures its PLOT cards request.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "figures/figure_common.hpp"
#include "model/plot_request.hpp"
#include "plot/figure.hpp"

namespace imra::figures {

// What became of a figure request. The application maps it to its exit code
// (app/exit_codes.hpp: FigureFailed is kExitFigureError); the figures layer
// knows no exit codes. FigureFailed: bad or missing data in a results file,
// missing font, OSMesa or PNG failure; the message names the figure and no
// image is left behind.
enum class FigureOutcome {
  Written = 0,
  InputError,   // the specification or a file it names has errors (all reported, nothing written)
  OutputError,  // the output folder cannot be made
  FigureFailed,
};
// The worse of two outcomes (for a run that makes several figures).
inline FigureOutcome worse(FigureOutcome a, FigureOutcome b) { return a > b ? a : b; }

struct FigureJob {
  std::string file;    // output file name, in the output folder
  std::string source;  // what asked for it, for messages: "PLOT FAN at decks/baseline.deck:47:1"
  Kind kind = Kind::Fan;
  plot::Figure figure;
  plot::PngMetadata metadata;
  std::vector<std::string> notes;  // printed after "wrote ...": the sweep points not drawn (DAMPING, ROOTLOC)
};

// "imra: figure <file> (<source>): <why>; no image written" for a failure.
std::string figure_failure(const std::string& file, const std::string& source, const std::string& why);

// The PNG text chunk listing the points a figure does not draw (key "not-drawn", the notes joined by "; ").
void add_not_drawn_metadata(FigureJob& job);

// Renders the job into out_dir/file (atomically: a failed render leaves no file).
// Returns Written, or FigureFailed after printing the reason to err.
FigureOutcome write_figure(const FigureJob& job, const std::string& out_dir, std::ostream& out, std::ostream& err);

// Builds the figure a PLOT request asks for from a results file (the JSON of
// report::results_json); throws FigureError or plot::Error. TIPRESP draws the
// run's "response", DAMPING and ROOTLOC the run's "sweep".
FigureJob plot_request_job(const nlohmann::json& results, const model::PlotRequest& req);

// The `imra run` hook: renders every request into out_dir; a failure is reported
// and the other figures are still made. Returns Written or FigureFailed.
FigureOutcome render_plot_requests(const nlohmann::json& results, const std::vector<model::PlotRequest>& requests,
                         const std::string& out_dir, std::ostream& out, std::ostream& err);

}  // namespace imra::figures
