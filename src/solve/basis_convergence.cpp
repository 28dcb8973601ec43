#include "solve/basis_convergence.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <fmt/format.h>

namespace imra::solve {

namespace {
const ModeExponent* row_of(const StabilityResult& s, const std::string& mode) {
  for (const auto& m : s.modes)
    if (m.mode == mode && m.found) return &m;
  return nullptr;
}
}  // namespace

BasisConvergence check_basis_convergence(const model::AnalysisCase& ac, const model::RotorModel& rotor,
                                         const fem::ModalSolution& modes, const ForwardFlightResults& main) {
  BasisConvergence out;
  out.tolerance = ac.modes.check_tolerance;
  const model::ModeSelection& sel = ac.modes;
  out.levels.push_back({sel.n_lag, sel.n_flap, sel.n_torsion, ""});
  std::vector<ForwardFlightResults> results;
  model::AnalysisCase larger = ac;
  larger.forward.response.cross_check = false;  // the exponents only
  for (int k = 1; k <= 2; ++k) {
    model::ModeSelection s = sel;
    s.n_lag += k * sel.check_add;
    s.n_flap += k * sel.check_add;
    s.n_torsion += k * sel.check_add;
    BasisLevel level{s.n_lag, s.n_flap, s.n_torsion, ""};
    ForwardFlightResults r;
    try {
      const std::vector<int> basis = fem::select_modal_basis(modes, s);
      r = solve_forward_flight(larger, rotor, modes, basis);
    } catch (const std::exception& e) {
      level.failure = e.what();
    }
    out.levels.push_back(level);
    results.push_back(std::move(r));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t p = 0; p < main.points.size(); ++p) {
    const FlightPoint& fp = main.points[p];
    if (!fp.stability) continue;
    for (const ModeExponent& m : fp.stability->modes) {
      if (!m.found) continue;
      BasisConvergenceRow row;
      row.point = fp.label;
      row.mode = m.mode;
      row.real.push_back(m.real);
      row.frequency.push_back(m.frequency);
      for (const ForwardFlightResults& r : results) {
        const ModeExponent* e = nullptr;
        if (p < r.points.size() && r.points[p].stability) e = row_of(*r.points[p].stability, m.mode);
        row.real.push_back(e ? e->real : nan);
        row.frequency.push_back(e ? e->frequency : nan);
      }
      // Against the largest basis that was solved.
      double last = nan;
      for (size_t k = row.real.size(); k-- > 1;)
        if (std::isfinite(row.real[k])) {
          last = row.real[k];
          break;
        }
      if (std::isfinite(last)) {
        row.change = last - m.real;
        row.relative_change = std::abs(row.change) / std::max(std::abs(last), kBasisCheckFloor);
        row.exceeds = row.relative_change > out.tolerance;
      }
      if (row.exceeds) {
        out.warnings.push_back(fmt::format("{}, {}: Re eta = {:.6f} /rev with the deck's {:d}-mode basis moves to {:.6f} /rev with {:d} modes "
                      "({:.1f} %, more than MODES CHKTOL = {:.1f} %): the basis is not converged for this mode",
                      fp.label.c_str(), m.mode.c_str(), m.real, out.levels.front().size(), last,
                      out.levels.back().size(), 100 * row.relative_change, 100 * out.tolerance));
      }
      out.rows.push_back(std::move(row));
    }
  }
  for (size_t k = 1; k < out.levels.size(); ++k)
    if (!out.levels[k].failure.empty())
      out.warnings.push_back("the " + std::to_string(out.levels[k].size()) +
                             "-mode basis of the convergence check could not be solved: " + out.levels[k].failure);
  return out;
}

}  // namespace imra::solve
