#include "report/basis_convergence_report.hpp"

#include <cmath>
#include <string>
#include <fmt/format.h>

namespace imra::report {

namespace {
std::string basis_name(const solve::BasisLevel& l) {
  return std::to_string(l.size()) + " modes (" + std::to_string(l.n_lag) + " lag, " + std::to_string(l.n_flap) +
         " flap, " + std::to_string(l.n_torsion) + " torsion)";
}
}  // namespace

int basis_convergence_listing(std::ostringstream& o, const solve::BasisConvergence& c, int n) {
  const std::string h = std::to_string(n++) + ". CONVERGENCE OF THE EXPONENTS WITH THE MODAL BASIS (MODES CHECK)";
  o << "\n" << h << "\n" << std::string(h.size(), '-') << "\n";
  o << "  bases:";
  for (size_t k = 0; k < c.levels.size(); ++k)
    o << (k ? ", " : " ") << "[" << k << "] " << basis_name(c.levels[k]) << (k == 0 ? " (the deck's)" : "");
  o << "\n  Re eta (1/rev) of each mode for each basis; change = largest basis - deck's basis, relative to\n"
       "  max(|Re eta (largest)|, 1e-4); '!' marks a change above MODES CHKTOL = "
    << c.tolerance * 100 << " %.\n";
  std::string point;
  for (const auto& r : c.rows) {
    if (r.point != point) {
      point = r.point;
      o << "  point " << point << "\n    mode   ";
      for (size_t k = 0; k < c.levels.size(); ++k) {
        o << fmt::format("{:>14}", "[" + std::to_string(k) + "] " + std::to_string(c.levels[k].size()));
      }
      o << "        change   relative\n";
    }
    o << fmt::format("    {:<6} ", r.mode.c_str());
    for (double v : r.real) {
      o << (std::isfinite(v) ? fmt::format("{:14.6f}", v) : fmt::format("{:>14}", "--"));
    }
    o << fmt::format("  {:12.6f} {:9.2f} % {}\n", r.change, 100 * r.relative_change, r.exceeds ? "!" : "");
  }
  for (size_t k = 1; k < c.levels.size(); ++k)
    if (!c.levels[k].failure.empty()) o << "  basis [" << k << "] failed: " << c.levels[k].failure << "\n";
  if (c.warnings.empty()) o << "  every exponent within the tolerance\n";
  for (const auto& w : c.warnings) o << "  WARNING: " << w << "\n";
  return n;
}

nlohmann::json basis_convergence_json(const solve::BasisConvergence& c) {
  nlohmann::json bases = nlohmann::json::array(), points = nlohmann::json::array();
  for (const auto& l : c.levels) {
    nlohmann::json b = {{"label", std::to_string(l.size())}, {"modes", l.size()}, {"n_lag", l.n_lag},
                        {"n_flap", l.n_flap}, {"n_torsion", l.n_torsion}};
    if (!l.failure.empty()) b["failure"] = l.failure;
    bases.push_back(b);
  }
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  std::string point;
  for (const auto& r : c.rows) {
    if (points.empty() || r.point != point) {
      point = r.point;
      points.push_back({{"label", r.point}, {"modes", nlohmann::json::array()}});
    }
    nlohmann::json re = nlohmann::json::array(), fr = nlohmann::json::array();
    for (double v : r.real) re.push_back(num(v));
    for (double v : r.frequency) fr.push_back(num(v));
    points.back()["modes"].push_back({{"label", r.mode}, {"real", re}, {"frequency_per_rev", fr},
                                      {"change", r.change}, {"relative_change", r.relative_change},
                                      {"exceeds_tolerance", r.exceeds}});
  }
  return {{"tolerance", c.tolerance}, {"floor_per_rev", solve::kBasisCheckFloor}, {"bases", bases},
          {"points", points}, {"warnings", c.warnings}};
}

}  // namespace imra::report
