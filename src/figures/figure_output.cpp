#include "figures/figure_output.hpp"

#include <filesystem>

#include "figures/damping_sweep.hpp"
#include "figures/fan_diagram.hpp"
#include "figures/mode_shapes.hpp"
#include "figures/root_locus.hpp"
#include "figures/tip_response.hpp"
#include "figures/hub_loads.hpp"

namespace imra::figures {

std::string figure_failure(const std::string& file, const std::string& source, const std::string& why) {
  return "imra: figure " + file + " (" + source + "): " + why + "; no image written";
}

FigureOutcome write_figure(const FigureJob& job, const std::string& out_dir, std::ostream& out, std::ostream& err) {
  const std::string path = (std::filesystem::path(out_dir) / job.file).string();
  try {
    plot::render_png(job.figure, path, job.metadata);
  } catch (const std::exception& e) {
    err << figure_failure(path, job.source, e.what()) << "\n";
    return FigureOutcome::FigureFailed;
  }
  out << "  wrote " << path << "\n";
  for (const auto& n : job.notes) out << "    not drawn (not converged): " << n << "\n";
  return FigureOutcome::Written;
}

void add_not_drawn_metadata(FigureJob& job) {
  if (job.notes.empty()) return;
  std::string v;
  for (const auto& n : job.notes) v += (v.empty() ? "" : "; ") + n;
  job.metadata.text.emplace_back("not-drawn", v);
}

FigureJob plot_request_job(const nlohmann::json& results, const model::PlotRequest& req) {
  const std::string what = "results of case " + results.value("case", std::string("?"));
  FigureJob job;
  job.file = req.file;
  job.source = "PLOT " + req.kind + " at " + req.where;
  const auto kind = parse_kind(req.kind);
  if (!kind || *kind == Kind::Valid || *kind == Kind::Stress || *kind == Kind::Section)
    throw FigureError("PLOT KIND " + req.kind + " cannot be drawn from the results of a run");
  job.kind = *kind;
  FigureOptions o;
  o.width = req.width;
  o.height = req.height;
  o.all_modes = req.all_modes;
  o.mode = req.mode;
  // A run with SUBCASE cards: TIPRESP and DAMPING overlay the subcases (one curve each, labelled by
  // the subcase's LABEL); ROOTLOC draws the first subcase (doc/results-schema.md, "subcases").
  const std::vector<ResultsCase> own = subcase_cases(results, "", what);
  const nlohmann::json* first_subcase = own.front().results != &results ? own.front().results : nullptr;
  switch (*kind) {
    case Kind::Fan:
      job.figure = fan_diagram(results, o, what);
      break;
    case Kind::Modes:
      job.figure = mode_shapes(results, o, what);
      break;
    case Kind::TipResponse:
      job.figure = tip_response(own, o);
      break;
    case Kind::Damping:
      job.figure = damping_sweep(own, o, &job.notes);
      break;
    case Kind::RootLocus:
      job.figure = root_locus(first_subcase ? *first_subcase : results, o, first_subcase ? own.front().what : what,
                              &job.notes);
      break;
    case Kind::HubLoads:
      job.figure = hub_loads_figure(results, o, what);
      break;
    default:
      break;
  }
  job.metadata = png_metadata(provenance_of(results, what), job.kind, job.figure.title);
  add_not_drawn_metadata(job);
  return job;
}

FigureOutcome render_plot_requests(const nlohmann::json& results, const std::vector<model::PlotRequest>& requests,
                         const std::string& out_dir, std::ostream& out, std::ostream& err) {
  FigureOutcome rc = FigureOutcome::Written;
  for (const auto& req : requests) {
    FigureJob job;
    try {
      job = plot_request_job(results, req);
    } catch (const std::exception& e) {
      err << figure_failure((std::filesystem::path(out_dir) / req.file).string(),
                            "PLOT " + req.kind + " at " + req.where, e.what())
          << "\n";
      rc = FigureOutcome::FigureFailed;
      continue;
    }
    rc = worse(rc, write_figure(job, out_dir, out, err));
  }
  return rc;
}

}  // namespace imra::figures
