#include "figures/forward_flight_data.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>

namespace imra::figures {

namespace {

using nlohmann::json;

std::string index_of(const std::string& key, size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

// Finite numbers only: a null (a non-finite value written by the solver) is an error here.
std::vector<double> finite_numbers(const json& j, const std::string& key, const std::string& what) {
  std::vector<double> v = numbers(j, key, what);
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) throw FigureError(what + ": '" + index_of(key, i) + "' is not finite (null)");
  return v;
}

double finite_number(const json& j, const std::string& key, const std::string& what) {
  const json& v = member(j, key, what);
  if (!v.is_number()) throw FigureError(what + ": '" + key + "' is not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw FigureError(what + ": '" + key + "' is not finite");
  return d;
}

std::string string_member(const json& j, const std::string& key, const std::string& what) {
  const json& v = member(j, key, what);
  if (!v.is_string()) throw FigureError(what + ": '" + key + "' is not a string");
  return v.get<std::string>();
}

}  // namespace

bool has_response(const json& results) {
  return results.is_object() && results.contains("response");
}
bool has_sweep(const json& results) {
  return results.is_object() && results.contains("sweep");
}

HubLoadsData read_hub_loads(const json& results, const std::string& what) {
  if (!results.is_object() || !results.contains("hub_loads"))
    throw FigureError(what + ": no 'hub_loads' member (the vibratory hub loads: the deck needs a HUBLOAD card)");
  const json& h = results["hub_loads"];
  const std::string hwhat = what + ": hub_loads";
  if (!h.is_object()) throw FigureError(hwhat + " is not an object");
  HubLoadsData d;
  d.blades = static_cast<int>(finite_number(h, "blades", hwhat));
  d.psi_deg = finite_numbers(h, "azimuth_deg", hwhat);
  if (d.psi_deg.size() < 2) throw FigureError(hwhat + ": 'azimuth_deg' needs at least two azimuths");
  const json& root = member(h, "root", hwhat);
  const char* rn[6] = {"FX", "FY", "FZ", "MX", "MY", "MZ"};
  for (int i = 0; i < 6; ++i) {
    d.root[static_cast<size_t>(i)] = finite_numbers(root, rn[i], hwhat + ".root");
    if (d.root[static_cast<size_t>(i)].size() != d.psi_deg.size())
      throw FigureError(hwhat + ".root: '" + rn[i] + "' has " + std::to_string(d.root[static_cast<size_t>(i)].size()) +
                        " values for " + std::to_string(d.psi_deg.size()) + " azimuths");
  }
  const json& hs = member(h, "harmonics", hwhat);
  if (!hs.is_array()) throw FigureError(hwhat + ": 'harmonics' is not an array");
  const char* hn[6] = {"CH", "CY", "CT", "CMX", "CMY", "CMZ"};
  for (size_t k = 0; k < hs.size(); ++k) {
    const std::string kwhat = hwhat + "." + index_of("harmonics", k);
    HubLoadsData::Harmonic m;
    m.order = static_cast<int>(finite_number(hs[k], "order", kwhat));
    const json& a = member(hs[k], "amplitude", kwhat);
    for (int i = 0; i < 6; ++i) m.amplitude[static_cast<size_t>(i)] = finite_number(a, hn[i], kwhat + ".amplitude");
    d.harmonics.push_back(m);
  }
  return d;
}

TipResponse read_tip_response(const json& results, const std::string& what) {
  if (!has_response(results))
    throw FigureError(what +
                      ": no 'response' member (the periodic forward-flight response; a run without a "
                      "forward-flight analysis has none)");
  const json& r = results["response"];
  const std::string rwhat = what + ": response";
  if (!r.is_object()) throw FigureError(rwhat + " is not an object");
  TipResponse t;
  if (r.contains("method") && r["method"].is_string()) t.method = r["method"].get<std::string>();
  t.converged = r.value("converged", false);
  t.advance_ratio =
      r.contains("advance_ratio") && r["advance_ratio"].is_number() ? r["advance_ratio"].get<double>() : std::nan("");
  t.psi_deg = finite_numbers(r, "azimuth_deg", rwhat);
  if (t.psi_deg.size() < 2) throw FigureError(rwhat + ": 'azimuth_deg' needs at least two azimuths");
  for (size_t i = 0; i < t.psi_deg.size(); ++i) {
    if (t.psi_deg[i] < 0 || t.psi_deg[i] >= 360)
      throw FigureError(rwhat + ": '" + index_of("azimuth_deg", i) + "' = " + fmt::format("{:.4g}", t.psi_deg[i]) +
                        " is outside [0, 360)");
    if (i > 0 && !(t.psi_deg[i] > t.psi_deg[i - 1]))
      throw FigureError(rwhat + ": 'azimuth_deg' is not increasing at index " + std::to_string(i));
  }
  const json& tip = member(r, "tip", rwhat);
  const std::string twhat = rwhat + ".tip";
  t.lag = finite_numbers(tip, "lag", twhat);
  t.flap = finite_numbers(tip, "flap", twhat);
  t.torsion_deg = finite_numbers(tip, "torsion_deg", twhat);
  for (const auto& [name, v] : {std::pair{"lag", &t.lag}, {"flap", &t.flap}, {"torsion_deg", &t.torsion_deg}})
    if (v->size() != t.psi_deg.size())
      throw FigureError(twhat + ": '" + name + "' has " + std::to_string(v->size()) + " values for " +
                        std::to_string(t.psi_deg.size()) + " azimuths");
  return t;
}

std::vector<std::string> Sweep::modes() const {
  std::vector<std::string> out;
  for (const auto& p : points) {
    if (p.exponents.empty()) continue;
    for (const auto& e : p.exponents) out.push_back(e.mode);
    break;
  }
  return out;
}

Sweep read_sweep(const json& results, const std::string& what, bool single_point) {
  if (!has_sweep(results) && single_point && results.contains("stability") && results["stability"].is_object()) {
    // One stability point (no SWEEP card): a sweep of one point at the run's advance ratio.
    json one = json::object();
    double mu = 0.0;
    if (results.contains("response") && results["response"].is_object() &&
        results["response"].contains("advance_ratio") && results["response"]["advance_ratio"].is_number())
      mu = results["response"]["advance_ratio"].get<double>();
    one["sweep"] = {{"parameter", "MU"},
                    {"label", "advance ratio"},
                    {"points", json::array({{{"value", mu},
                                             {"status", "converged"},
                                             {"exponents", member(results["stability"], "exponents", what + ": stability")}}})}};
    return read_sweep(one, what, false);
  }
  if (!has_sweep(results))
    throw FigureError(what + ": no 'sweep' member (the stability sweep; the deck needs a SWEEP card)" +
                      (single_point ? std::string(" and no 'stability' member") : std::string()));
  const json& s = results["sweep"];
  const std::string swhat = what + ": sweep";
  if (!s.is_object()) throw FigureError(swhat + " is not an object");
  Sweep out;
  out.parameter = string_member(s, "parameter", swhat);
  if (s.contains("label") && s["label"].is_string()) out.label = s["label"].get<std::string>();
  const json& pts = member(s, "points", swhat);
  if (!pts.is_array() || pts.empty()) throw FigureError(swhat + ": 'points' is not a non-empty array");
  for (size_t i = 0; i < pts.size(); ++i) {
    const std::string pwhat = swhat + ".points[" + std::to_string(i) + "]";
    SweepPoint p;
    p.value = finite_number(pts[i], "value", pwhat);
    p.status = string_member(pts[i], "status", pwhat);
    // Only a converged point's exponents are used; a failed point may have none (or partial ones).
    if (p.converged()) {
      const json& ex = member(pts[i], "exponents", pwhat);
      if (!ex.is_array()) throw FigureError(pwhat + ": 'exponents' is not an array");
      for (size_t k = 0; k < ex.size(); ++k) {
        const std::string ewhat = pwhat + ".exponents[" + std::to_string(k) + "]";
        Exponent e;
        e.mode = string_member(ex[k], "mode", ewhat);
        e.real = finite_number(ex[k], "real", ewhat + " (" + e.mode + ")");
        e.imag = finite_number(ex[k], "imag", ewhat + " (" + e.mode + ")");
        if (ex[k].contains("lower")) e.lower_real = finite_number(ex[k]["lower"], "real", ewhat + ".lower (" + e.mode + ")");
        p.exponents.push_back(std::move(e));
      }
    }
    out.points.push_back(std::move(p));
  }
  return out;
}

const Exponent* find_exponent(const SweepPoint& p, const std::string& mode) {
  for (const auto& e : p.exponents)
    if (e.mode == mode) return &e;
  return nullptr;
}

std::string parameter_symbol(const std::string& parameter) {
  if (parameter == "MU") return "\\mu";
  if (parameter == "CT") return "C_T";
  if (parameter == "PLY") return "\\Lambda";
  return {};
}

std::string sweep_axis_label(const Sweep& s) {
  const std::string sym = parameter_symbol(s.parameter);
  if (s.label.empty()) return sym.empty() ? escape_markup(s.parameter) : sym;
  std::string l = escape_markup(s.label);
  l[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(l[0])));
  return sym.empty() ? l : l + " " + sym;
}

std::string signed_markup(double v) {
  std::string t = fmt_markup(v);
  if (!t.empty() && t[0] == '-') t = "\\minus" + t.substr(1);
  return t;
}

std::string sweep_value_text(const Sweep& s, double value) {
  const std::string sym = parameter_symbol(s.parameter);
  return (sym.empty() ? escape_markup(s.parameter) : sym) + " = " + signed_markup(value);
}

void pad_x_limits(plot::Axes& ax, double fraction, bool include_zero) {
  double lo = include_zero ? 0.0 : INFINITY, hi = include_zero ? 0.0 : -INFINITY;
  for (const auto& s : ax.series)
    for (double x : s.x) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (!(hi >= lo)) return;
  const double half = hi > lo ? fraction * (hi - lo) : (lo == 0 ? 0.05 : 0.05 * std::abs(lo));
  ax.xlim = std::make_pair(lo - half, hi + half);
}

std::vector<std::string> case_labels(const std::vector<ResultsCase>& cases) {
  std::vector<std::string> names;
  for (const auto& c : cases) names.push_back(c.results ? c.results->value("case", std::string()) : std::string());
  std::vector<std::string> out;
  for (size_t i = 0; i < cases.size(); ++i) {
    if (!cases[i].label.empty()) {
      out.push_back(cases[i].label);
      continue;
    }
    bool unique = !names[i].empty();
    for (size_t k = 0; k < names.size() && unique; ++k) unique = k == i || names[k] != names[i];
    out.push_back(escape_markup(unique ? names[i] : std::filesystem::path(cases[i].what).stem().string()));
  }
  return out;
}

std::string not_drawn_line(const std::vector<std::string>& notes) {
  if (notes.empty()) return {};
  constexpr size_t kShown = 4;
  std::string s = "not drawn (not converged): ";
  for (size_t i = 0; i < notes.size() && i < kShown; ++i) s += (i ? "; " : "") + notes[i];
  if (notes.size() > kShown) s += "; and " + std::to_string(notes.size() - kShown) + " more";
  return s;
}

}  // namespace imra::figures

namespace imra::figures {

std::vector<ResultsCase> subcase_cases(const nlohmann::json& results, const std::string& label, const std::string& what) {
  if (!results.is_object() || !results.contains("subcases") || !results["subcases"].is_array() ||
      results["subcases"].empty())
    return {{&results, label, what}};
  std::vector<ResultsCase> out;
  for (const auto& sc : results["subcases"]) {
    const std::string sl = escape_markup(sc.value("label", std::string("?")));
    out.push_back({&sc, label.empty() ? sl : label + " " + sl,
                   what + ", subcase " + std::to_string(sc.value("id", 0)) + " (" + sc.value("label", std::string("?")) + ")"});
  }
  return out;
}

}  // namespace imra::figures
