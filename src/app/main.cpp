// imra: the command-line driver.
//   imra run DECK [-o OUTDIR] [-q]   solve a deck and write OUTDIR/<case>.out and <case>.json
//                                    (progress on stderr, a line per stage; -q: none)
//   imra check DECK             parse and validate only
//   imra plot SPEC... [-o OUTDIR] [--results-dir DIR]   render figure specifications (no solving)
//   imra cards [--markdown|--template]   the card reference from the registry
//   imra --version
// Exit codes: 0 ok, 1 deck (or figure specification) errors, 2 usage, 3 solver failure,
// 4 output error, 5 a figure could not be made, 70 internal error.
#include <algorithm>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "deck/card_docs.hpp"
#include "imra_config.hpp"
#include "app/run_case.hpp"
#if IMRA_HAVE_MPI
#include <mpi.h>

#include "app/mpi_distribution.hpp"
#endif
#if IMRA_HAVE_FIGURES
#include "figures/figure_output.hpp"
#include "figures/figure_spec.hpp"
#include "report/results_json.hpp"
#endif

namespace {

#if IMRA_HAVE_FIGURES
// The figures' outcome as the command's exit code (app/exit_codes.hpp).
int exit_code(imra::figures::FigureOutcome o) {
  using imra::figures::FigureOutcome;
  switch (o) {
    case FigureOutcome::Written: return imra::app::kExitOk;
    case FigureOutcome::InputError: return imra::app::kExitInputError;
    case FigureOutcome::OutputError: return imra::app::kExitOutputError;
    case FigureOutcome::FigureFailed: return imra::app::kExitFigureError;
  }
  return imra::app::kExitInternal;
}
#endif

int usage(std::ostream& os, int code) {
  os << "usage: imra run DECK [-o OUTDIR] [-q]\n"
        "       imra check DECK\n"
        "       imra plot SPEC... [-o OUTDIR] [--results-dir DIR]\n"
        "       imra cards [--markdown | --template]\n"
        "       imra --version\n"
        "exit codes: 0 ok, 1 deck or specification errors, 2 usage, 3 solver did not converge, 4 outputs not "
        "written,\n"
        "            5 a figure could not be made, 70 internal\n";
  return code;
}

// After the listing and results are written: the figures of the deck's PLOT cards.
int render_figures(const imra::report::CaseResults& r, const std::string& out_dir, std::ostream& out,
                   std::ostream& err) {
  if (r.analysis.plots.empty()) return imra::app::kExitOk;
#if IMRA_HAVE_FIGURES
  return exit_code(imra::figures::render_plot_requests(imra::report::results_json(r), r.analysis.plots, out_dir, out, err));
#else
  (void)out;
  (void)out_dir;
  err << "imra: this build has no figure support (src/figures); the PLOT cards were not rendered\n";
  return 5;
#endif
}

}  // namespace

int run_command(const std::vector<std::string>& a);

#if IMRA_HAVE_MPI
// Under mpirun (more than one rank) `imra run` distributes its sweep (app/mpi_distribution.hpp);
// every other command runs on rank 0 only. A plain `imra` (one rank) is the serial program.
imra::app::Distribution* g_distribution = nullptr;

// Started by an MPI launcher (mpirun, mpiexec, srun)? Their environment says so. Without
// one, imra does not initialise MPI at all: a singleton MPI_Init costs most of a second.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}
#endif

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
#if IMRA_HAVE_MPI
  if (!launched_by_mpi()) return run_command(a);
  MPI_Init(&argc, &argv);
  imra::app::Distribution d = imra::app::mpi_distribution();
  int rc = 0;
  if (d.ranks > 1) {
    g_distribution = &d;
    rc = (!a.empty() && a[0] == "run") || d.root() ? run_command(a) : 0;
  } else {
    rc = run_command(a);
  }
  // An internal error on one rank would leave the others waiting in the gather: end them all.
  if (d.ranks > 1 && rc == imra::app::kExitInternal) MPI_Abort(MPI_COMM_WORLD, rc);
  // The exit code of the run is the largest over the ranks (a failed point is marked in the
  // outputs and makes the run exit non-zero on rank 0).
  int worst = rc;
  MPI_Reduce(&rc, &worst, 1, MPI_INT, MPI_MAX, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return d.root() ? worst : rc;
#else
  return run_command(a);
#endif
}

int run_command(const std::vector<std::string>& a) {
  using namespace imra;
  try {
    if (a.empty()) return usage(std::cerr, app::kExitUsage);
    if (a[0] == "--version" || a[0] == "-V") {
      std::cout << "imra " << config::version << "\n";
      return app::kExitOk;
    }
    if (a[0] == "--help" || a[0] == "-h" || a[0] == "help") return usage(std::cout, app::kExitOk);
    if (a[0] == "cards") {
      if (a.size() == 1) std::cout << deck::cards_text();
      else if (a[1] == "--markdown") std::cout << deck::cards_markdown();
      else if (a[1] == "--template") std::cout << deck::deck_template();
      else return usage(std::cerr, app::kExitUsage);
      return app::kExitOk;
    }
    if (a[0] == "check") {
      if (a.size() != 2) return usage(std::cerr, app::kExitUsage);
      return app::run_deck(a[1], ".", true, std::cout, std::cerr);
    }
    if (a[0] == "run") {
      std::string deck, out = ".";
      bool quiet = false;
      for (size_t i = 1; i < a.size(); ++i) {
        if (a[i] == "-o" && i + 1 < a.size()) out = a[++i];
        else if (a[i] == "-q" || a[i] == "--quiet") quiet = true;
        else if (deck.empty() && !a[i].empty() && a[i][0] != '-') deck = a[i];
        else return usage(std::cerr, app::kExitUsage);
      }
      if (deck.empty()) return usage(std::cerr, app::kExitUsage);
#if IMRA_HAVE_MPI
      if (g_distribution && !g_distribution->root()) {
        std::ostringstream none;  // only rank 0 reports and writes
        return app::run_deck(deck, out, false, none, std::cerr, render_figures, nullptr, g_distribution);
      }
      return app::run_deck(deck, out, false, std::cout, std::cerr, render_figures, quiet ? nullptr : &std::cerr,
                           g_distribution);
#else
      return app::run_deck(deck, out, false, std::cout, std::cerr, render_figures, quiet ? nullptr : &std::cerr);
#endif
    }
    if (a[0] == "plot") {
      std::vector<std::string> specs;
      std::string out = ".", results_dir;
      for (size_t i = 1; i < a.size(); ++i) {
        if (a[i] == "-o" && i + 1 < a.size()) out = a[++i];
        else if (a[i] == "--results-dir" && i + 1 < a.size()) results_dir = a[++i];
        else if (!a[i].empty() && a[i][0] != '-') specs.push_back(a[i]);
        else return usage(std::cerr, app::kExitUsage);
      }
      if (specs.empty()) return usage(std::cerr, app::kExitUsage);
#if IMRA_HAVE_FIGURES
      // Each specification on its own: one that fails writes nothing; the exit code is the largest.
      int rc = app::kExitOk;
      for (const auto& spec : specs)
        rc = std::max(rc, exit_code(figures::plot_spec(spec, {out, results_dir}, std::cout, std::cerr)));
      return rc;
#else
      std::cerr << "imra: this build has no figure support (src/figures)\n";
      return app::kExitFigureError;
#endif
    }
    std::cerr << "imra: unknown command '" << a[0] << "'\n";
    return usage(std::cerr, app::kExitUsage);
  } catch (const std::exception& e) {
    std::cerr << "imra: internal error: " << e.what() << "\n";
    return app::kExitInternal;
  }
}
