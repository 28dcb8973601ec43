// Error behaviour: clear plot::Error messages and nothing left at the output path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include <memory>

#include "plot/figure.hpp"
#include "testing/unique_temp_dir.hpp"

namespace imra::plot {
namespace {

namespace fs = std::filesystem;

Figure valid_figure() {
  Figure fig;
  fig.width_px = 300;
  fig.height_px = 200;
  Axes ax;
  Series s;
  s.label = "tip";
  s.x = {0, 1, 2};
  s.y = {1, 2, 3};
  ax.series.push_back(s);
  fig.panels.push_back(ax);
  return fig;
}

// Message of the plot::Error thrown by render(fig), or "" when none is thrown.
std::string render_error(const Figure& fig) {
  try {
    render(fig);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

class ErrorsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = std::make_unique<imra::testing::UniqueTempDir>(
        "imra_plot_err_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    dir_ = tmp_->path();
  }
  void TearDown() override {
    set_font_dir("");
    unsetenv("IMRA_FONT_DIR");
    tmp_.reset();
  }
  std::unique_ptr<imra::testing::UniqueTempDir> tmp_;
  fs::path dir_;
};

TEST_F(ErrorsTest, MissingFontNamesThePath) {
  const std::string missing = (dir_ / "no-fonts").string();
  set_font_dir(missing);
  EXPECT_EQ(font_dir(), missing);
  const std::string path = (dir_ / "fig.png").string();
  try {
    render_png(valid_figure(), path);
    FAIL() << "expected plot::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing + "/DejaVuSans.ttf"), std::string::npos) << e.what();
  }
  EXPECT_THROW(layout(valid_figure()), Error);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(ErrorsTest, FontFolderFromEnvironment) {
  const std::string missing = (dir_ / "env-fonts").string();
  setenv("IMRA_FONT_DIR", missing.c_str(), 1);
  EXPECT_EQ(font_dir(), missing);
  EXPECT_NE(render_error(valid_figure()).find(missing), std::string::npos);
  set_font_dir("/usr/share/fonts/truetype/dejavu");  // the setter wins over the environment
  EXPECT_EQ(render_error(valid_figure()), "");
}

TEST_F(ErrorsTest, NanDataIsRejectedAndNothingIsWritten) {
  Figure fig = valid_figure();
  fig.panels[0].series[0].y[1] = std::numeric_limits<double>::quiet_NaN();
  const std::string path = (dir_ / "fig.png").string();
  try {
    render_png(fig, path);
    FAIL() << "expected plot::Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("y[1]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
    EXPECT_NE(msg.find("\"tip\""), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir_));  // no temporary file either
}

TEST_F(ErrorsTest, InfinityInBandOrPolygon) {
  Figure fig = valid_figure();
  fig.panels[0].series[0].band_low = {0, 0, 0};
  fig.panels[0].series[0].band_high = {1, std::numeric_limits<double>::infinity(), 1};
  EXPECT_NE(render_error(fig).find("band_high[1]"), std::string::npos);
  Figure poly = valid_figure();
  poly.panels[0].polygons.push_back({{0, 1, std::nan("")}, {0, 1, 1}, std::nullopt});
  EXPECT_NE(render_error(poly).find("polygon 1"), std::string::npos);
}

TEST_F(ErrorsTest, LogAxisWithNonPositiveData) {
  Figure fig = valid_figure();
  fig.panels[0].xlog = true;  // x contains 0
  const std::string msg = render_error(fig);
  EXPECT_NE(msg.find("logarithmic"), std::string::npos) << msg;
  EXPECT_NE(msg.find("x[0]"), std::string::npos) << msg;
  fig.panels[0].series[0].x = {1, 10, 100};
  EXPECT_EQ(render_error(fig), "");
  fig.panels[0].xlim = std::pair{-1.0, 10.0};
  EXPECT_NE(render_error(fig).find("logarithmic"), std::string::npos);
}

TEST_F(ErrorsTest, EmptyDataAndBadShapes) {
  Figure none;
  EXPECT_NE(render_error(none).find("no panels"), std::string::npos);
  Figure empty = valid_figure();
  empty.panels[0].series[0].x.clear();
  empty.panels[0].series[0].y.clear();
  EXPECT_NE(render_error(empty).find("no points"), std::string::npos);
  Figure nothing = valid_figure();
  nothing.panels[0].series.clear();
  EXPECT_NE(render_error(nothing).find("nothing to plot"), std::string::npos);
  Figure mismatch = valid_figure();
  mismatch.panels[0].series[0].y.pop_back();
  EXPECT_NE(render_error(mismatch).find("3 x values but 2 y values"), std::string::npos);
  Figure grid = valid_figure();
  grid.panels.push_back(grid.panels[0]);
  EXPECT_NE(render_error(grid).find("1x1 grid"), std::string::npos);
  Figure lim = valid_figure();
  lim.panels[0].ylim = std::pair{1.0, 1.0};
  EXPECT_NE(render_error(lim).find("ylim"), std::string::npos);
  Figure tiny = valid_figure();
  tiny.width_px = 10;
  EXPECT_NE(render_error(tiny).find("figure size"), std::string::npos);
}

}  // namespace
}  // namespace imra::plot
