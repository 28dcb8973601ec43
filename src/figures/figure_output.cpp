#include "figures/figure_output.hpp"

#include <filesystem>

#include "figures/fan_diagram.hpp"
#include "figures/mode_shapes.hpp"

namespace imra::figures {

std::string figure_failure(const std::string& file, const std::string& source, const std::string& why) {
  return "imra: figure " + file + " (" + source + "): " + why + "; no image written";
}

int write_figure(const FigureJob& job, const std::string& out_dir, std::ostream& out, std::ostream& err) {
  const std::string path = (std::filesystem::path(out_dir) / job.file).string();
  try {
    plot::render_png(job.figure, path, job.metadata);
  } catch (const std::exception& e) {
    err << figure_failure(path, job.source, e.what()) << "\n";
    return kExitFigureError;
  }
  out << "  wrote " << path << "\n";
  return 0;
}

FigureJob plot_request_job(const nlohmann::json& results, const model::PlotRequest& req) {
  const std::string what = "results of case " + results.value("case", std::string("?"));
  FigureJob job;
  job.file = req.file;
  job.source = "PLOT " + req.kind + " at " + req.where;
  const auto kind = parse_kind(req.kind);
  if (!kind || (*kind != Kind::Fan && *kind != Kind::Modes))
    throw FigureError("PLOT KIND " + req.kind + " cannot be drawn from the results of a run");
  job.kind = *kind;
  FigureOptions o;
  o.width = req.width;
  o.height = req.height;
  o.all_modes = req.all_modes;
  job.figure = *kind == Kind::Fan ? fan_diagram(results, o, what) : mode_shapes(results, o, what);
  job.metadata = png_metadata(provenance_of(results, what), job.kind, job.figure.title);
  return job;
}

int render_plot_requests(const nlohmann::json& results, const std::vector<model::PlotRequest>& requests,
                         const std::string& out_dir, std::ostream& out, std::ostream& err) {
  int rc = 0;
  for (const auto& req : requests) {
    FigureJob job;
    try {
      job = plot_request_job(results, req);
    } catch (const std::exception& e) {
      err << figure_failure((std::filesystem::path(out_dir) / req.file).string(),
                            "PLOT " + req.kind + " at " + req.where, e.what())
          << "\n";
      rc = kExitFigureError;
      continue;
    }
    if (write_figure(job, out_dir, out, err) != 0) rc = kExitFigureError;
  }
  return rc;
}

}  // namespace imra::figures
