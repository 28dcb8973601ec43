// libFuzzer target: the deck pipeline up to the model builder (read, check,
// build), never a solver. A deck may produce any number of diagnostics; what it
// must never do is throw (an exit 70 of `imra`), trip a sanitizer, hang, or build
// a model with non-finite numbers. doc/fuzzing.md says how to run it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "deck/deck_checker.hpp"
#include "deck/deck_reader.hpp"
#include "deck/model_builder.hpp"
#include "fuzz/model_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace imra::deck;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  // As if the deck sat in decks/: relative INCLUDEs and AIRFOIL FILEs find the real files there.
  const std::string path = std::string(IMRA_SOURCE_DIR) + "/decks/fuzz-input.deck";
  Diagnostics diag;
  const DeckText text = read_deck_string(path, bytes, diag);
  const Deck deck = check_deck(text, diag);
  if (!diag.has_errors()) {
    const auto analysis = build_analysis_case(deck, diag);
    if (analysis && !diag.has_errors()) {
      const std::string bad = imra::fuzz::model_invariant_violation(*analysis);
      if (!bad.empty()) {
        std::fprintf(stderr, "deck_fuzzer: a deck without errors built a bad model: %s\n", bad.c_str());
        std::abort();
      }
    }
    if (!analysis && !diag.has_errors()) {
      std::fprintf(stderr, "deck_fuzzer: no model and no error\n");
      std::abort();
    }
  }
  for (const auto& d : diag.all()) (void)format_diagnostic(d);
  return 0;
}
