#include "report/run_case.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/results_json.hpp"

namespace imra::report {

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
                        "8. FAN PLOT"})
    EXPECT_NE(listing.find(s), std::string::npos) << s;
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

}  // namespace imra::report
