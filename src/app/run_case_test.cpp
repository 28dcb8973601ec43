#include "app/run_case.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/results_json.hpp"
#include "testing/file_text.hpp"
#include "testing/unique_temp_dir.hpp"

namespace imra::app {

using report::kResultsSchema;
using report::results_json;
using report::write_file_atomically;

namespace {
namespace fs = std::filesystem;
std::string slurp(const fs::path& p) { return imra::testing::file_text(p); }
const std::string kBaseline = std::string(IMRA_SOURCE_DIR) + "/decks/baseline.deck";
// The rotor and blade of the small decks (the baseline blade, nondimensional).
const char* const kSmallBlade =
    "UNITS, NONDIM\nROTOR, 4, 1.0, 1.0, 0.0, 0.0, 5.305168906\n"
    "BLSTA, 0.0, 1.0, 0.009963734922, 0.02990433356, 0.002292111211, , 0.0, 0.025\n+, 0.0, 0.0, 0.055, 0.0\n"
    "BLSTA, 1.0, 1.0, 0.009963734922, 0.02990433356, 0.002292111211, , 0.0, 0.025\n+, 0.0, 0.0, 0.055, 0.0\n";
}  // namespace

// The same deck gives the same bytes: every file of the output set, with a small deck
// (modes, fan plot, a forward-flight point with its Floquet exponents and tip CSV).
TEST(RunCase, Reproducible) {
  const imra::testing::UniqueTempDir tmp("imra_run_case_repro");
  const fs::path d = tmp.path();
  std::ofstream(d / "small.deck")
      << kSmallBlade <<
         "FLIGHT, 0.2\nMESH, 4\nMODES, 1, 1, 0\nFANPLOT, 0.0, 1.2, 3\nSTRUCT, EXPLICIT, ANALYTIC\n"
         "TRIM, PRESCR, , NONE\nCONTROL, 8.0\nPERIOD, QL, 2, 16\nFLOQUET\nENDDATA\n";
  std::ostringstream out, err;
  ASSERT_EQ(run_deck((d / "small.deck").string(), (d / "a").string(), false, out, err), kExitOk) << err.str();
  ASSERT_EQ(run_deck((d / "small.deck").string(), (d / "b").string(), false, out, err), kExitOk) << err.str();
  std::set<std::string> files;  // the run's set, through the link that selects it (report/output_set.hpp)
  for (const auto& e : fs::directory_iterator(d / "a" / "small.set")) files.insert(e.path().filename().string());
  EXPECT_EQ(files, (std::set<std::string>{"small.json", "small.out", "small_tip.csv"}));
  for (const auto& f : files) EXPECT_EQ(slurp(d / "a" / f), slurp(d / "b" / f)) << f;
}

// The baseline deck's listing and results have every section of the main job.
TEST(RunCase, BaselineListingAndResults) {
  const imra::testing::UniqueTempDir tmp("imra_run_case_baseline");
  const fs::path d = tmp.path();
  std::ostringstream out, err;
  ASSERT_EQ(run_deck(kBaseline, (d / "a").string(), false, out, err), kExitOk) << err.str();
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
  EXPECT_TRUE(fs::exists(d / "a" / "baseline_tip.csv"));
}

// A sweep whose first point cannot trim (hover, zero pitch: the inflow equation
// is 0/0) marks that point, still runs the others, writes everything, and exits 3.
TEST(RunCase, SweepMarksFailedPointsAndRunsTheOthers) {
  const imra::testing::UniqueTempDir tmp("imra_sweep_failure_test");
  const fs::path d = tmp.path();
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

// An AIRFOIL FILE named inside an INCLUDEd file in a subfolder is found beside that
// file whatever the working folder (a decoy table of the same name in the working
// folder is not used): the same deck run from two folders gives the same bytes.
TEST(RunCase, FilesNamedInAnIncludeAreRelativeToIt) {
  const imra::testing::UniqueTempDir tmp("imra_include_paths");
  const fs::path d = tmp.path();
  fs::create_directories(d / "blade");
  fs::create_directories(d / "elsewhere");
  fs::copy_file(std::string(IMRA_SOURCE_DIR) + "/decks/airfoils/synthetic0012.c81", d / "blade" / "naca.c81");
  std::ofstream(d / "elsewhere" / "naca.c81") << "not a C81 table\n";
  std::ofstream(d / "blade" / "aero.inc") << "AIRFOIL, naca.c81, 0.6\n";
  std::ofstream(d / "ff.deck")
      << kSmallBlade <<
         "FLIGHT, 0.2\nMESH, 4\nMODES, 1, 1, 0\nSTRUCT, EXPLICIT, ANALYTIC\nTRIM, PRESCR, , NONE\nCONTROL, 8.0\n"
         "INCLUDE 'blade/aero.inc'\nPERIOD, QL, 2, 16\nENDDATA\n";
  const fs::path here = fs::current_path();
  std::vector<std::string> json;
  for (const fs::path& cwd : {d, d / "elsewhere"}) {
    fs::current_path(cwd);
    std::ostringstream out, err;
    const int rc = run_deck((d / "ff.deck").string(), (d / ("out_" + cwd.filename().string())).string(), false, out, err);
    fs::current_path(here);
    ASSERT_EQ(rc, kExitOk) << err.str();
    json.push_back(slurp(d / ("out_" + cwd.filename().string()) / "ff.json"));
    const std::string listing = slurp(d / ("out_" + cwd.filename().string()) / "ff.out");
    EXPECT_NE(listing.find("airfoil: C81 table " + (d / "blade" / "naca.c81").string()), std::string::npos);
  }
  EXPECT_EQ(json[0], json[1]);
  const auto j = nlohmann::json::parse(json[0]);
  EXPECT_EQ(j["airfoil_table"]["path"], (d / "blade" / "naca.c81").string());
  EXPECT_EQ(j["airfoil_table"]["sha256"].get<std::string>().size(), 64u);
}

// A run tells each stage on the progress stream as it starts; without one it is silent.
TEST(RunCase, ProgressLinePerStage) {
  const imra::testing::UniqueTempDir tmp("imra_progress");
  std::ofstream(tmp / "p.deck") << "UNITS, NONDIM\nROTOR, 4, 1.0, 1.0, 0.0, 0.0\n"
                                   "BLSTA, 0.0, 1.0, 0.01, 0.03, 0.0023, , 0.0, 0.025\n"
                                   "BLSTA, 1.0, 1.0, 0.01, 0.03, 0.0023, , 0.0, 0.025\n"
                                   "MESH, 4\nMODES, 1, 1, 1\nFANPLOT, 0.0, 1.0, 2\nENDDATA\n";
  std::ostringstream out, err, progress;
  ASSERT_EQ(run_deck((tmp / "p.deck").string(), (tmp / "out").string(), false, out, err, {}, &progress), kExitOk)
      << err.str();
  EXPECT_NE(progress.str().find("p.deck: rotating modes: 4 elements\n"), std::string::npos) << progress.str();
  EXPECT_NE(progress.str().find("p.deck: fan plot: 3 rotor speeds\n"), std::string::npos) << progress.str();
  EXPECT_EQ(err.str(), "");
}

TEST(RunCase, CheckOnlyWritesNothing) {
  const imra::testing::UniqueTempDir tmp("imra_check_only_test");
  const fs::path d = tmp.path();
  std::ostringstream out, err;
  EXPECT_EQ(run_deck(kBaseline, (d / "out").string(), true, out, err), kExitOk);
  EXPECT_FALSE(fs::exists(d / "out"));
  EXPECT_NE(out.str().find("deck is valid"), std::string::npos);
}

TEST(AtomicFile, FailureLeavesNothing) {
  const imra::testing::UniqueTempDir tmp("imra_atomic_test");
  const fs::path d = tmp.path();
  EXPECT_THROW(write_file_atomically((d / "missing_dir" / "x.json").string(), "{}"), std::runtime_error);
  write_file_atomically((d / "x.json").string(), "one");
  write_file_atomically((d / "x.json").string(), "two");
  EXPECT_EQ(slurp(d / "x.json"), "two");
  int files = 0;
  for (auto& e : fs::directory_iterator(d)) (void)e, ++files;
  EXPECT_EQ(files, 1);  // no temporaries left
}

}  // namespace imra::app

namespace imra::app {

// Threads inside a case give the same bytes (doc/parallel.md): a two-point sweep (hover on
// the eigenvalue route, mu = 0.2 on the Floquet route, harmonic-balance trim, QL, Floquet)
// run on 1 and on 2 threads; every file of the output set compared byte for byte, so
// every number in the listing, the results and the CSVs.
TEST(RunCase, ThreadCountDoesNotChangeTheResults) {
  const imra::testing::UniqueTempDir tmp("imra_run_case_threads");
  const fs::path d = tmp.path();
  std::ofstream(d / "threads.deck")
      << kSmallBlade <<
         "AERO, 6.283185, 0.01, 0.0\nFLIGHT, 0.0, 0.005\nMESH, 4\nMODES, 1, 1, 1\nSTRUCT, EXPLICIT, ANALYTIC\n"
         "TRIM, PRESCR, , UNIFORM\nCONTROL, 8.0\nPERIOD, QL, 2, 16\nFLOQUET\n"
         "SWEEP, MU, 0.0, 0.2, 0.2\nTHREADS, 1\nENDDATA\n";
  const char* saved = std::getenv("IMRA_THREADS");
  const std::string keep = saved ? saved : "";
  std::ostringstream out, err;
  std::set<std::string> files;
  for (const char* n : {"1", "2"}) {
    ::setenv("IMRA_THREADS", n, 1);  // wins over the card's 1
    std::ostringstream progress;
    ASSERT_EQ(run_deck((d / "threads.deck").string(), (d / n).string(), false, out, err, {}, &progress), kExitOk)
        << err.str();
    EXPECT_NE(progress.str().find(std::string(n) + " thread(s) inside the case (IMRA_THREADS)"), std::string::npos)
        << progress.str();
  }
  if (saved) ::setenv("IMRA_THREADS", keep.c_str(), 1);
  else ::unsetenv("IMRA_THREADS");
  for (const auto& e : fs::directory_iterator(d / "1")) files.insert(e.path().filename().string());
  EXPECT_TRUE(files.count("threads.json") && files.count("threads.out")) << files.size();
  for (const auto& f : files) EXPECT_EQ(slurp(d / "1" / f), slurp(d / "2" / f)) << f;
  const std::string listing = slurp(d / "1" / "threads.out");
  EXPECT_NE(listing.find("eigenvalues of the constant A"), std::string::npos);
  EXPECT_NE(listing.find("Magnus steps, all step doublings; not axisymmetric"), std::string::npos);
}

}  // namespace imra::app
