// Writes one example PNG per kind of figure the plotting layer makes (used for
// doc/plotting.md). All data are synthetic and labelled as a demonstration.
//   usage: imra_plot_examples [output folder]   (default: current folder)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "plot/figure.hpp"

namespace plot = imra::plot;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = a + (b - a) * i / (n - 1);
  return v;
}

// Three stacked panels sharing the azimuth axis, two overlaid cases.
plot::Figure tip_response() {
  plot::Figure fig;
  fig.width_px = 1000;
  fig.height_px = 850;
  fig.rows = 3;
  fig.share_x = true;
  fig.title = "Blade tip response vs azimuth (synthetic demonstration data)";
  const auto psi = linspace(0, 360, 181);
  struct Case { const char* name; double mu, phase; plot::LineStyle line; };
  const Case cases[] = {{"Case A, \\mu = 0.20", 0.20, 0.0, plot::LineStyle::Solid},
                        {"Case B, \\mu = 0.35", 0.35, 25.0, plot::LineStyle::Dashed}};
  const char* ylabels[] = {"Flap w_{tip}/R", "Lag v_{tip}/R", "Torsion \\phi_{tip} (deg)"};
  const double amp[] = {0.040, 0.012, 1.8}, mean[] = {0.055, -0.008, -0.6};
  for (int p = 0; p < 3; ++p) {
    plot::Axes ax;
    ax.ylabel = ylabels[p];
    ax.xticks = {0, 45, 90, 135, 180, 225, 270, 315, 360};
    ax.legend = p == 0 ? plot::Axes::Legend::Best : plot::Axes::Legend::None;
    for (const auto& c : cases) {
      plot::Series s;
      s.label = c.name;
      s.line = c.line;
      s.x = psi;
      for (double d : psi) {
        const double a = (d + c.phase) * kPi / 180;
        s.y.push_back(mean[p] + amp[p] * (1 + 2 * c.mu) *
                                    (std::cos(a) + 0.35 * (1 + p) * c.mu * std::sin(2 * a) + 0.15 * std::cos(3 * a)));
      }
      if (p == 0 && c.line == plot::LineStyle::Solid) {  // a +-10 % tolerance band on case A
        for (double y : s.y) {
          s.band_low.push_back(y - 0.1 * std::abs(amp[p]));
          s.band_high.push_back(y + 0.1 * std::abs(amp[p]));
        }
        s.label += " (\\pm10% band)";
      }
      ax.series.push_back(std::move(s));
    }
    fig.panels.push_back(std::move(ax));
  }
  fig.panels.back().xlabel = "Azimuth \\psi (deg)";
  fig.panels.back().xlim = std::pair{0.0, 360.0};
  return fig;
}

// Modal damping against advance ratio with a zero line and markers.
plot::Figure damping() {
  plot::Figure fig;
  fig.width_px = 900;
  fig.height_px = 620;
  plot::Axes ax;
  ax.title = "Modal damping vs advance ratio (synthetic demonstration data)";
  ax.xlabel = "Advance ratio \\mu";
  ax.ylabel = "Damping Re(\\eta_k)/\\Omega";
  const auto mu = linspace(0, 0.4, 9);
  const struct { const char* name; plot::Marker m; double a, b, c; } modes[] = {
      {"1st lag, \\zeta_1", plot::Marker::Circle, -0.045, 0.05, 0.55},
      {"1st flap, \\beta_1", plot::Marker::Square, -0.30, -0.25, 0.9},
      {"1st torsion, \\theta_1", plot::Marker::Triangle, -0.12, 0.9, 0.0}};
  for (const auto& m : modes) {
    plot::Series s;
    s.label = m.name;
    s.marker = m.m;
    s.x = mu;
    for (double v : mu) s.y.push_back(m.a + m.b * v * v + m.c * v * v * v);
    ax.series.push_back(std::move(s));
  }
  ax.ref_lines.push_back({plot::RefLine::Horizontal, 0.0, plot::LineStyle::Dashed, "stability boundary"});
  fig.panels.push_back(std::move(ax));
  return fig;
}

// Fan diagram: natural frequencies against rotor speed with n/rev lines.
plot::Figure fan_diagram() {
  plot::Figure fig;
  fig.width_px = 900;
  fig.height_px = 700;
  plot::Axes ax;
  ax.title = "Fan diagram (synthetic demonstration data)";
  ax.xlabel = "Rotor speed \\Omega/\\Omega_0";
  ax.ylabel = "Frequency \\omega/\\Omega_0";
  ax.xlim = std::pair{0.0, 1.2};
  ax.ylim = std::pair{0.0, 8.0};
  ax.legend = plot::Axes::Legend::UpperLeft;
  const auto omega = linspace(0, 1.2, 25);
  for (int n = 1; n <= 6; ++n) {
    plot::Series s;
    s.x = {0.0, 1.2};
    s.y = {0.0, 1.2 * n};
    s.line = plot::LineStyle::Dotted;
    s.line_width = 1.0;
    s.color = plot::Color{0.45f, 0.45f, 0.45f};
    ax.series.push_back(std::move(s));
    // Label just above the line where it leaves the right edge.
    ax.texts.push_back({1.117, 1.2 * n + 0.22, std::to_string(n) + "/rev", 9, {0.35f, 0.35f, 0.35f}});
  }
  const struct { const char* name; double nu0, k; plot::Marker m; } modes[] = {
      {"1st flap", 0.0, 1.07, plot::Marker::Circle},   {"1st lag", 0.0, 0.27, plot::Marker::Square},
      {"2nd flap", 1.2, 7.6, plot::Marker::Triangle},   {"1st torsion", 4.3, 1.3, plot::Marker::Diamond},
      {"3rd flap", 3.0, 23.0, plot::Marker::Cross}};
  for (const auto& m : modes) {
    plot::Series s;
    s.label = m.name;
    s.marker = m.m;
    s.marker_size = 6;
    for (double w : omega) {
      const double f = std::sqrt(m.nu0 * m.nu0 + m.k * w * w);
      if (f > 8.5) break;
      s.x.push_back(w);
      s.y.push_back(f);
    }
    ax.series.push_back(std::move(s));
  }
  ax.ref_lines.push_back({plot::RefLine::Vertical, 1.0, plot::LineStyle::DashDot, "nominal \\Omega_0"});
  fig.panels.push_back(std::move(ax));
  return fig;
}

plot::Polygon rect(double y0, double z0, double y1, double z1, plot::Color fill) {
  return {{y0, y1, y1, y0}, {z0, z0, z1, z1}, fill, {0, 0, 0}, 1.2};
}

// Cross-section drawing with equal aspect: a rectangular box with flanged caps.
plot::Figure box_section() {
  plot::Figure fig;
  fig.width_px = 900;
  fig.height_px = 560;
  plot::Axes ax;
  ax.title = "Box-spar section with flanges (demonstration geometry)";
  ax.xlabel = "Chordwise y (mm)";
  ax.ylabel = "Flapwise z (mm)";
  ax.equal_aspect = true;
  ax.grid = false;
  const plot::Color cap{0.00f, 0.447f, 0.698f, 0.85f}, web{0.337f, 0.706f, 0.914f, 0.6f};
  const double w = 120, h = 50, t = 4, f = 18, tf = 6;  // box width, height, wall, flange overhang, flange thickness
  ax.polygons.push_back(rect(-w / 2 - f, h / 2 - tf, w / 2 + f, h / 2, cap));    // upper cap with flanges
  ax.polygons.push_back(rect(-w / 2 - f, -h / 2, w / 2 + f, -h / 2 + tf, cap));  // lower cap with flanges
  ax.polygons.push_back(rect(-w / 2, -h / 2 + tf, -w / 2 + t, h / 2 - tf, web));  // front web
  ax.polygons.push_back(rect(w / 2 - t, -h / 2 + tf, w / 2, h / 2 - tf, web));    // rear web
  plot::Series sc;
  sc.label = "shear centre";
  sc.x = {4.0};
  sc.y = {0.0};
  sc.line = plot::LineStyle::None;
  sc.marker = plot::Marker::Plus;
  sc.marker_size = 11;
  sc.color = plot::Color{0.835f, 0.369f, 0.0f};
  plot::Series cg = sc;
  cg.label = "centroid";
  cg.x = {0.0};
  cg.marker = plot::Marker::Circle;
  cg.marker_size = 7;
  cg.color = plot::Color{0, 0, 0};
  ax.series = {sc, cg};
  ax.texts.push_back({-w / 2 - f, h / 2 + 6, "flange", 9.5});
  ax.texts.push_back({-w / 2 + t + 3, 6, "web, t = 4 mm", 9.5});
  ax.ref_lines.push_back({plot::RefLine::Horizontal, 0.0, plot::LineStyle::DashDot, "", {0.5f, 0.5f, 0.5f}});
  ax.legend = plot::Axes::Legend::UpperRight;
  fig.panels.push_back(std::move(ax));
  return fig;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  const struct { const char* file; plot::Figure (*make)(); } figures[] = {
      {"plot_tip_response.png", tip_response},
      {"plot_damping.png", damping},
      {"plot_fan_diagram.png", fan_diagram},
      {"plot_box_section.png", box_section}};
  try {
    for (const auto& f : figures) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::string path = dir + "/" + f.file;
      plot::render_png(f.make(), path, {{{"Software", "imra_plot_examples"}, {"Description", "synthetic demonstration"}}});
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%-28s %7.1f ms\n", path.c_str(), ms);
    }
  } catch (const plot::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
