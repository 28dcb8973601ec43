#pragma once
// Helpers of the imra_figures tests: a small results file, temporary folders,
// PNG reading (pixels and text chunks), running the imra executable.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "plot/png_reader.hpp"

namespace imra::figures::test {

namespace fs = std::filesystem;

// A results file in the imra-results/1 schema, small enough to check by hand:
// four modes (the first three in the basis), five nodes, fan plot at four speeds
// with one missing value (null).
inline nlohmann::json fixture_results() {
  using nlohmann::json;
  auto shape = [](std::vector<double> v, std::vector<double> w, std::vector<double> p) {
    return json{{"x", {0.0, 0.25, 0.5, 0.75, 1.0}}, {"v", v}, {"w", w}, {"phi", p}};
  };
  json modes = json::array();
  modes.push_back({{"index", 0},
                   {"label", "LAG1"},
                   {"kind", "lag"},
                   {"order", 1},
                   {"frequency_per_rev", 0.7},
                   {"in_basis", true},
                   {"shape", shape({0, -0.1, -0.3, -0.6, -2.0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0})}});
  modes.push_back({{"index", 1},
                   {"label", "FLAP1"},
                   {"kind", "flap"},
                   {"order", 1},
                   {"frequency_per_rev", 1.1},
                   {"in_basis", true},
                   {"shape", shape({0, 0.01, 0.02, 0.03, 0.04}, {0, 0.1, 0.3, 0.6, 1.0}, {0, 0, 0, 0, 0})}});
  modes.push_back({{"index", 2},
                   {"label", "TORS1"},
                   {"kind", "torsion"},
                   {"order", 1},
                   {"frequency_per_rev", 3.2},
                   {"in_basis", true},
                   {"shape", shape({0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0.5, 1.0, 1.5, 4.0})}});
  modes.push_back({{"index", 3},
                   {"label", "FLAP2"},
                   {"kind", "flap"},
                   {"order", 2},
                   {"frequency_per_rev", 3.4},
                   {"in_basis", false},
                   {"shape", shape({0, 0, 0, 0, 0}, {0, -0.3, -0.2, 0.4, 1.0}, {0, 0, 0, 0, 0})}});
  json curves = json::array();
  curves.push_back({{"label", "LAG1"}, {"frequency_per_rev", {0.5, 0.55, 0.6, 0.65}}});
  curves.push_back({{"label", "FLAP1"}, {"frequency_per_rev", {2.0, 2.1, 2.3, 2.5}}});
  curves.push_back({{"label", "TORS1"}, {"frequency_per_rev", {3.0, 3.1, 3.2, nullptr}}});
  curves.push_back({{"label", "FLAP2"}, {"frequency_per_rev", {3.3, 3.35, 3.4, 3.5}}});
  return json{{"schema", "imra-results/1"},
              {"imra_version", "9.9.9-test"},
              {"case", "fixture"},
              {"title", "Fixture blade"},
              {"deck",
               {{"path", "decks/fixture.deck"},
                {"sha256", std::string(64, 'a')},
                {"units", "NONDIM"},
                {"files", {"decks/fixture.deck"}}}},
              {"modal_analysis", {{"pitch_deg", 0.0}, {"speed_ratio", 1.0}}},
              {"modes", modes},
              {"modal_basis", {"LAG1", "FLAP1", "TORS1"}},
              {"fan_plot", {{"speed_ratio", {0.0, 0.5, 1.0, 1.5}}, {"curves", curves}}},
              {"status", "ok"}};
}

// The synthetic forward-flight results files of src/figures/testdata (make_fixtures.py).
inline std::string testdata(const std::string& name) {
  return std::string(IMRA_SOURCE_DIR) + "/src/figures/testdata/" + name;
}
inline nlohmann::json load_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return nlohmann::json::parse(in);
}
inline nlohmann::json testdata_json(const std::string& name) {
  return load_json(testdata(name));
}

// A fresh folder per test, removed at the end.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("imra_figures_" + std::string(info->test_suite_name()) + "_" + info->name() +
                                         "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The one PNG reader of the tests (plot/png_reader.hpp).
using Png = plot::DecodedPng;
inline Png read_png(const std::string& path) { return plot::read_png(slurp(path)); }

struct RunResult {
  int code = -1;
  std::string out, err;
};

// Runs `imra ARGS` (the build's executable) with an optional environment prefix ("VAR=value").
inline RunResult run_imra(const std::string& args, const std::string& env = {}) {
  static int counter = 0;
  const fs::path base =
      fs::temp_directory_path() / ("imra_figures_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string cmd = (env.empty() ? std::string() : "env " + env + " ") + "'" + IMRA_EXE + "' " + args + " > '" +
                          base.string() + ".out' 2> '" + base.string() + ".err'";
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base.string() + ".out");
  r.err = slurp(base.string() + ".err");
  fs::remove(base.string() + ".out");
  fs::remove(base.string() + ".err");
  return r;
}

inline std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// A small NONDIM deck (uniform rotating cantilever): its first ten lines, then
// `extra` (starting at line kFirstExtraLine), then ENDDATA.
inline constexpr int kFirstExtraLine = 11;
inline std::string small_deck(const std::string& title, const std::string& extra) {
  return "UNITS   NONDIM\n"
         "TITLE   " +
         title +
         "\n"
         "ROTOR   4       1.0     1.0     0.0     0.0\n"
         "BLSTA   0.0     1.0     1.0     9.0     100.0           0.0     0.025\n"
         "+       0.0     0.0     0.055   0.0\n"
         "BLSTA   1.0     1.0     1.0     9.0     100.0           0.0     0.025\n"
         "+       0.0     0.0     0.055   0.0\n"
         "AERO    6.2831850.01    0.0     5.5\n"
         "MESH    6\n"
         "MODES   1       2       1       0.0     6\n" +
         extra + "ENDDATA\n";
}

// Pixels of a rendered image: colour at (x, y), and whether a colour is found near a point.
struct Rgb {
  int r, g, b;
};
inline Rgb pixel_at(const plot::Image& img, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * img.width + x) * 4;
  return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]};
}
inline Rgb rgb_of(const plot::Color& c) {
  return {static_cast<int>(c.r * 255 + 0.5f), static_cast<int>(c.g * 255 + 0.5f), static_cast<int>(c.b * 255 + 0.5f)};
}
inline bool close_to(Rgb a, Rgb b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}
// Some pixel within `radius` of image point (px, py) has colour c (to tol per channel).
inline bool colour_near(const plot::Image& img, double px, double py, const plot::Color& c, int radius, int tol = 40) {
  const Rgb want = rgb_of(c);
  const int cx = static_cast<int>(px), cy = static_cast<int>(py);
  for (int y = cy - radius; y <= cy + radius; ++y)
    for (int x = cx - radius; x <= cx + radius; ++x)
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && close_to(pixel_at(img, x, y), want, tol)) return true;
  return false;
}

// "path:line:col: error: ", the start of a diagnostic.
inline std::string error_at(const std::string& path, int line, int col) {
  return path + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
}

}  // namespace imra::figures::test
