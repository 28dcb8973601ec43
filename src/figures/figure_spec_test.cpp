// Figure specification files: reading, diagnostics with file:line:col, the PNG
// written (text chunks, determinism, nothing left behind on failure).
#include "figures/figure_spec.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "figures/test_support.hpp"

namespace imra::figures {
namespace {

namespace fs = std::filesystem;

std::string diagnostics_text(const deck::Diagnostics& d) {
  std::ostringstream o;
  d.print(o);
  return o.str();
}

// A folder with the fixture results and a spec that draws them.
struct SpecFolder {
  test::TempDir dir;
  std::string spec(const std::string& name, const std::string& body) const {
    const std::string p = dir / name;
    test::write_text(p, body);
    return p;
  }
  SpecFolder() { test::write_text(dir / "fixture.json", test::fixture_results().dump(2)); }
};

TEST(FigureSpec, FanSpecBuildsTheFigureWithProvenance) {
  SpecFolder f;
  const std::string spec = f.spec("fan.spec", "FIGURE, FAN, , 800, 600\nRESULTS, fixture.json\nENDDATA\n");
  deck::Diagnostics diag;
  const auto job = read_plot_spec(spec, {}, diag);
  ASSERT_TRUE(job) << diagnostics_text(diag);
  EXPECT_EQ(job->file, "fan.png");  // the spec's stem
  EXPECT_EQ(job->kind, Kind::Fan);
  EXPECT_EQ(job->figure.width_px, 800);
  EXPECT_EQ(job->figure.height_px, 600);
  std::map<std::string, std::string> meta(job->metadata.text.begin(), job->metadata.text.end());
  EXPECT_EQ(meta["deck"], "decks/fixture.deck");
  EXPECT_EQ(meta["deck-sha256"], std::string(64, 'a'));
  EXPECT_EQ(meta["imra-version"], "9.9.9-test");
  EXPECT_EQ(meta["figure-kind"], "FAN");
  EXPECT_EQ(meta["figure-spec"], spec);
  EXPECT_EQ(meta["figure-spec-sha256"].size(), 64u);
}

TEST(FigureSpec, LabelsLimitsAndFileFromTheCards) {
  SpecFolder f;
  const std::string spec = f.spec("m.spec",
                                  "FIGURE, MODES, shapes.png, , , ALL\n"
                                  "RESULTS, fixture.json\n"
                                  "XLABEL, Span station '$r$'\n"
                                  "YLABEL, 'Lag $v$'\n"
                                  "AXES    0.2     0.9\n"
                                  "ENDDATA\n");
  deck::Diagnostics diag;
  const auto job = read_plot_spec(spec, {}, diag);
  ASSERT_TRUE(job) << diagnostics_text(diag);
  EXPECT_EQ(job->file, "shapes.png");
  EXPECT_EQ(job->figure.panels[2].xlabel, "Span station '$r$'");  // only surrounding quotes are removed
  EXPECT_EQ(job->figure.panels[0].ylabel, "Lag $v$");
  EXPECT_EQ(*job->figure.panels[1].xlim, std::make_pair(0.2, 0.9));
  // SELECT ALL: FLAP2 (not in the basis) is drawn and named in the flap panel.
  int named = 0;
  for (const auto& s : job->figure.panels[1].series) named += s.label.rfind("2nd flap", 0) == 0;
  EXPECT_EQ(named, 1);
}

TEST(FigureSpec, MissingResultsFileReportedAtTheCard) {
  SpecFolder f;
  const std::string spec = f.spec("fan.spec", "FIGURE  FAN\nRESULTS, nowhere/missing.json\nENDDATA\n");
  deck::Diagnostics diag;
  EXPECT_FALSE(read_plot_spec(spec, {}, diag));
  const std::string text = diagnostics_text(diag);
  EXPECT_NE(text.find(spec + ":2:10: error: RESULTS field 2 (FILE): cannot read results file 'nowhere/missing.json'"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("no such file"), std::string::npos) << text;
}

TEST(FigureSpec, ResultsDirReplacesTheFolder) {
  SpecFolder f;
  const std::string spec = f.spec("fan.spec", "FIGURE  FAN\nRESULTS, ../out/fixture.json\nENDDATA\n");
  deck::Diagnostics diag;
  EXPECT_FALSE(read_plot_spec(spec, {}, diag));  // ../out does not exist
  deck::Diagnostics diag2;
  EXPECT_TRUE(read_plot_spec(spec, {".", f.dir.path().string()}, diag2)) << diagnostics_text(diag2);
}

TEST(FigureSpec, CardErrorsAreReportedWithPositions) {
  SpecFolder f;
  // Unknown kind, a deck card, a missing required card for the kind, a bad file name.
  const std::string spec = f.spec("bad.spec",
                                  "FIGURE  BODE\n"
                                  "ROTOR   4       1.0     1.0\n"
                                  "ENDDATA\n");
  deck::Diagnostics diag;
  EXPECT_FALSE(read_plot_spec(spec, {}, diag));
  const std::string text = diagnostics_text(diag);
  EXPECT_NE(
      text.find(spec + ":1:9: error: FIGURE field 2 (KIND): 'BODE' is not one of FAN, MODES, VALID, STRESS, SECTION, "
                       "TIPRESP, DAMPING, ROOTLOC"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find(spec + ":2:1: error: card ROTOR belongs in an analysis deck"), std::string::npos) << text;

  const std::string spec2 = f.spec("bad2.spec", "FIGURE, VALID, sub/x.png\nENDDATA\n");
  deck::Diagnostics diag2;
  EXPECT_FALSE(read_plot_spec(spec2, {}, diag2));
  const std::string text2 = diagnostics_text(diag2);
  EXPECT_NE(text2.find(spec2 + ":1:9: error: FIGURE field 2 (KIND) = VALID needs a RESULTS card"), std::string::npos)
      << text2;
  EXPECT_NE(text2.find("FIGURE field 2 (KIND) = VALID needs a VALCASE card"), std::string::npos) << text2;
  EXPECT_NE(text2.find(spec2 + ":1:16: error: FIGURE field 3 (FILE) = 'sub/x.png' must be a plain file name"),
            std::string::npos)
      << text2;

  const std::string spec3 = f.spec("bad3.spec", "RESULTS, fixture.json\nENDDATA\n");
  deck::Diagnostics diag3;
  EXPECT_FALSE(read_plot_spec(spec3, {}, diag3));
  EXPECT_NE(diagnostics_text(diag3).find("missing required card FIGURE"), std::string::npos);
}

TEST(FigureSpec, BoxAndShearTableSpecs) {
  SpecFolder f;
  const std::string box =
      f.spec("box.spec", "FIGURE  SECTION\nBOXSEC  120.0   30.0    2.0     3.0     -20.0\nENDDATA\n");
  deck::Diagnostics diag;
  const auto job = read_plot_spec(box, {}, diag);
  ASSERT_TRUE(job) << diagnostics_text(diag);
  std::map<std::string, std::string> meta(job->metadata.text.begin(), job->metadata.text.end());
  EXPECT_EQ(meta["deck"], box);  // no results file: the spec is the input
  EXPECT_EQ(meta["figure-kind"], "SECTION");
  int lam = 0;
  for (const auto& t : job->figure.panels[0].texts) lam += t.text == "\\Lambda = -20\\deg";
  EXPECT_EQ(lam, 2);

  const std::string thick = f.spec("thick.spec", "FIGURE  SECTION\nBOXSEC  120.0   30.0    16.0    3.0\nENDDATA\n");
  deck::Diagnostics diag2;
  EXPECT_FALSE(read_plot_spec(thick, {}, diag2));
  EXPECT_NE(diagnostics_text(diag2).find(thick + ":2:25: error: BOXSEC field 4 (T1) = 16.0 is too thick"),
            std::string::npos)
      << diagnostics_text(diag2);

  const std::string table = std::string(IMRA_SOURCE_DIR) + "/decks/shear_law_table.dat";
  const std::string shear = f.spec("shear.spec", "FIGURE  STRESS\nSHEAR, " + table + ", 1.25E-6, 0.01\nENDDATA\n");
  deck::Diagnostics diag3;
  const auto sj = read_plot_spec(shear, {}, diag3);
  ASSERT_TRUE(sj) << diagnostics_text(diag3);
  std::map<std::string, std::string> sm(sj->metadata.text.begin(), sj->metadata.text.end());
  EXPECT_EQ(sm["data-sha256"].size(), 64u);
  EXPECT_EQ(sj->figure.panels[0].series.size(), 2u);

  const std::string noshear = f.spec("noshear.spec", "FIGURE  STRESS\nSHEAR, absent.dat\nENDDATA\n");
  deck::Diagnostics diag4;
  EXPECT_FALSE(read_plot_spec(noshear, {}, diag4));
  EXPECT_NE(diagnostics_text(diag4).find(noshear +
                                         ":2:8: error: SHEAR field 2 (FILE): cannot read SHEARTB table 'absent.dat'"),
            std::string::npos)
      << diagnostics_text(diag4);
}

TEST(FigureSpec, WrittenPngCarriesTheTextChunksAndIsDeterministic) {
  SpecFolder f;
  const std::string spec = f.spec("fan.spec", "FIGURE, FAN, , 600, 400\nRESULTS, fixture.json\nENDDATA\n");
  std::ostringstream out, err;
  ASSERT_EQ(plot_spec(spec, {f.dir / "a", ""}, out, err), FigureOutcome::Written) << err.str();
  ASSERT_EQ(plot_spec(spec, {f.dir / "b", ""}, out, err), FigureOutcome::Written) << err.str();
  const std::string a = f.dir / "a/fan.png", b = f.dir / "b/fan.png";
  EXPECT_EQ(test::slurp(a), test::slurp(b));
  const test::Png png = test::read_png(a);
  EXPECT_EQ(png.width, 600);
  EXPECT_EQ(png.height, 400);
  EXPECT_EQ(png.get("deck"), "decks/fixture.deck");
  EXPECT_EQ(png.get("deck-sha256"), std::string(64, 'a'));
  EXPECT_EQ(png.get("imra-version"), "9.9.9-test");
  EXPECT_EQ(png.get("figure-kind"), "FAN");
  EXPECT_EQ(png.get("Title"), "Fan diagram: Fixture blade");
  EXPECT_NE(out.str().find("wrote " + a), std::string::npos);
}

TEST(FigureSpec, DataThatCannotBeDrawnFailsNamingTheFigure) {
  SpecFolder f;
  nlohmann::json j = test::fixture_results();
  j.erase("fan_plot");
  test::write_text(f.dir / "nofan.json", j.dump());
  const std::string spec = f.spec("fan.spec", "FIGURE  FAN\nRESULTS, nofan.json\nENDDATA\n");
  std::ostringstream out, err;
  EXPECT_EQ(plot_spec(spec, {f.dir / "out", ""}, out, err), FigureOutcome::FigureFailed);
  EXPECT_NE(err.str().find("imra: figure " + (fs::path(f.dir / "out") / "fan.png").string() + " (FIGURE FAN at " +
                           spec + ":1:1): "),
            std::string::npos)
      << err.str();
  EXPECT_NE(err.str().find("no 'fan_plot'"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(f.dir / "out/fan.png"));
}

TEST(FigureSpec, NotAResultsFile) {
  SpecFolder f;
  test::write_text(f.dir / "junk.json", "{\"schema\": \"something-else\"}");
  test::write_text(f.dir / "broken.json", "{\"schema\": ");
  const std::string s1 = f.spec("a.spec", "FIGURE  FAN\nRESULTS, junk.json\nENDDATA\n");
  const std::string s2 = f.spec("b.spec", "FIGURE  FAN\nRESULTS, broken.json\nENDDATA\n");
  deck::Diagnostics d1, d2;
  EXPECT_FALSE(read_plot_spec(s1, {}, d1));
  EXPECT_NE(diagnostics_text(d1).find("is not an IMRA results file (schema imra-results/1)"), std::string::npos);
  EXPECT_FALSE(read_plot_spec(s2, {}, d2));
  EXPECT_NE(diagnostics_text(d2).find("is not valid JSON"), std::string::npos);
}

TEST(FigureSpec, TipResponseOverlaysLabelledResults) {
  SpecFolder f;
  fs::copy_file(test::testdata("tip_semi_implicit.json"), f.dir / "semi.json");
  fs::copy_file(test::testdata("tip_fully_implicit.json"), f.dir / "fully.json");
  const std::string spec = f.spec("tip.spec",
                                  "FIGURE  TIPRESP\n"
                                  "RESULTS, semi.json, semi-implicit\n"
                                  "RESULTS, fully.json, 'fully implicit $C$'\n"
                                  "ENDDATA\n");
  deck::Diagnostics diag;
  const auto job = read_plot_spec(spec, {}, diag);
  ASSERT_TRUE(job) << diagnostics_text(diag);
  EXPECT_EQ(diag.warning_count(), 0u) << diagnostics_text(diag);
  EXPECT_EQ(job->kind, Kind::TipResponse);
  const plot::Axes& top = job->figure.panels.at(0);
  ASSERT_EQ(top.series.size(), 2u);
  EXPECT_EQ(top.series[0].label, "semi-implicit");
  EXPECT_EQ(top.series[1].label, "fully implicit $C$");
  std::map<std::string, std::string> meta(job->metadata.text.begin(), job->metadata.text.end());
  EXPECT_EQ(meta["figure-kind"], "TIPRESP");
  EXPECT_EQ(meta["deck"], "decks/tip_semi_implicit.deck");
  EXPECT_EQ(meta["deck-2"], "decks/tip_fully_implicit.deck");
  EXPECT_EQ(meta["deck-2-sha256"].size(), 64u);
}

TEST(FigureSpec, DampingSpecWithModeAndNotDrawnPoints) {
  SpecFolder f;
  const std::string spec = f.spec("damp.spec",
                                  "FIGURE, DAMPING, , , , , flap1\n"
                                  "RESULTS, " +
                                      test::testdata("sweep_ply_0.json") +
                                      ", zero\n"
                                      "RESULTS, " +
                                      test::testdata("sweep_ply_p30.json") +
                                      ", plus\n"
                                      "ENDDATA\n");
  deck::Diagnostics diag;
  const auto job = read_plot_spec(spec, {}, diag);
  ASSERT_TRUE(job) << diagnostics_text(diag);
  EXPECT_EQ(job->figure.title, "Damping of the 1st flap mode");
  EXPECT_EQ(job->notes, (std::vector<std::string>{"plus, \\mu = 0.4 (trim failed)"}));
  std::map<std::string, std::string> meta(job->metadata.text.begin(), job->metadata.text.end());
  EXPECT_EQ(meta["not-drawn"], "plus, \\mu = 0.4 (trim failed)");
  std::ostringstream out, err;
  ASSERT_EQ(plot_spec(spec, {f.dir / "out", ""}, out, err), FigureOutcome::Written) << err.str();
  EXPECT_NE(out.str().find("not drawn (not converged): plus, \\mu = 0.4 (trim failed)"), std::string::npos)
      << out.str();
  EXPECT_EQ(test::read_png(f.dir / "out/damp.png").get("not-drawn"), "plus, \\mu = 0.4 (trim failed)");
}

// REFPTS: published points (a reference table's rows at given abscissae) over a DAMPING figure,
// unconnected, with their own legend entry; bad rows, half pairs and other kinds are reported.
TEST(FigureSpec, DampingReferencePoints) {
  SpecFolder f;
  test::write_text(f.dir / "ref.csv",
                   "# title: Published exponents\n# kind: published\n# source: a test\nid,value,note\n"
                   "A,-0.0125,first\nB,-0.0100,second\n");
  const std::string spec = f.spec("damp.spec",
                                  "FIGURE, DAMPING, , , , , LAG1\n"
                                  "RESULTS, " + test::testdata("sweep_ply_0.json") + ", zero\n"
                                  "REFPTS, ref.csv, paper, 0.1, A, 0.3, B\n"
                                  "REFPTS, ref.csv, , 0.2, B\n"
                                  "ENDDATA\n");
  deck::Diagnostics diag;
  const auto job = read_plot_spec(spec, {}, diag);
  ASSERT_TRUE(job) << diagnostics_text(diag);
  const auto& series = job->figure.panels.at(0).series;
  ASSERT_GE(series.size(), 3u);
  const plot::Series& a = series[series.size() - 2];
  const plot::Series& b = series.back();
  EXPECT_EQ(a.label, "paper");
  EXPECT_EQ(a.x, (std::vector<double>{0.1, 0.3}));
  EXPECT_EQ(a.y, (std::vector<double>{-0.0125, -0.0100}));
  EXPECT_EQ(a.line, plot::LineStyle::None);
  EXPECT_NE(a.marker, plot::Marker::None);
  EXPECT_NE(a.marker, b.marker);
  EXPECT_EQ(b.label, "reference: Published exponents");
  EXPECT_EQ(b.y, (std::vector<double>{-0.0100}));
  std::ostringstream out, err;
  ASSERT_EQ(plot_spec(spec, {f.dir / "out", ""}, out, err), FigureOutcome::Written) << err.str();

  const std::string bad = f.spec("bad.spec",
                                 "FIGURE, DAMPING, , , , , LAG1\n"
                                 "RESULTS, " + test::testdata("sweep_ply_0.json") + "\n"
                                 "REFPTS, ref.csv, , 0.1, C\n"
                                 "REFPTS, ref.csv, , 0.1, A, 0.2\n"
                                 "REFPTS, ref.txt, , 0.1, A\n"
                                 "ENDDATA\n");
  deck::Diagnostics d2;
  EXPECT_FALSE(read_plot_spec(bad, {}, d2));
  const std::string t = diagnostics_text(d2);
  EXPECT_NE(t.find(bad + ":3:"), std::string::npos) << t;
  EXPECT_NE(t.find("REFPTS field 5 (ID1) = 'C' is not a row of"), std::string::npos) << t;
  EXPECT_NE(t.find("REFPTS field 7 (ID2) is missing: point 2 needs both X2 and ID2"), std::string::npos) << t;
  EXPECT_NE(t.find("REFPTS field 2 (TABLE) = 'ref.txt' must name a reference table (.csv)"), std::string::npos) << t;

  const std::string fan = f.spec("fan.spec", "FIGURE  FAN\nRESULTS, fixture.json\nREFPTS, ref.csv, , 0.1, A\nENDDATA\n");
  deck::Diagnostics d3;
  EXPECT_TRUE(read_plot_spec(fan, {}, d3)) << diagnostics_text(d3);
  EXPECT_NE(diagnostics_text(d3).find("warning: REFPTS is not used by a FAN figure"), std::string::npos)
      << diagnostics_text(d3);
}

// STALL: the dynamic-stall loop of a pitching airfoil from a C81 table (no results file): two
// panels (normal force, moment), each with the static curve and the closed loop of one cycle,
// the lift overshooting the static maximum; an unreadable table is an error at its field.
TEST(FigureSpec, DynamicStallLoop) {
  SpecFolder f;
  const std::string table = std::string(IMRA_SOURCE_DIR) + "/decks/airfoils/synthetic0012.c81";
  const std::string spec = f.spec("stall.spec", "FIGURE, STALL\nSTALLPT, " + table + ", 0.3, 10.0, 10.0, 0.1\nENDDATA\n");
  deck::Diagnostics diag;
  const auto job = read_plot_spec(spec, {}, diag);
  ASSERT_TRUE(job) << diagnostics_text(diag);
  ASSERT_EQ(job->figure.panels.size(), 2u);
  const auto& cn = job->figure.panels[0].series;
  ASSERT_EQ(cn.size(), 2u);
  const plot::Series& stat = cn[0];
  const plot::Series& loop = cn[1];
  EXPECT_EQ(loop.x.front(), loop.x.back());
  EXPECT_EQ(loop.y.front(), loop.y.back());
  EXPECT_NEAR(*std::min_element(loop.x.begin(), loop.x.end()), 0.0, 0.01);
  EXPECT_NEAR(*std::max_element(loop.x.begin(), loop.x.end()), 20.0, 0.01);
  EXPECT_GT(*std::max_element(loop.y.begin(), loop.y.end()), 1.2 * *std::max_element(stat.y.begin(), stat.y.end()));
  std::map<std::string, std::string> meta(job->metadata.text.begin(), job->metadata.text.end());
  EXPECT_EQ(meta["figure-kind"], "STALL");
  EXPECT_EQ(meta["data-sha256"].size(), 64u);

  const std::string bad = f.spec("bad.spec", "FIGURE, STALL\nSTALLPT, nowhere.c81\nENDDATA\n");
  deck::Diagnostics d2;
  EXPECT_FALSE(read_plot_spec(bad, {}, d2));
  EXPECT_NE(diagnostics_text(d2).find(bad + ":2:10: error: STALLPT field 2 (TABLE): cannot read C81 table 'nowhere.c81'"),
            std::string::npos)
      << diagnostics_text(d2);
  const std::string none = f.spec("none.spec", "FIGURE, STALL\nENDDATA\n");
  deck::Diagnostics d3;
  EXPECT_FALSE(read_plot_spec(none, {}, d3));
  EXPECT_NE(diagnostics_text(d3).find("FIGURE field 2 (KIND) = STALL needs a STALLPT card"), std::string::npos) << diagnostics_text(d3);
}

TEST(FigureSpec, ForwardFlightCardErrors) {
  SpecFolder f;
  const std::string r0 = test::testdata("sweep_ply_0.json");
  // ROOTLOC takes one results file; a MODE that is no mode label; LABEL unused by a FAN figure.
  const std::string spec =
      f.spec("bad.spec", "FIGURE, ROOTLOC, , , , , TWIST1\nRESULTS, " + r0 + "\nRESULTS, " + r0 + "\nENDDATA\n");
  deck::Diagnostics diag;
  EXPECT_FALSE(read_plot_spec(spec, {}, diag));
  const std::string text = diagnostics_text(diag);
  EXPECT_NE(text.find(spec + ":3:1: error: a ROOTLOC figure takes one RESULTS card (the first is at " + spec + ":2:1)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(spec + ":1:26: error: FIGURE field 7 (MODE) = 'TWIST1' is not a mode label"), std::string::npos)
      << text;

  const std::string spec2 = f.spec("warn.spec", "FIGURE, TIPRESP, , , , ALL, LAG1\nRESULTS, " +
                                                    test::testdata("tip_semi_implicit.json") + "\nENDDATA\n");
  deck::Diagnostics diag2;
  EXPECT_TRUE(read_plot_spec(spec2, {}, diag2)) << diagnostics_text(diag2);
  const std::string text2 = diagnostics_text(diag2);
  EXPECT_NE(text2.find("warning: FIGURE field 6 (SELECT) is not used by a TIPRESP figure"), std::string::npos) << text2;
  EXPECT_NE(text2.find("warning: FIGURE field 7 (MODE) is not used by a TIPRESP figure"), std::string::npos) << text2;

  const std::string spec3 = f.spec("fanlab.spec", "FIGURE  FAN\nRESULTS, fixture.json, mine\nENDDATA\n");
  deck::Diagnostics diag3;
  EXPECT_TRUE(read_plot_spec(spec3, {}, diag3)) << diagnostics_text(diag3);
  EXPECT_NE(diagnostics_text(diag3).find("warning: RESULTS field 3 (LABEL) is not used by a FAN figure"),
            std::string::npos)
      << diagnostics_text(diag3);
}

TEST(FigureSpec, MissingForwardFlightMembersFailNamingMemberAndFile) {
  SpecFolder f;  // fixture.json: a hover run, no "response" and no "sweep"
  const std::string tip = f.spec("tip.spec", "FIGURE  TIPRESP\nRESULTS, fixture.json\nENDDATA\n");
  const std::string damp = f.spec("damp.spec", "FIGURE  DAMPING\nRESULTS, fixture.json\nENDDATA\n");
  const std::string file = (f.dir.path() / "fixture.json").lexically_normal().string();
  std::ostringstream out, err;
  EXPECT_EQ(plot_spec(tip, {f.dir / "out", ""}, out, err), FigureOutcome::FigureFailed);
  EXPECT_NE(err.str().find("(FIGURE TIPRESP at " + tip + ":1:1): " + file + ": no 'response' member"),
            std::string::npos)
      << err.str();
  EXPECT_EQ(plot_spec(damp, {f.dir / "out", ""}, out, err), FigureOutcome::FigureFailed);
  EXPECT_NE(err.str().find("(FIGURE DAMPING at " + damp + ":1:1): " + file + ": no 'sweep' member"), std::string::npos)
      << err.str();
  EXPECT_FALSE(fs::exists(f.dir / "out/tip.png"));
  EXPECT_FALSE(fs::exists(f.dir / "out/damp.png"));
}

// The example specifications of doc/figures.md read the committed fixtures and
// render without errors or warnings.
TEST(FigureSpec, ExampleSpecsRender) {
  test::TempDir out;
  int n = 0;
  for (const auto& e : fs::directory_iterator(std::string(IMRA_SOURCE_DIR) + "/doc/examples")) {
    if (e.path().extension() != ".spec") continue;
    ++n;
    deck::Diagnostics diag;
    const auto job = read_plot_spec(e.path().string(), {out.path().string(), ""}, diag);
    ASSERT_TRUE(job) << e.path() << ": " << diagnostics_text(diag);
    EXPECT_EQ(diag.warning_count(), 0u) << e.path() << ": " << diagnostics_text(diag);
    std::ostringstream o, err;
    EXPECT_EQ(write_figure(*job, out.path().string(), o, err), FigureOutcome::Written) << err.str();
  }
  EXPECT_EQ(n, 3);
}

TEST(FigureSpec, CommittedSpecsAreValid) {
  // Every plots/*.spec and validation/paper/*.spec reads without errors (results files are
  // looked up in an empty folder, so only their absence may be reported).
  test::TempDir empty;
  int n = 0;
  std::vector<fs::directory_entry> specs;
  for (const char* dir : {"/plots", "/validation/paper"})
    for (const auto& e : fs::directory_iterator(std::string(IMRA_SOURCE_DIR) + dir)) specs.push_back(e);
  for (const auto& e : specs) {
    if (e.path().extension() != ".spec") continue;
    ++n;
    deck::Diagnostics diag;
    read_plot_spec(e.path().string(), {".", empty.path().string()}, diag);
    for (const auto& d : diag.all()) {
      if (d.severity != deck::Severity::Error) continue;
      EXPECT_NE(d.message.find("cannot read results file"), std::string::npos)
          << e.path() << ": " << deck::format_diagnostic(d);
    }
  }
  EXPECT_GE(n, 10);
}

}  // namespace
}  // namespace imra::figures
