#include "app/run_case.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/results_json.hpp"

namespace imra::app {

using report::kResultsSchema;
using report::results_json;
using report::write_file_atomically;

namespace {
namespace fs = std::filesystem;
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
const std::string kBaseline = std::string(IMRA_SOURCE_DIR) + "/decks/baseline.deck";
}  // namespace

// The same deck gives the same bytes.
TEST(RunCase, Reproducible) {
  const fs::path d = fs::temp_directory_path() / "imra_run_case_test";
  fs::remove_all(d);
  std::ostringstream out, err;
  ASSERT_EQ(run_deck(kBaseline, (d / "a").string(), false, out, err), kExitOk) << err.str();
  ASSERT_EQ(run_deck(kBaseline, (d / "b").string(), false, out, err), kExitOk) << err.str();
  EXPECT_EQ(slurp(d / "a" / "baseline.json"), slurp(d / "b" / "baseline.json"));
  EXPECT_EQ(slurp(d / "a" / "baseline.out"), slurp(d / "b" / "baseline.out"));
  const auto j = nlohmann::json::parse(slurp(d / "a" / "baseline.json"));
  EXPECT_EQ(j["schema"], kResultsSchema);
  EXPECT_EQ(j["modal_basis"].size(), 6u);
  EXPECT_TRUE(j["tuning"]["converged"].get<bool>());
  const std::string listing = slurp(d / "a" / "baseline.out");
  for (const char* s : {"1. DECK ECHO", "2. CARDS AS RESOLVED", "KFLAP   * ", "gamma", "C_T/sigma", "6. ROTATING COUPLED MODES",
                        "8. FAN PLOT", "10. FORWARD FLIGHT: TRIM (propulsive", "11. PERIODIC RESPONSE (quasilinearization)",
                        "12. HUB LOADS", "13. FLOQUET STABILITY"})
    EXPECT_NE(listing.find(s), std::string::npos) << s;
  // The main job: trimmed, converged, six exponents, the tip response CSV.
  EXPECT_TRUE(j["trim"]["converged"].get<bool>());
  EXPECT_TRUE(j["response"]["converged"].get<bool>());
  EXPECT_EQ(j["stability"]["exponents"].size(), 6u);
  EXPECT_EQ(j["response"]["azimuth_deg"].size(), 72u);
  EXPECT_EQ(slurp(d / "a" / "baseline_tip.csv"), slurp(d / "b" / "baseline_tip.csv"));
}

// A sweep whose first point cannot trim (hover, zero pitch: the inflow equation
// is 0/0) marks that point, still runs the others, writes everything, and exits 3.
TEST(RunCase, SweepMarksFailedPointsAndRunsTheOthers) {
  const fs::path d = fs::temp_directory_path() / "imra_sweep_failure_test";
  fs::remove_all(d);
  fs::create_directories(d);
  {
    std::ofstream f(d / "sweep.deck");
    f << "UNITS, NONDIM\nTITLE sweep with a failing point\nROTOR, 4, 1.0, 1.0, 0.0, 0.0, 5.305168906\n"
         "BLSTA, 0.0, 1.0, 0.009963734922, 0.02990433356, 0.002292111211, , 0.0, 0.025\n+, 0.0, 0.0, 0.055, 0.0\n"
         "BLSTA, 1.0, 1.0, 0.009963734922, 0.02990433356, 0.002292111211, , 0.0, 0.025\n+, 0.0, 0.0, 0.055, 0.0\n"
         "MESH, 6\nMODES, 1, 1, 1\nSTRUCT, EXPLICIT, ANALYTIC\nTRIM, PRESCR, , UNIFORM\nCONTROL, 0.0\n"
         "PERIOD, QL, 3, 24\nFLOQUET\nSWEEP, MU, 0.0, 0.2, 0.1\nENDDATA\n";
  }
  std::ostringstream out, err;
  EXPECT_EQ(run_deck((d / "sweep.deck").string(), (d / "out").string(), false, out, err), kExitSolverFailure);
  EXPECT_NE(err.str().find("mu = 0.000: trim failed"), std::string::npos) << err.str();
  const auto j = nlohmann::json::parse(slurp(d / "out" / "sweep.json"));
  ASSERT_EQ(j["sweep"]["points"].size(), 3u);
  EXPECT_EQ(j["sweep"]["points"][0]["status"], "trim failed");
  EXPECT_TRUE(j["sweep"]["points"][0]["exponents"].empty());
  for (int k : {1, 2}) {
    EXPECT_EQ(j["sweep"]["points"][k]["status"], "converged");
    EXPECT_EQ(j["sweep"]["points"][k]["exponents"].size(), 3u);
    EXPECT_TRUE(fs::exists(d / "out" / ("sweep_tip_" + std::to_string(k) + ".csv")));
  }
  EXPECT_FALSE(fs::exists(d / "out" / "sweep_tip_0.csv"));
  EXPECT_EQ(j["status"], "some sweep points failed");
}

TEST(RunCase, CheckOnlyWritesNothing) {
  const fs::path d = fs::temp_directory_path() / "imra_check_only_test";
  fs::remove_all(d);
  std::ostringstream out, err;
  EXPECT_EQ(run_deck(kBaseline, d.string(), true, out, err), kExitOk);
  EXPECT_FALSE(fs::exists(d));
  EXPECT_NE(out.str().find("deck is valid"), std::string::npos);
}

TEST(AtomicFile, FailureLeavesNothing) {
  const fs::path d = fs::temp_directory_path() / "imra_atomic_test";
  fs::remove_all(d);
  EXPECT_THROW(write_file_atomically((d / "missing_dir" / "x.json").string(), "{}"), std::runtime_error);
  fs::create_directories(d);
  write_file_atomically((d / "x.json").string(), "one");
  write_file_atomically((d / "x.json").string(), "two");
  EXPECT_EQ(slurp(d / "x.json"), "two");
  int files = 0;
  for (auto& e : fs::directory_iterator(d)) (void)e, ++files;
  EXPECT_EQ(files, 1);  // no temporaries left
}

}  // namespace imra::app
