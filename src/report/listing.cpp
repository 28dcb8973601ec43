#include "report/listing.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <fmt/format.h>

#include "imra_config.hpp"
#include "model/nondimensional_groups.hpp"
#include "report/basis_convergence_report.hpp"
#include "report/forward_flight_report.hpp"
#include "report/subcase_report.hpp"
#include "report/results_json.hpp"

namespace imra::report {

namespace {


std::string pad(std::string s, size_t n) {
  if (s.size() < n) s += std::string(n - s.size(), ' ');
  return s;
}

void heading(std::ostringstream& o, const std::string& h) {
  o << "\n" << h << "\n" << std::string(h.size(), '-') << "\n";
}


}  // namespace

std::string listing_text(const CaseResults& r, const deck::Diagnostics& diag) {
  std::ostringstream o;
  const model::RotorModel& rm = r.analysis.rotor;
  o << "IMRA " << config::version << " -- IMplicit Rotor Aeroelasticity\n";
  o << "case    : " << r.analysis.name << "\n";
  if (!r.analysis.title.empty()) o << "title   : " << r.analysis.title << "\n";
  o << "deck    : " << r.deck.main_file << "\n";
  o << "sha256  : " << r.deck.sha256 << " (all files read, in order)\n";
  o << "units   : " << deck::unit_system_name(r.deck.units)
    << (r.deck.units == deck::UnitSystem::Nondim ? " (fields already nondimensional; angles in deg)"
                                                  : " (every field converted to SI when read; angles in deg)")
    << "\n";

  heading(o, "1. DECK ECHO");
  for (const auto& e : r.deck.echo)
    o << pad(e.file + ":" + std::to_string(e.line), 28) << (e.depth ? std::string(2 * e.depth, '>') + " " : "| ")
      << e.text << "\n";

  heading(o, "2. CARDS AS RESOLVED   (* = default from the card registry)");
  for (const auto& c : r.deck.cards) {
    o << c.spec->name << "  (" << c.where.str() << ")\n";
    for (const auto& v : c.values) {
      if (!v.has_value()) {
        o << "    " << pad(v.spec->name, 8) << "  (blank)\n";
        continue;
      }
      std::string unit = deck::unit_label(r.deck.units, v.spec->dim);
      o << "    " << pad(v.spec->name, 8) << (v.defaulted ? "* " : "  ") << pad(v.text, 16)
        << (unit == "-" || v.spec->type != deck::FieldType::Real ? "" : unit) << "\n";
    }
  }

  heading(o, "3. REFERENCE SCALES AND NONDIMENSIONAL GROUPS");
  if (rm.scales.dimensional) {
    o << "  R      = " << fmt::format("{:.6g}", rm.scales.radius) << " m\n";
    o << "  Omega  = " << fmt::format("{:.6g}", rm.scales.omega) << " rad/s (" << fmt::format("{:.2f}", rm.scales.omega * 30 / std::numbers::pi)
      << " rpm)\n";
    o << "  m0     = " << fmt::format("{:.6g}", rm.scales.mass_per_length) << " kg/m\n";
    o << "  stiffness scale m0 Omega^2 R^4 = "
      << fmt::format("{:.6g}", rm.scales.mass_per_length * std::pow(rm.scales.omega, 2) * std::pow(rm.scales.radius, 4))
      << " N m^2\n";
  } else {
    o << "  NONDIM deck: R = Omega = m0 = 1; frequencies are per rev only (no Hz)\n";
  }
  for (const auto& g : model::nondimensional_groups(rm))
    o << "  " << pad(g.symbol, 10) << " = " << pad(fmt::format("{:.6g}", g.value), 12) << "  " << g.definition << "\n";
  o << "  root    : " << (rm.root.type == model::RootType::Hingeless ? "hingeless (clamped)" : "articulated")
    << ", pitch link " << (rm.root.k_pitch ? "elastic" : "rigid") << "\n";

  heading(o, "4. FINITE ELEMENTS");
  o << "  " << r.analysis.n_elements << " elements (Hermite cubic lag and flap, quadratic torsion), "
    << r.modes.matrices.mesh.n_dofs() << " dofs, " << r.modes.matrices.free_dofs.size() << " free\n";
  o << "  modal analysis at collective " << fmt::format("{:.3f}", r.analysis.modes.pitch * 180 / std::numbers::pi) << " deg\n";
  {
    const auto& so = r.analysis.structure;
    const char* paths[] = {"explicit (moderate deflection, sympy-generated, analytic Jacobian available)",
                           "semi-implicit (moderate deflection, numeric moments in Eq. 11)",
                           "fully implicit (exact kinematics, section integrals, no ordering)"};
    o << "  structural operator: " << paths[static_cast<int>(so.path)] << "; Jacobian "
      << model::jacobian_abbreviation(so.jacobian) << "\n";
    if (so.path == model::StructuralPath::FullyImplicit)
      calibrated_section_listing(o, calibrated_section_json(r.analysis.rotor, so, 0.0), so, "  ");
  }

  if (r.tuning) {
    heading(o, "5. TUNE (Ceres least squares on stiffness scale factors)");
    o << "  it        cost\n";
    for (const auto& h : r.tuning->history) o << "  " << pad(std::to_string(h.iteration), 4) << fmt::format("{:12.4e}", h.cost) << "\n";
    o << "  " << r.tuning->report << "\n";
    o << "  mode    param    target      reached       factor\n";
    for (size_t i = 0; i < r.analysis.tune.size(); ++i) {
      const auto& t = r.analysis.tune[i];
      o << "  " << pad(t.mode_label, 8) << pad(model::tuned_stiffness_name(t.param), 8) << fmt::format("{:9.5f}", t.target) << "  "
        << fmt::format("{:11.8f}", r.tuning->frequencies[i]) << "  " << fmt::format("{:11.6f}", r.tuning->factors[i]) << "\n";
    }
    o << "  stations after tuning: EIFLAP, EILAG, GJ multiplied by the factors above\n";
  }

  heading(o, "6. ROTATING COUPLED MODES (in vacuum)");
  o << "   #  label    freq/rev       Hz    KE lag  KE flap KE tors" << (rm.extensible ? " KE axial" : "")
    << "  zeta_s  basis\n";
  for (int i : reported_modes(r)) {
    const auto& m = r.modes.modes[static_cast<size_t>(i)];
    const bool in = std::find(r.basis.begin(), r.basis.end(), i) != r.basis.end();
    o << fmt::format("{:4.0f}", i + 1.0) << "  " << pad(m.label, 7) << fmt::format("{:9.5f}", m.frequency) << "  "
      << (rm.scales.dimensional ? fmt::format("{:8.3f}", m.frequency * rm.scales.omega / (2 * std::numbers::pi)) : "       -")
      << fmt::format("{:9.4f}", m.kinetic_fractions[0]) << fmt::format("{:9.4f}", m.kinetic_fractions[1]) << fmt::format("{:9.4f}", m.kinetic_fractions[2])
      << (rm.extensible ? fmt::format("{:9.4f}", m.kinetic_fractions[3]) : std::string())
      << fmt::format("{:8.4f}", m.structural_damping_ratio) << (in ? "   *" : "") << (m.omega_squared < 0 ? "  DIVERGENT" : "")
      << "\n";
  }

  heading(o, "7. MODAL BASIS [Phi] (Eq. 46)");
  o << "  " << r.basis.size() << " modes:";
  for (int b : r.basis) o << " " << r.modes.modes[static_cast<size_t>(b)].label;
  o << "\n";

  if (r.fan) {
    heading(o, "8. FAN PLOT (frequency per nominal rev against rotor speed ratio)");
    o << "  Omega/Omega0";
    for (const auto& c : r.fan->curves) o << pad("  " + c.label, 10);
    o << "\n";
    for (size_t k = 0; k < r.fan->speed_ratio.size(); ++k) {
      o << fmt::format("{:14.4f}", r.fan->speed_ratio[k]);
      for (const auto& c : r.fan->curves) o << fmt::format("{:10.4f}", c.frequency[k]);
      o << "\n";
    }
  }

  if (!r.statics.empty()) {
    heading(o, "9. STATICS (nonlinear, Newton with the structural operator's Jacobian)");
    o << "  nondimensional loads (forces / m0 Omega^2 R^2, moments / m0 Omega^2 R^3, distributed / m0 Omega^2 R);\n"
         "  tip displacements v/R (in-plane), w/R (out of plane), phi (rad)\n";
    int k = 0;
    for (const auto& sc : r.statics) {
      const auto& L = sc.loads;
      o << "  case " << ++k << ": FY " << fmt::format("{:.4g}", L.tip_fy) << "  FZ " << fmt::format("{:.4g}", L.tip_fz) << "  MX "
        << fmt::format("{:.4g}", L.tip_mx) << "  PY " << fmt::format("{:.4g}", L.py) << "  PZ " << fmt::format("{:.4g}", L.pz)
        << (L.rotating ? "  rotating" : "  not rotating") << ", " << L.steps << " load step(s)\n";
      o << "    path             iterations       tip v/R        tip w/R      tip phi  rel. diff. to " << sc.result.path
        << "\n";
      auto row = [&](const solve::StaticResult& s) {
        const double dn = std::sqrt(std::pow(s.tip_v - sc.result.tip_v, 2) + std::pow(s.tip_w - sc.result.tip_w, 2) +
                                    std::pow(s.tip_phi - sc.result.tip_phi, 2));
        const double n = std::sqrt(std::pow(sc.result.tip_v, 2) + std::pow(sc.result.tip_w, 2) + std::pow(sc.result.tip_phi, 2));
        o << "    " << pad(s.path, 16) << fmt::format("{:6.0f}", static_cast<double>(s.history.size())) << "     " << fmt::format("{:14.7e}", s.tip_v)
          << " " << fmt::format("{:14.7e}", s.tip_w) << " " << fmt::format("{:12.5e}", s.tip_phi) << "  " << fmt::format("{:.3e}", n > 0 ? dn / n : 0.0)
          << "\n";
      };
      row(sc.result);
      for (const auto& s : sc.others) row(s);
      o << "    Newton history (" << sc.result.path << "): ";
      for (const auto& h : sc.result.history) o << fmt::format("{:.1e}", h.residual) << " ";
      o << "\n";
    }
  }

  int next = 10;
  if (r.forward) next = forward_flight_listing(o, r.analysis, *r.forward, next);
  if (!r.subcases.empty()) next = subcase_listing(o, r, next);
  if (r.basis_check) next = basis_convergence_listing(o, *r.basis_check, next);
  heading(o, std::to_string(next) + ". DIAGNOSTICS");
  if (diag.all().empty()) o << "  none\n";
  for (const auto& d : diag.all()) o << "  " << deck::format_diagnostic(d);
  o << "\nend of listing\n";
  return o.str();
}

std::string run_summary(const CaseResults& r) {
  std::ostringstream o;
  const model::RotorModel& rm = r.analysis.rotor;
  o << "IMRA " << config::version << "  case " << r.analysis.name;
  if (!r.analysis.title.empty()) o << ": " << r.analysis.title;
  o << "\n";
  o << "  N = " << rm.n_blades << ", gamma = " << fmt::format("{:.3f}", rm.lock_number()) << ", sigma = " << fmt::format("{:.4f}", rm.solidity())
    << ", c/R = " << fmt::format("{:.4f}", rm.reference_chord()) << ", " << r.analysis.n_elements << " elements\n";
  if (r.tuning) {
    o << "  TUNE converged:";
    for (size_t i = 0; i < r.analysis.tune.size(); ++i)
      o << " " << r.analysis.tune[i].mode_label << "=" << fmt::format("{:.4f}", r.tuning->frequencies[i]) << " (x"
        << fmt::format("{:.4f}", r.tuning->factors[i]) << ")";
    o << "\n";
  }
  o << "  rotating modes (per rev):";
  int shown = 0;
  for (const auto& m : r.modes.modes) {
    if (shown++ == 6) break;
    o << " " << m.label << " " << fmt::format("{:.4f}", m.frequency);
  }
  o << "\n  modal basis:";
  for (int b : r.basis) o << " " << r.modes.modes[static_cast<size_t>(b)].label;
  o << "\n";
  if (r.forward) o << forward_flight_summary(*r.forward);
  o << subcase_summary(r);
  return o.str();
}

}  // namespace imra::report
