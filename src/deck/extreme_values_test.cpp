// Extreme field values (issue 9): every field of every card of the project's decks,
// one at a time, set to values at the edge of what a double or an int holds (and
// to zero and negatives). The deck pipeline up to the model builder must never
// throw (what `imra` would report as an internal error, exit 70), and a deck it
// accepts must build a model that keeps the builder's promises (the deck fuzzer's
// invariants, fuzz/model_invariants.hpp). The fuzzer explores at random; this
// sweep is exhaustive over the fields and deterministic.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "deck/card_registry.hpp"
#include "deck/deck_checker.hpp"
#include "deck/deck_reader.hpp"
#include "deck/model_builder.hpp"
#include "fuzz/model_invariants.hpp"
#include "testing/file_text.hpp"

namespace imra::deck {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// The deck with one field's slot of a fixed-format card (8 or 16 columns) replaced by `value`.
std::string with_field(const std::vector<std::string>& lines, const RawField& f, CardFormat format,
                       const std::string& value) {
  const size_t slot = format == CardFormat::Large ? 16 : 8;
  const size_t at = slot == 16 ? 8 + 16 * static_cast<size_t>(f.field_no - 2) : 8 * static_cast<size_t>(f.field_no - 1);
  std::string out;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string l = lines[i];
    if (static_cast<int>(i) + 1 == f.where.line) {
      if (l.size() < at + slot) l.resize(at + slot, ' ');
      std::string v = value;
      v.resize(slot, ' ');
      l.replace(at, slot, v);
    }
    out += l + "\n";
  }
  return out;
}

struct Outcome {
  int variants = 0, refused = 0, built = 0;
};

// Runs the pipeline on `text` as if it were the file `path`; records failures in gtest.
void run_pipeline(const std::string& path, const std::string& text, const std::string& what, Outcome& n) {
  ++n.variants;
  try {
    Diagnostics diag;
    const DeckText t = read_deck_string(path, text, diag);
    const Deck d = check_deck(t, diag);
    if (diag.has_errors()) {
      ++n.refused;
      return;
    }
    const auto ac = build_analysis_case(d, diag);
    if (!ac || diag.has_errors()) {
      EXPECT_TRUE(diag.has_errors()) << what << ": no model and no error";
      ++n.refused;
      return;
    }
    ++n.built;
    const std::string bad = fuzz::model_invariant_violation(*ac);
    EXPECT_TRUE(bad.empty()) << what << ": a deck without errors built a bad model: " << bad;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": the pipeline threw (exit 70): " << e.what();
  }
}

void sweep_deck(const fs::path& deck, Outcome& n) {
  const std::string path = deck.string();
  const std::string text = testing::file_text(deck);
  const std::vector<std::string> lines = split_lines(text);
  Diagnostics diag;
  const DeckText t = read_deck_string(path, text, diag);
  ASSERT_FALSE(diag.has_errors()) << path << " must be a valid deck";
  for (const CardRecord& rec : t.cards) {
    const CardSpec* spec = find_card(rec.name);
    if (!spec || rec.format == CardFormat::Free) continue;  // free-field lines have no slots
    for (size_t i = 0; i < rec.fields.size() && i < spec->fields.size(); ++i) {
      const RawField& f = rec.fields[i];
      if (!f.where.file || *f.where.file != path || f.field_no < 2) continue;  // fields of the main file only
      std::vector<std::string> values;
      switch (spec->fields[i].type) {
        case FieldType::Real: values = {"0.0", "-1.0", "1.0e308", "-1.0e308", "1.0e-308", "1.0e30"}; break;
        case FieldType::Integer: values = {"0", "-1", "99999999", "-9999999"}; break;
        default: continue;
      }
      for (const auto& v : values)
        run_pipeline(path, with_field(lines, f, rec.format, v), f.where.str() + " " + rec.name + " " + spec->fields[i].name + " = " + v, n);
    }
  }
}

TEST(ExtremeFieldValues, NoDeckFieldReachesAnInternalError) {
  const fs::path root(IMRA_SOURCE_DIR);
  std::vector<fs::path> decks = {root / "decks" / "baseline.deck"};
  for (const auto& c : fs::directory_iterator(root / "validation" / "cases"))
    if (c.is_directory())
      for (const auto& e : fs::directory_iterator(c.path()))
        if (e.path().extension() == ".deck") decks.push_back(e.path());
  Outcome n;
  for (const auto& d : decks) sweep_deck(d, n);
  // Both sides are exercised: many variants are refused with located errors, many still build.
  EXPECT_GT(n.variants, 1000);
  EXPECT_GT(n.refused, 100);
  EXPECT_GT(n.built, 100);
  std::cout << "extreme field values: " << n.variants << " variants of " << decks.size() << " decks, " << n.refused
            << " refused with errors, " << n.built << " built\n";
}

}  // namespace
}  // namespace imra::deck
