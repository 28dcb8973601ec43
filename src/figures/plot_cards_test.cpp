// PLOT cards of a deck: requests built, errors reported in file:line:col form,
// and the card reference groups deck and figure-specification cards.
#include <gtest/gtest.h>

#include <sstream>

#include "deck/card_docs.hpp"
#include "deck/card_registry.hpp"
#include "figures/test_support.hpp"
#include "report/run_case.hpp"

namespace imra::figures {
namespace {

// The small NONDIM test deck with the given extra cards.
std::string deck_text(const std::string& extra) { return test::small_deck("plot card test", extra); }
using test::kFirstExtraLine;

TEST(PlotCards, RequestsFromTheDeck) {
  test::TempDir t;
  const std::string path = t / "plots.deck";
  test::write_text(path,
                   deck_text("FANPLOT 0.0     1.2     4\nPLOT    FAN\nPLOT, MODES, my_modes.png, 800, 900, ALL\n"));
  std::ostringstream err;
  auto loaded = report::load_case(path, err);
  ASSERT_TRUE(loaded) << err.str();
  const auto& plots = loaded->second.plots;
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(plots[0].kind, "FAN");
  EXPECT_EQ(plots[0].file, "plots_fan.png");  // <case>_<kind>.png
  EXPECT_EQ(plots[0].width, 1000);
  EXPECT_EQ(plots[0].height, 700);
  EXPECT_FALSE(plots[0].all_modes);
  EXPECT_EQ(plots[0].where, path + ":" + std::to_string(kFirstExtraLine + 1) + ":1");
  EXPECT_EQ(plots[1].kind, "MODES");
  EXPECT_EQ(plots[1].file, "my_modes.png");
  EXPECT_EQ(plots[1].width, 800);
  EXPECT_EQ(plots[1].height, 900);
  EXPECT_TRUE(plots[1].all_modes);
}

TEST(PlotCards, ErrorsWithFileLineColumn) {
  test::TempDir t;
  const std::string path = t / "bad.deck";
  test::write_text(path, deck_text("PLOT    TIPRESP\n"                      // unknown kind
                                   "PLOT    MODES                   100\n"  // height out of range
                                   "FIGURE  FAN\n"));                       // a figure-spec card in a deck
  std::ostringstream err;
  EXPECT_FALSE(report::load_case(path, err));
  const std::string e = err.str();
  const auto at = [&](int line, int col) { return test::error_at(path, line, col); };
  const int l = kFirstExtraLine;
  EXPECT_NE(e.find(at(l, 9) + "PLOT field 2 (KIND): 'TIPRESP' is not one of FAN, MODES"), std::string::npos) << e;
  EXPECT_NE(e.find(at(l + 1, 33) + "PLOT field 5 (HEIGHT) = 100 violates 200 <= HEIGHT <= 4000"), std::string::npos)
      << e;
  EXPECT_NE(e.find(at(l + 2, 1) + "card FIGURE belongs in a figure specification (plots/*.spec), not here"),
            std::string::npos)
      << e;
}

TEST(PlotCards, CrossCardErrors) {
  test::TempDir t;
  const std::string path = t / "bad.deck";
  test::write_text(path, deck_text("PLOT    FAN\n"
                                   "PLOT, MODES, out/m.png\n"
                                   "PLOT, MODES, m.jpg\n"
                                   "PLOT, MODES, same.png\n"
                                   "PLOT, MODES, SAME.png\n"));
  std::ostringstream err;
  EXPECT_FALSE(report::load_case(path, err));
  const std::string e = err.str();
  const auto at = [&](int line, int col) { return test::error_at(path, line, col); };
  const int l = kFirstExtraLine;
  EXPECT_NE(e.find(at(l, 9) + "PLOT field 2 (KIND) = FAN needs fan-plot data: add a FANPLOT card"), std::string::npos)
      << e;
  EXPECT_NE(e.find(at(l + 1, 14) + "PLOT field 3 (FILE) = 'out/m.png' must be a plain file name"), std::string::npos)
      << e;
  EXPECT_NE(e.find(at(l + 2, 14) + "PLOT field 3 (FILE) = 'm.jpg' must end in .png"), std::string::npos) << e;
  EXPECT_NE(e.find(at(l + 4, 14) + "PLOT MODES would write 'SAME.png', which the PLOT card at " + path + ":" +
                   std::to_string(l + 3) + ":1 already writes"),
            std::string::npos)
      << e;
}

TEST(PlotCards, ReferenceGroupsDeckAndSpecCards) {
  const std::string md = deck::cards_markdown();
  const size_t deck_h = md.find("## Analysis deck cards"), spec_h = md.find("## Figure specification cards"),
               dir_h = md.find("## Directives");
  ASSERT_NE(deck_h, std::string::npos);
  ASSERT_NE(spec_h, std::string::npos);
  ASSERT_NE(dir_h, std::string::npos);
  EXPECT_LT(deck_h, spec_h);
  EXPECT_LT(spec_h, dir_h);
  auto section_of = [&](const std::string& card) { return md.find("\n### " + card + "\n"); };
  EXPECT_GT(section_of("PLOT"), deck_h);
  EXPECT_LT(section_of("PLOT"), spec_h);
  for (const char* c : {"FIGURE", "RESULTS", "VALCASE", "REFLAB", "SHEAR", "BOXSEC", "AXES", "XLABEL", "YLABEL"}) {
    EXPECT_GT(section_of(c), spec_h) << c;
    EXPECT_LT(section_of(c), dir_h) << c;
    ASSERT_NE(deck::find_card(c), nullptr);
    EXPECT_EQ(deck::find_card(c)->context, deck::CardContext::PlotSpec) << c;
  }
  EXPECT_GT(section_of("INCLUDE"), dir_h);
  const std::string text = deck::cards_text();
  EXPECT_LT(text.find("== Analysis deck cards"), text.find("== Figure specification cards"));
  // The template stays a valid deck: the figure-spec part comes after ENDDATA.
  const std::string tpl = deck::deck_template();
  EXPECT_LT(tpl.find("\nENDDATA\n"), tpl.find("$FIGURE"));
}

TEST(PlotCards, FieldsFitSmallFieldForm) {
  // At most 8 fields on the first line of every plot card (no continuation needed).
  for (const char* c :
       {"PLOT", "FIGURE", "RESULTS", "VALCASE", "REFLAB", "SHEAR", "BOXSEC", "AXES", "XLABEL", "YLABEL"})
    EXPECT_LE(deck::find_card(c)->fields.size(), 8u) << c;
}

}  // namespace
}  // namespace imra::figures
