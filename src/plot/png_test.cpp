// PNG output: round trip through libpng, text chunks, determinism, atomic write.
#include "plot/png_reader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "plot/figure.hpp"
#include "plot/png_writer.hpp"

namespace imra::plot {
namespace {

namespace fs = std::filesystem;

Figure small_figure() {
  Figure fig;
  fig.width_px = 320;
  fig.height_px = 240;
  Axes ax;
  ax.title = "\\omega_1 vs \\Omega";
  Series s;
  s.label = "mode 1";
  s.x = {0, 0.5, 1};
  s.y = {1, 1.2, 1.9};
  s.marker = Marker::Circle;
  ax.series.push_back(s);
  fig.panels.push_back(ax);
  return fig;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The one PNG reader of the tests.
DecodedPng read_png_file(const std::string& path) { return read_png(slurp(path)); }

class PngTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("imra_plot_png_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PngTest, RoundTripKeepsSizePixelsAndTextChunks) {
  const Figure fig = small_figure();
  const std::string path = (dir_ / "fig.png").string();
  PngMetadata meta;
  meta.text = {{"deck", "decks/bo105.deck"}, {"deck-sha256", std::string(64, 'a')}, {"imra-version", "0.1.0"},
               {"Comment", "\xCF\x88 sweep"}};  // non-ASCII value goes to iTXt
  render_png(fig, path, meta);
  const DecodedPng png = read_png_file(path);
  ASSERT_EQ(png.width, 320);
  ASSERT_EQ(png.height, 240);
  ASSERT_EQ(png.channels, 3);
  EXPECT_EQ(png.get("deck"), "decks/bo105.deck");
  EXPECT_EQ(png.get("deck-sha256"), std::string(64, 'a'));
  EXPECT_EQ(png.get("imra-version"), "0.1.0");
  EXPECT_EQ(png.get("Comment"), "\xCF\x88 sweep");
  const Image img = render(fig);
  ASSERT_EQ(png.pixels.size(), 320u * 240u * 3u);
  for (std::size_t i = 0, j = 0; i < png.pixels.size(); i += 3, j += 4) {
    ASSERT_EQ(png.pixels[i], img.rgba[j]);
    ASSERT_EQ(png.pixels[i + 1], img.rgba[j + 1]);
    ASSERT_EQ(png.pixels[i + 2], img.rgba[j + 2]);
  }
  // Only the final file is left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(PngTest, SameFigureGivesIdenticalBytes) {
  const Figure fig = small_figure();
  const PngMetadata meta{{{"deck", "x.deck"}}};
  render_png(fig, (dir_ / "a.png").string(), meta);
  render_png(fig, (dir_ / "b.png").string(), meta);
  const std::string a = slurp((dir_ / "a.png").string()), b = slurp((dir_ / "b.png").string());
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("tIME"), std::string::npos);  // no time stamp chunk
}

TEST_F(PngTest, ReplacesAnExistingFile) {
  const std::string path = (dir_ / "fig.png").string();
  std::ofstream(path) << "old";
  render_png(small_figure(), path);
  EXPECT_EQ(read_png_file(path).width, 320);
}

TEST_F(PngTest, BadTextKeyIsAnErrorAndWritesNothing) {
  const std::string path = (dir_ / "fig.png").string();
  EXPECT_THROW(render_png(small_figure(), path, {{{"", "x"}}}), Error);
  EXPECT_THROW(render_png(small_figure(), path, {{{std::string(80, 'k'), "x"}}}), Error);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(PngTest, MissingFolderIsAClearError) {
  const std::string path = (dir_ / "no" / "such" / "fig.png").string();
  try {
    render_png(small_figure(), path);
    FAIL() << "expected plot::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST(PngEncode, RejectsEmptyImage) { EXPECT_THROW(encode_png(Image{}, {}), Error); }

}  // namespace
}  // namespace imra::plot
