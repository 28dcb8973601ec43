// PLOT cards of a deck: requests built, errors reported in file:line:col form,
// and the card reference groups deck and figure-specification cards.
#include <gtest/gtest.h>

#include <sstream>

#include "deck/card_docs.hpp"
#include "deck/card_registry.hpp"
#include "deck/plot_request_builder.hpp"
#include "figures/figure_output.hpp"
#include "figures/test_support.hpp"
#include "app/run_case.hpp"

namespace imra::figures {
namespace {

// The small NONDIM test deck with the given extra cards.
std::string deck_text(const std::string& extra) {
  return test::small_deck("plot card test", extra);
}
using test::kFirstExtraLine;

TEST(PlotCards, RequestsFromTheDeck) {
  test::TempDir t;
  const std::string path = t / "plots.deck";
  test::write_text(path,
                   deck_text("FANPLOT 0.0     1.2     4\nPLOT    FAN\nPLOT, MODES, my_modes.png, 800, 900, ALL\n"));
  std::ostringstream err;
  auto loaded = app::load_case(path, err);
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
  test::write_text(path, deck_text("PLOT    BODE\n"                         // unknown kind
                                   "PLOT    MODES                   100\n"  // height out of range
                                   "FIGURE  FAN\n"));                       // a figure-spec card in a deck
  std::ostringstream err;
  EXPECT_FALSE(app::load_case(path, err));
  const std::string e = err.str();
  const auto at = [&](int line, int col) { return test::error_at(path, line, col); };
  const int l = kFirstExtraLine;
  EXPECT_NE(e.find(at(l, 9) + "PLOT field 2 (KIND): 'BODE' is not one of FAN, MODES, TIPRESP, DAMPING, ROOTLOC"),
            std::string::npos)
      << e;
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
  EXPECT_FALSE(app::load_case(path, err));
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

TEST(PlotCards, ForwardFlightKinds) {
  test::TempDir t;
  const std::string path = t / "ff.deck";
  test::write_text(path, deck_text("PLOT    TIPRESP\n"
                                   "PLOT, TIPRESP, tip2.png, 800, 600, , LAG1\n"));
  std::ostringstream err;
  auto loaded = app::load_case(path, err);
  ASSERT_TRUE(loaded) << err.str();
  const auto& plots = loaded->second.plots;
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(plots[0].kind, "TIPRESP");
  EXPECT_EQ(plots[0].file, "ff_tipresp.png");
  EXPECT_EQ(plots[0].width, 1000);
  EXPECT_EQ(plots[0].height, 900);
  EXPECT_EQ(plots[1].mode, "LAG1");
  // MODE means nothing to TIPRESP: a warning at the field.
  EXPECT_NE(err.str().find(path + ":" + std::to_string(kFirstExtraLine + 1) +
                           ":38: warning: PLOT field 7 (MODE) is not used by a TIPRESP figure"),
            std::string::npos)
      << err.str();
}

TEST(PlotCards, DampingAndRootLocusNeedASweep) {
  test::TempDir t;
  const std::string path = t / "nosweep.deck";
  test::write_text(path, deck_text("PLOT    DAMPING\n"
                                   "PLOT, ROOTLOC, locus.png\n"
                                   "PLOT, DAMPING, d2.png, , , , WOBBLE1\n"));
  std::ostringstream err;
  EXPECT_FALSE(app::load_case(path, err));
  const std::string e = err.str();
  const auto at = [&](int line, int col) { return test::error_at(path, line, col); };
  const int l = kFirstExtraLine;
  EXPECT_NE(e.find(at(l, 9) + "PLOT field 2 (KIND) = DAMPING needs a SWEEP card"), std::string::npos) << e;
  EXPECT_NE(e.find(at(l + 1, 7) + "PLOT field 2 (KIND) = ROOTLOC needs a SWEEP or a FLOQUET card"), std::string::npos) << e;
  EXPECT_NE(e.find(at(l + 2, 30) + "PLOT field 7 (MODE) = 'WOBBLE1' is not a mode label"), std::string::npos) << e;
  EXPECT_TRUE(deck::is_mode_label_text("FLAP12"));
  EXPECT_TRUE(deck::is_mode_label_text("AXIAL1"));
  EXPECT_FALSE(deck::is_mode_label_text("LAG0"));
  EXPECT_FALSE(deck::is_mode_label_text("lag1"));
}

// The `imra run` hook on a run's results: TIPRESP from "response", DAMPING and
// ROOTLOC from "sweep"; a missing member is a figure error naming it.
TEST(PlotCards, RequestJobsForTheForwardFlightKinds) {
  model::PlotRequest tip{"TIPRESP", "t.png", 1000, 900, false, "", "d.deck:12:1"};
  const FigureJob tj = plot_request_job(test::testdata_json("tip_semi_implicit.json"), tip);
  EXPECT_EQ(tj.kind, Kind::TipResponse);
  EXPECT_EQ(tj.figure.panels.size(), 3u);
  EXPECT_EQ(tj.source, "PLOT TIPRESP at d.deck:12:1");

  model::PlotRequest damp{"DAMPING", "d.png", 1000, 700, false, "FLAP1", "d.deck:13:1"};
  const FigureJob dj = plot_request_job(test::testdata_json("sweep_ply_p30.json"), damp);
  EXPECT_EQ(dj.figure.title, "Damping of the 1st flap mode: Synthetic stability sweep, ply angle +30 deg");
  EXPECT_EQ(dj.notes, (std::vector<std::string>{"\\mu = 0.4 (trim failed)"}));
  std::map<std::string, std::string> meta(dj.metadata.text.begin(), dj.metadata.text.end());
  EXPECT_EQ(meta["not-drawn"], "\\mu = 0.4 (trim failed)");
  EXPECT_EQ(meta["figure-kind"], "DAMPING");

  model::PlotRequest loc{"ROOTLOC", "r.png", 1000, 750, false, "", "d.deck:14:1"};
  EXPECT_EQ(plot_request_job(test::testdata_json("sweep_ply_0.json"), loc).figure.panels[0].series.size(), 6u);

  // A hover run has neither member: each figure fails on its own, naming the member.
  test::TempDir t;
  std::ostringstream out, err;
  EXPECT_EQ(render_plot_requests(test::fixture_results(), {tip, loc}, t.path().string(), out, err), FigureOutcome::FigureFailed);
  EXPECT_NE(err.str().find("(PLOT TIPRESP at d.deck:12:1): results of case fixture: no 'response' member"),
            std::string::npos)
      << err.str();
  EXPECT_NE(err.str().find("(PLOT ROOTLOC at d.deck:14:1): results of case fixture: no 'sweep' member"),
            std::string::npos)
      << err.str();
  EXPECT_FALSE(std::filesystem::exists(t / "t.png"));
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
