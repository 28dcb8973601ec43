// imra: the command-line driver.
//   imra run DECK [-o OUTDIR]   solve a deck and write OUTDIR/<case>.out and <case>.json
//   imra check DECK             parse and validate only
//   imra cards [--markdown|--template]   the card reference from the registry
//   imra --version
// Exit codes: 0 ok, 1 deck errors, 2 usage, 3 solver failure, 4 output error, 70 internal error.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "deck/card_docs.hpp"
#include "imra_config.hpp"
#include "report/run_case.hpp"

namespace {

int usage(std::ostream& os, int code) {
  os << "usage: imra run DECK [-o OUTDIR]\n"
        "       imra check DECK\n"
        "       imra cards [--markdown | --template]\n"
        "       imra --version\n"
        "exit codes: 0 ok, 1 deck errors, 2 usage, 3 solver did not converge, 4 outputs not written, 70 internal\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace imra;
  std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if (a.empty()) return usage(std::cerr, report::kExitUsage);
    if (a[0] == "--version" || a[0] == "-V") {
      std::cout << "imra " << config::version << "\n";
      return report::kExitOk;
    }
    if (a[0] == "--help" || a[0] == "-h" || a[0] == "help") return usage(std::cout, report::kExitOk);
    if (a[0] == "cards") {
      if (a.size() == 1) std::cout << deck::cards_text();
      else if (a[1] == "--markdown") std::cout << deck::cards_markdown();
      else if (a[1] == "--template") std::cout << deck::deck_template();
      else return usage(std::cerr, report::kExitUsage);
      return report::kExitOk;
    }
    if (a[0] == "check") {
      if (a.size() != 2) return usage(std::cerr, report::kExitUsage);
      return report::run_deck(a[1], ".", true, std::cout, std::cerr);
    }
    if (a[0] == "run") {
      std::string deck, out = ".";
      for (size_t i = 1; i < a.size(); ++i) {
        if (a[i] == "-o" && i + 1 < a.size()) out = a[++i];
        else if (deck.empty() && !a[i].empty() && a[i][0] != '-') deck = a[i];
        else return usage(std::cerr, report::kExitUsage);
      }
      if (deck.empty()) return usage(std::cerr, report::kExitUsage);
      return report::run_deck(deck, out, false, std::cout, std::cerr);
    }
    std::cerr << "imra: unknown command '" << a[0] << "'\n";
    return usage(std::cerr, report::kExitUsage);
  } catch (const std::exception& e) {
    std::cerr << "imra: internal error: " << e.what() << "\n";
    return report::kExitInternal;
  }
}
