// imra: the command-line driver.
//   imra run DECK [-o OUTDIR]   solve a deck and write OUTDIR/<case>.out and <case>.json
//   imra check DECK             parse and validate only
//   imra plot SPEC... [-o OUTDIR] [--results-dir DIR]   render figure specifications (no solving)
//   imra cards [--markdown|--template]   the card reference from the registry
//   imra --version
// Exit codes: 0 ok, 1 deck (or figure specification) errors, 2 usage, 3 solver failure,
// 4 output error, 5 a figure could not be made, 70 internal error.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "deck/card_docs.hpp"
#include "imra_config.hpp"
#include "app/run_case.hpp"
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
  os << "usage: imra run DECK [-o OUTDIR]\n"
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

int main(int argc, char** argv) {
  using namespace imra;
  std::vector<std::string> a(argv + 1, argv + argc);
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
      for (size_t i = 1; i < a.size(); ++i) {
        if (a[i] == "-o" && i + 1 < a.size()) out = a[++i];
        else if (deck.empty() && !a[i].empty() && a[i][0] != '-') deck = a[i];
        else return usage(std::cerr, app::kExitUsage);
      }
      if (deck.empty()) return usage(std::cerr, app::kExitUsage);
      return app::run_deck(deck, out, false, std::cout, std::cerr, render_figures);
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
