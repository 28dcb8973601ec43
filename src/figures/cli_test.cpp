// The imra executable: `imra plot` and `imra run` with PLOT cards.
#include <gtest/gtest.h>

#include "figures/test_support.hpp"

namespace imra::figures {
namespace {

namespace fs = std::filesystem;

const std::string kDeck = test::small_deck("cli plot test",
                                           "FANPLOT 0.0     1.2     6\n"
                                           "PLOT    FAN\n"
                                           "PLOT, MODES, shapes.png, 700, 800\n");

bool folder_empty_or_absent(const fs::path& p) {
  return !fs::exists(p) || fs::is_empty(p);
}

TEST(Cli, RunWritesTheRequestedFigures) {
  test::TempDir t;
  const std::string deck = t / "cli.deck";
  test::write_text(deck, kDeck);
  const auto r = test::run_imra("run " + test::quoted(deck) + " -o " + test::quoted(t / "out"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(t / "out/cli.json"));
  EXPECT_TRUE(fs::exists(t / "out/cli.out"));
  const test::Png fan = test::read_png(t / "out/cli_fan.png");
  EXPECT_EQ(fan.width, 1000);
  EXPECT_EQ(fan.get("deck"), deck);
  EXPECT_EQ(fan.get("figure-kind"), "FAN");
  EXPECT_EQ(fan.get("deck-sha256").size(), 64u);
  const test::Png modes = test::read_png(t / "out/shapes.png");
  EXPECT_EQ(modes.width, 700);
  EXPECT_EQ(modes.height, 800);
  EXPECT_EQ(modes.get("figure-kind"), "MODES");
  EXPECT_NE(r.out.find("wrote " + (fs::path(t / "out") / "shapes.png").string()), std::string::npos) << r.out;

  // `imra plot` remakes the fan diagram from the results file; nothing is solved.
  const std::string spec = t / "fan.spec";
  test::write_text(spec, "FIGURE, FAN, again.png\nRESULTS, out/cli.json\nENDDATA\n");
  const auto p = test::run_imra("plot " + test::quoted(spec) + " -o " + test::quoted(t / "figs"));
  ASSERT_EQ(p.code, 0) << p.err;
  const test::Png again = test::read_png(t / "figs/again.png");
  EXPECT_EQ(again.get("deck"), deck);
  EXPECT_EQ(again.get("deck-sha256"), fan.get("deck-sha256"));
  EXPECT_EQ(again.get("figure-spec"), spec);
}

TEST(Cli, PlotWithMissingResultsExitsOneAndWritesNothing) {
  test::TempDir t;
  const std::string spec = t / "fan.spec";
  test::write_text(spec, "FIGURE  FAN\nRESULTS, ../nowhere/baseline.json\nENDDATA\n");
  const auto r = test::run_imra("plot " + test::quoted(spec) + " -o " + test::quoted(t / "figs"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(
      r.err.find(spec + ":2:10: error: RESULTS field 2 (FILE): cannot read results file '../nowhere/baseline.json'"),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("no figure was written"), std::string::npos) << r.err;
  EXPECT_TRUE(folder_empty_or_absent(t / "figs"));
}

TEST(Cli, MissingFontFailsNamingTheFigureWithoutAnImage) {
  test::TempDir t;
  const std::string deck = t / "cli.deck";
  test::write_text(deck, kDeck);
  const auto r =
      test::run_imra("run " + test::quoted(deck) + " -o " + test::quoted(t / "out"), "IMRA_FONT_DIR=" + t / "no_fonts");
  EXPECT_EQ(r.code, 5) << r.err;
  const std::string png = (fs::path(t / "out") / "cli_fan.png").string();
  EXPECT_NE(r.err.find("imra: figure " + png + " (PLOT FAN at " + deck + ":12:1): "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("DejaVuSans"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no image written"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(fs::exists(t / "out/shapes.png"));
  EXPECT_TRUE(fs::exists(t / "out/cli.json"));  // the results were written before the figures
  int run_folders = 0;  // the one set (report/output_set.hpp), no temporaries
  for (const auto& e : fs::directory_iterator(t / "out")) {
    const std::string n = e.path().filename().string();
    run_folders += n.rfind(".cli.run-", 0) == 0;
    EXPECT_TRUE(n.find(".link-") == std::string::npos && n.find(".set-") == std::string::npos) << e.path();
  }
  EXPECT_EQ(run_folders, 1);
}

TEST(Cli, ForwardFlightFigureWithoutItsMemberExitsFive) {
  test::TempDir t;
  test::write_text(t / "hover.json", test::fixture_results().dump());
  const std::string spec = t / "tip.spec";
  test::write_text(spec, "FIGURE  TIPRESP\nRESULTS, hover.json, hover\nENDDATA\n");
  const auto r = test::run_imra("plot " + test::quoted(spec) + " -o " + test::quoted(t / "figs"));
  EXPECT_EQ(r.code, 5) << r.err;
  const std::string png = (fs::path(t / "figs") / "tip.png").string();
  EXPECT_NE(r.err.find("imra: figure " + png + " (FIGURE TIPRESP at " + spec + ":1:1): " + (t / "hover.json") +
                       ": no 'response' member"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("no image written"), std::string::npos) << r.err;
  EXPECT_TRUE(folder_empty_or_absent(t / "figs"));
}

TEST(Cli, PlotDrawsTheExampleForwardFlightFigures) {
  test::TempDir t;
  const std::string ex = std::string(IMRA_SOURCE_DIR) + "/doc/examples/";
  const auto r =
      test::run_imra("plot " + test::quoted(ex + "tip_response.spec") + " " + test::quoted(ex + "damping.spec") + " " +
                     test::quoted(ex + "root_locus.spec") + " -o " + test::quoted(t.path().string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::read_png(t / "fig_tipresp.png").get("figure-kind"), "TIPRESP");
  const test::Png d = test::read_png(t / "fig_damping.png");
  EXPECT_EQ(d.get("figure-kind"), "DAMPING");
  EXPECT_EQ(d.get("deck-3"), "decks/sweep_ply_p30.deck");
  EXPECT_NE(d.get("not-drawn").find("trim failed"), std::string::npos);
  EXPECT_EQ(test::read_png(t / "fig_rootloc.png").get("figure-kind"), "ROOTLOC");
  EXPECT_NE(r.out.find("not drawn (not converged)"), std::string::npos) << r.out;
}

TEST(Cli, PlotUsage) {
  EXPECT_EQ(test::run_imra("plot").code, 2);
  EXPECT_EQ(test::run_imra("plot --bogus x.spec").code, 2);
  const auto h = test::run_imra("--help");
  EXPECT_NE(h.out.find("imra plot SPEC"), std::string::npos);
  EXPECT_NE(h.out.find("5 a figure could not be made"), std::string::npos);
}

}  // namespace
}  // namespace imra::figures
