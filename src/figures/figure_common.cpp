#include "figures/figure_common.hpp"

#include <cctype>
#include <cmath>
#include <regex>
#include <fmt/format.h>

#include "imra_config.hpp"

namespace imra::figures {

std::string kind_name(Kind k) {
  switch (k) {
    case Kind::Fan:
      return "FAN";
    case Kind::Modes:
      return "MODES";
    case Kind::Valid:
      return "VALID";
    case Kind::Stress:
      return "STRESS";
    case Kind::Section:
      return "SECTION";
    case Kind::TipResponse:
      return "TIPRESP";
    case Kind::Damping:
      return "DAMPING";
    case Kind::RootLocus:
      return "ROOTLOC";
    case Kind::HubLoads:
      return "HUBLOAD";
    case Kind::Stall:
      return "STALL";
  }
  return "?";
}

std::optional<Kind> parse_kind(std::string_view s) {
  for (Kind k : {Kind::Fan, Kind::Modes, Kind::Valid, Kind::Stress, Kind::Section, Kind::TipResponse, Kind::Damping,
                 Kind::RootLocus, Kind::HubLoads, Kind::Stall})
    if (kind_name(k) == s) return k;
  return std::nullopt;
}

std::pair<int, int> default_size(Kind k) {
  switch (k) {
    case Kind::Modes:
      return {1000, 950};
    case Kind::Valid:
      return {1000, 900};
    case Kind::Section:
      return {1000, 560};
    case Kind::TipResponse:
    case Kind::HubLoads:
      return {1000, 900};
    case Kind::RootLocus:
      return {1000, 750};
    case Kind::Stall:
      return {1000, 900};
    default:
      return {1000, 700};
  }
}

std::string ordinal(int n) {
  const int t = n % 100;
  const char* suffix = (t >= 11 && t <= 13) ? "th"
                       : n % 10 == 1        ? "st"
                       : n % 10 == 2        ? "nd"
                       : n % 10 == 3        ? "rd"
                                            : "th";
  return std::to_string(n) + suffix;
}

std::string mode_display_name(const std::string& label) {
  static const std::regex re("^(LAG|FLAP|TORS|AXIAL)([0-9]+)$");
  std::smatch m;
  if (!std::regex_match(label, m, re)) return label;
  const std::string kind = m[1] == "LAG" ? "lag" : m[1] == "FLAP" ? "flap" : m[1] == "TORS" ? "torsion" : "axial";
  return ordinal(std::stoi(m[2])) + " " + kind;
}

std::string escape_markup(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\' || c == '_' || c == '^' || c == '{' || c == '}' || c == '$') out += '\\';
    out += c;
  }
  return out;
}

std::string fmt_markup(double v, int digits) {
  if (v == 0 || !std::isfinite(v)) return fmt::format("{:.{}g}", v, digits);
  const int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
  if (e > -4 && e < 5) return fmt::format("{:.{}g}", v, digits);
  const double m = v / std::pow(10.0, e);
  std::string mant = fmt::format("{:.{}g}", m, digits);
  if (mant == "10") return fmt_markup(std::copysign(std::pow(10.0, e + 1), v), digits);
  std::string exp = e < 0 ? "\\minus" + std::to_string(-e) : std::to_string(e);
  return (mant == "1" ? std::string() : mant + "\\times") + "10^{" + exp + "}";
}

const nlohmann::json& member(const nlohmann::json& j, const std::string& key, const std::string& what) {
  if (!j.is_object() || !j.contains(key)) throw FigureError(what + ": no '" + key + "'");
  return j.at(key);
}

std::vector<double> numbers(const nlohmann::json& j, const std::string& key, const std::string& what) {
  const nlohmann::json& a = member(j, key, what);
  if (!a.is_array()) throw FigureError(what + ": '" + key + "' is not an array");
  std::vector<double> out;
  out.reserve(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].is_null())
      out.push_back(std::nan(""));
    else if (a[i].is_number())
      out.push_back(a[i].get<double>());
    else
      throw FigureError(what + ": '" + key + "[" + std::to_string(i) + "]' is not a number");
  }
  return out;
}

Provenance provenance_of(const nlohmann::json& results, const std::string& what) {
  Provenance p;
  const nlohmann::json& d = member(results, "deck", what);
  const nlohmann::json& path = member(d, "path", what + ": deck");
  const nlohmann::json& sha = member(d, "sha256", what + ": deck");
  const nlohmann::json& ver = member(results, "imra_version", what);
  if (!path.is_string() || !sha.is_string() || !ver.is_string())
    throw FigureError(what + ": deck.path, deck.sha256 and imra_version must be strings");
  p.deck = path.get<std::string>();
  p.deck_sha256 = sha.get<std::string>();
  p.imra_version = ver.get<std::string>();
  return p;
}

plot::PngMetadata png_metadata(const Provenance& p, Kind kind, const std::string& title) {
  plot::PngMetadata m;
  if (!title.empty()) {
    // The figure title without the escapes of escape_markup (commands such as \Omega stay as typed).
    std::string plain;
    for (size_t i = 0; i < title.size(); ++i) {
      if (title[i] == '\\' && i + 1 < title.size() &&
          std::string_view("\\_^{}$").find(title[i + 1]) != std::string_view::npos)
        ++i;
      plain += title[i];
    }
    m.text.emplace_back("Title", plain);
  }
  m.text.emplace_back("Software", std::string("IMRA ") + config::version);
  m.text.emplace_back("deck", p.deck);
  m.text.emplace_back("deck-sha256", p.deck_sha256);
  m.text.emplace_back("imra-version", p.imra_version);
  m.text.emplace_back("figure-kind", kind_name(kind));
  for (const auto& kv : p.extra) m.text.push_back(kv);
  return m;
}

void apply_axes_override(plot::Figure& fig, const AxesOverride& o) {
  if (fig.panels.empty()) return;
  const bool one_sided = (o.xmin.has_value() != o.xmax.has_value()) || (o.ymin.has_value() != o.ymax.has_value());
  // With one limit given, the other is the automatic one (as the layout would choose it).
  const std::vector<plot::PanelGeometry> auto_geometry =
      one_sided ? plot::layout(fig) : std::vector<plot::PanelGeometry>{};
  auto limits = [](std::optional<std::pair<double, double>>& lim, const std::optional<double>& lo,
                   const std::optional<double>& hi, double auto_lo, double auto_hi, const char* axis) {
    if (!lo && !hi) return;
    const double a = lo ? *lo : auto_lo, b = hi ? *hi : auto_hi;
    if (!(b > a))
      throw FigureError(std::string("AXES: ") + axis + " limits " + fmt::format("{:.4g}", a) + " .. " + fmt::format("{:.4g}", b) + " are not increasing");
    lim = std::make_pair(a, b);
  };
  for (size_t i = 0; i < fig.panels.size(); ++i) {
    plot::Axes& ax = fig.panels[i];
    if (o.xlabel) ax.xlabel = *o.xlabel;
    const double x0 = auto_geometry.empty() ? 0.0 : auto_geometry[i].x0;
    const double x1 = auto_geometry.empty() ? 0.0 : auto_geometry[i].x1;
    limits(ax.xlim, o.xmin, o.xmax, x0, x1, "x");
  }
  plot::Axes& first = fig.panels.front();
  if (o.ylabel) first.ylabel = *o.ylabel;
  limits(first.ylim, o.ymin, o.ymax, auto_geometry.empty() ? 0.0 : auto_geometry[0].y0,
         auto_geometry.empty() ? 0.0 : auto_geometry[0].y1, "y");
}

void apply_size(plot::Figure& fig, Kind kind, const FigureOptions& o) {
  const auto [w, h] = default_size(kind);
  fig.width_px = o.width > 0 ? o.width : w;
  fig.height_px = o.height > 0 ? o.height : h;
}

double text_width_estimate_px(const std::string& t, double pt) {
  double n = 0;
  int script = 0;  // characters left in a one-character script, or -1 inside {...} of a script
  int depth = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const char ch = t[i];
    double w = 1.0;
    if (ch == '^' || ch == '_') {
      if (i + 1 < t.size() && t[i + 1] == '{') {
        ++i;
        depth = 1;
        script = -1;
      } else {
        script = 1;
      }
      continue;
    }
    if (ch == '$') continue;
    if (ch == '}' && script == -1) {
      if (--depth == 0) script = 0;
      continue;
    }
    if (ch == '{') {
      if (script == -1) ++depth;
      continue;
    }
    if (ch == '}') continue;
    if (ch == '\\') {
      size_t j = i + 1;
      while (j < t.size() && std::isalpha(static_cast<unsigned char>(t[j]))) ++j;
      if (j == i + 1) ++j;  // an escaped character
      if (t.compare(i + 1, 1, ",") == 0) w = 0.3;
      i = j - 1;
    } else if ((static_cast<unsigned char>(ch) & 0xC0) == 0x80) {
      continue;  // UTF-8 continuation byte
    }
    n += (script != 0 ? 0.7 : 1.0) * w;
    if (script > 0) script = 0;
  }
  return 0.6 * pt * 100.0 / 72.0 * n;
}

plot::Marker marker_cycle(std::size_t i) {
  static const plot::Marker m[] = {plot::Marker::Circle,  plot::Marker::Square, plot::Marker::Triangle,
                                   plot::Marker::Diamond, plot::Marker::Cross,  plot::Marker::Plus};
  return m[i % 6];
}

}  // namespace imra::figures
