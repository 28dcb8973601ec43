#include "report/forward_flight_report.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <fmt/format.h>

#include "aero/peters_he.hpp"
#include "solve/fourier.hpp"

namespace imra::report {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

void heading(std::ostringstream& o, const std::string& h) {
  o << "\n" << h << "\n" << std::string(h.size(), '-') << "\n";
}
bool is_angle(const std::string& name) { return name.rfind("theta", 0) == 0 || name == "alpha_s" || name == "phi_s"; }

// Coefficient-form hub loads: CT, CH, CY, roll, pitch, torque.
struct LoadRow {
  const char* name;
  double value;
};
std::vector<LoadRow> load_rows(const solve::RotorLoads& L, double sigma) {
  return {{"C_T (thrust, along the shaft)", L.force[2]},
          {"C_T / sigma", L.force[2] / sigma},
          {"C_H (in-plane force, aft)", L.force[0]},
          {"C_Y (in-plane force, advancing side)", L.force[1]},
          {"C_Mx (hub roll moment)", L.moment[0]},
          {"C_My (hub pitch moment)", L.moment[1]},
          {"C_Q (torque required, -C_Mz)", -L.moment[2]}};
}

Eigen::MatrixXd tip_harmonics(const solve::FlightPoint& p, int H) {
  Eigen::MatrixXd c(3, 2 * H + 1);
  for (int k = 0; k < 3; ++k) c.row(k) = solve::harmonics_of(p.tip.row(k).transpose(), H).transpose();
  return c;
}

void exponents_table(std::ostringstream& o, const solve::StabilityResult& s) {
  o << "  mode      Re eta (1/rev)   frequency (1/rev)   Im eta (mod 1)   damping ratio   participation   member"
       "             identified as\n";
  bool real_pairs = false;
  for (const auto& m : s.modes) {
    if (!m.found) {
      o << "  " << m.mode << "   (no exponent identified with this mode)\n";
      continue;
    }
    o << fmt::format("  {:<7} {:15.6f} {:19.6f} {:16.6f} {:15.5f} {:15.3f}   {:<18} {}{}\n", m.mode.c_str(), m.real,
                  m.frequency, m.imag, m.damping_ratio, m.participation, m.member(), m.label.c_str(),
                  m.continued && m.label == m.mode ? " (continued)" : "");
    if (m.real_pair && m.lower_index >= 0) {
      real_pairs = true;
      o << fmt::format("  {:<7} {:15.6f} {:19.6f} {:16.6f} {:>15} {:>15}   {:<18}\n", "", m.lower_real, m.frequency,
                    m.imag, "", "", "real pair, lower");
    }
  }
  o << "  (member: a complex pair's row is its upper member, frequency >= 0, the conjugate has -frequency;"
    << (real_pairs ? "\n   a real pair (frequency locked at k/2 per rev) shows its upper member and, below, the lower;" : "")
    << "\n   identified as: the row's mode where its share of the Floquet mode's energy is >= 50 %, or continued from the"
       "\n   previous sweep point; otherwise mixed, with the two largest shares)\n";
  // Every exponent.
  o << "  all " << s.all.size() << " exponents:\n     #   Re eta (1/rev)   frequency (1/rev)    |Lambda|   damping ratio   "
       "largest shares\n";
  for (size_t k = 0; k < s.all.size(); ++k) {
    const auto& e = s.all[k];
    const solve::ExponentLabel l = solve::label_exponent(e.participation, s.labels);
    const double mag = std::hypot(e.damping, e.frequency);
    o << fmt::format("  {:4d} {:16.6f} {:19.6f} {:11.6f} {:15.5f}   {} {:.0f}%, {} {:.0f}%{}\n", k, e.damping, e.frequency,
                  std::abs(e.exponent.multiplier), mag > 0 ? -e.damping / mag : 0.0, l.first.c_str(),
                  100 * l.first_share, l.second.c_str(), 100 * l.second_share,
                  solve::is_real_multiplier(e.exponent) ? "  (real multiplier)" : "");
  }
}

nlohmann::json all_exponents_json(const solve::StabilityResult& s) {
  nlohmann::json a = nlohmann::json::array();
  for (size_t k = 0; k < s.all.size(); ++k) {
    const auto& e = s.all[k];
    nlohmann::json part = nlohmann::json::object();
    for (size_t m = 0; m < s.labels.size() && m < e.participation.size(); ++m) part[s.labels[m]] = e.participation[m];
    const double mag = std::hypot(e.damping, e.frequency);
    std::string row;
    for (const auto& r : s.modes)
      if (r.index == static_cast<int>(k) || r.lower_index == static_cast<int>(k)) row = r.mode;
    a.push_back({{"index", k},
                 {"real", e.damping},
                 {"imag", e.exponent.exponent.imag()},
                 {"frequency_per_rev", e.frequency},
                 {"damping_ratio", mag > 0 ? -e.damping / mag : 0.0},
                 {"multiplier", {{"real", e.exponent.multiplier.real()}, {"imag", e.exponent.multiplier.imag()},
                                 {"abs", std::abs(e.exponent.multiplier)}}},
                 {"real_multiplier", solve::is_real_multiplier(e.exponent)},
                 {"participation", part},
                 {"identified_as", solve::label_exponent(e.participation, s.labels).text},
                 {"row", row}});
  }
  return a;
}

nlohmann::json exponents_json(const solve::StabilityResult& s) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : s.modes) {
    if (!m.found) continue;
    nlohmann::json e = {{"mode", m.mode}, {"label", m.mode}, {"real", m.real}, {"imag", m.imag},
                        {"frequency_per_rev", m.frequency}, {"damping_ratio", m.damping_ratio},
                        {"participation", m.participation}, {"member", m.member()},
                        {"identified_as", m.label}, {"continued", m.continued}, {"index", m.index}};
    if (m.real_pair && m.lower_index >= 0) e["lower"] = {{"real", m.lower_real}, {"index", m.lower_index}};
    a.push_back(e);
  }
  return a;
}

// The six hub-load components (solve/hub_loads.hpp) by their coefficient names.
constexpr const char* kHubNames[6] = {"CH", "CY", "CT", "CMX", "CMY", "CMZ"};
constexpr const char* kRootNames[6] = {"FX", "FY", "FZ", "MX", "MY", "MZ"};

void vibratory_hub_listing(std::ostringstream& o, const solve::FlightPoint& p) {
  const solve::VibratoryHubLoads& v = *p.hub;
  o << "  point " << p.label << "   (" << v.blades << " blades, " << v.psi.size()
    << " azimuths: harmonics up to " << v.highest_harmonic << "/rev resolved)\n";
  o << "  component        steady";
  for (const auto& h : v.harmonics)
    o << fmt::format("   {:>2d}/rev cos      sin        amplitude", h.order);
  o << "\n";
  const char* names[6] = {"C_H (aft)", "C_Y (advancing)", "C_T (up)", "C_Mx (roll)", "C_My (pitch)", "C_Mz (yaw)"};
  for (int i = 0; i < 6; ++i) {
    o << fmt::format("  {:<15} {:12.5e}", names[i], v.steady[i]);
    for (const auto& h : v.harmonics)
      o << fmt::format("  {:12.5e} {:12.5e} {:12.5e}", h.cos[i], h.sin[i], h.amplitude()[i]);
    o << "\n";
  }
  o << "  largest non-pN harmonic (cancels between the blades): " << fmt::format("{:.3e}", v.other_harmonics) << " ("
    << fmt::format("{:.2e}", v.scale > 0 ? v.other_harmonics / v.scale : 0.0) << " of the largest hub load)\n";
  // The blade's root loads: their first harmonics (what the hub's pN/rev loads come from is in the CSV).
  o << "  blade root loads (rotating frame, per blade, same coefficients): mean and 1/rev amplitude\n";
  for (int i = 0; i < 6; ++i) {
    const Eigen::VectorXd c = solve::harmonics_of(v.root.row(i).transpose(), 1);
    o << fmt::format("    {:<3} {:12.5e} {:12.5e}\n", kRootNames[i], c[0], std::hypot(c[1], c[2]));
  }
}

nlohmann::json hub_harmonics_json(const solve::VibratoryHubLoads& v) {
  auto named = [](const solve::LoadVector& x) {
    nlohmann::json j = nlohmann::json::object();
    for (int i = 0; i < 6; ++i) j[kHubNames[i]] = x[i];
    return j;
  };
  nlohmann::json h = nlohmann::json::array();
  for (const auto& m : v.harmonics)
    h.push_back({{"order", m.order}, {"cos", named(m.cos)}, {"sin", named(m.sin)}, {"amplitude", named(m.amplitude())}});
  return {{"blades", v.blades},
          {"steady", named(v.steady)},
          {"harmonics", h},
          {"highest_resolved_harmonic", v.highest_harmonic},
          {"other_harmonics", v.other_harmonics},
          {"other_harmonics_relative", v.scale > 0 ? v.other_harmonics / v.scale : 0.0}};
}

nlohmann::json hub_loads_json(const solve::VibratoryHubLoads& v) {
  nlohmann::json j = hub_harmonics_json(v);
  std::vector<double> az;
  for (double p : v.psi) az.push_back(p * kDeg);
  j["azimuth_deg"] = az;
  nlohmann::json root = nlohmann::json::object(), hub = nlohmann::json::object();
  for (int i = 0; i < 6; ++i) {
    std::vector<double> a, b;
    for (Eigen::Index k = 0; k < v.root.cols(); ++k) a.push_back(v.root(i, k)), b.push_back(v.hub(i, k));
    root[kRootNames[i]] = a;
    hub[kHubNames[i]] = b;
  }
  j["root"] = root;
  j["hub"] = hub;
  return j;
}

const solve::FlightPoint* first_converged(const solve::ForwardFlightResults& r) {
  for (const auto& p : r.points)
    if (p.ok()) return &p;
  return nullptr;
}

std::string sweep_label(const std::string& p) {
  if (p == "MU") return "advance ratio";
  if (p == "CT") return "thrust coefficient";
  if (p == "PLY") return "ply angle, deg";
  if (p == "RHO") return "air density / deck's";
  return "structural path";
}


// DYNINF: the Pitt-Peters model of a point and its steady-inflow check (doc/theory/dynamic-inflow.md).
void dynamic_inflow_listing(std::ostringstream& o, const solve::FlightPoint& p) {
  const solve::DynamicInflowPoint& d = *p.inflow;
  const aero::PittPeters& m = d.model;
  o << "  point " << p.label << "   closure: " << model::inflow_closure_name(d.spec.closure)
    << fmt::format(", apparent mass x {:.4g}\n", d.spec.mass_scale);
  o << fmt::format("    wake skew chi {:10.4f} deg   V_T {:12.6e}   V (mass flow) {:12.6e}\n", m.chi * kDeg, m.VT, m.V);
  o << fmt::format("    M diag        {:12.6e} {:12.6e} {:12.6e}\n", m.M(0, 0), m.M(1, 1), m.M(2, 2));
  for (int i = 0; i < 3; ++i)
    o << fmt::format("    L row {}       {:12.6e} {:12.6e} {:12.6e}\n", i, m.L(i, 0), m.L(i, 1), m.L(i, 2));
  o << "    free-inflow exponents (per rev)";
  for (const auto& e : m.exponents()) o << fmt::format("  {:.6f}{:+.6f}i", e.real(), e.imag());
  o << "\n";
  o << "    the trim's inflow: " << (d.spec.steady_base ? "the steady Pitt-Peters inflow (BASE PITT): the two rows agree to the trim tolerance"
                                                        : "momentum inflow (BASE MOMENT)") << "\n";
  o << "    states                 lambda_0       lambda_1c      lambda_1s\n";
  o << fmt::format("    trim inflow       {:14.6e} {:14.6e} {:14.6e}\n", d.trim_states[0], d.trim_states[1], d.trim_states[2]);
  o << fmt::format("    steady P-P        {:14.6e} {:14.6e} {:14.6e}   (of the mean loads below)\n", d.steady_states[0],
                   d.steady_states[1], d.steady_states[2]);
  o << fmt::format("    mean loads C_T, C_c, C_s {:14.6e} {:14.6e} {:14.6e}\n", d.mean_loads[0], d.mean_loads[1],
                   d.mean_loads[2]);
  if (!d.harmonics.empty())
    o << "    pN/rev inflow, not carried by the response (Pitt-Peters amplitudes; (i pN M + L^-1) w = C_pN):\n";
  for (const auto& h : d.harmonics)
    o << fmt::format("    {:3d}/rev  loads {:12.4e} {:12.4e} {:12.4e}   states {:12.4e} {:12.4e} {:12.4e}\n", h.order,
                     std::abs(h.loads[0]), std::abs(h.loads[1]), std::abs(h.loads[2]), std::abs(h.states[0]),
                     std::abs(h.states[1]), std::abs(h.states[2]));
  if (d.spec.model == model::DynamicInflowModel::PetersHe) {
    // The stability's states (doc/theory/peters-he-inflow.md): Peters-He about the same flow.
    const aero::FiniteStateInflow& ph = d.equations.model;
    o << fmt::format("    stability states: Peters-He, harmonics 0..{}, shapes to r^{}: {} states\n", d.spec.harmonics,
                     d.spec.highest_power, ph.size());
    o << "      state   M (diagonal)   tau_ref (closure's mean drive)\n";
    for (int j = 0; j < ph.size(); ++j)
      o << fmt::format("      {:<7} {:14.6e} {:14.6e}\n", ph.states[static_cast<size_t>(j)].label, ph.apparent_mass(j, j),
                       d.equations.reference[j]);
    o << "    Peters-He free-inflow exponents (per rev)";
    for (const auto& e : aero::free_inflow_exponents(ph)) o << fmt::format("  {:.6f}{:+.6f}i", e.real(), e.imag());
    o << "\n";
  }
}

// DYNINF ROTOR YES: the exponents of all N blades through the inflow states, one row per mode and
// interblade phase group (the upper member), beside the single-blade closure's (doc/theory/dynamic-inflow.md).
std::string rotor_group_label(const std::string& mode, int p) { return mode + ".P" + std::to_string(p); }

void rotor_inflow_listing(std::ostringstream& o, const solve::FlightPoint& p) {
  const solve::RotorInflowStability& s = *p.rotor_inflow;
  o << "  point " << p.label << fmt::format(": {} blades, {} states ({} transition-matrix steps)\n", s.blades, s.states,
                                            s.steps);
  o << "  mode      group           Re eta (1/rev)  frequency (/rev)  share of mode  share of group   single blade (closure)\n";
  const int total = static_cast<int>(s.state_labels.size());
  for (int m = 0; m < total; ++m)
    for (int g = 0; g < s.blades; ++g) {
      const solve::RotorExponent* e = s.find(m, g);
      if (!e) continue;
      o << fmt::format("  {:<9} {:<15} {:14.6f} {:17.6f} {:14.3f} {:15.3f}", s.state_labels[static_cast<size_t>(m)],
                       solve::interblade_group_name(g, s.blades, solve::is_real_multiplier(e->exponent)),
                       e->exponent.exponent.real(), e->frequency,
                       e->participation[static_cast<size_t>(m)], e->group_share[static_cast<size_t>(g)]);
      if (p.stability) {
        for (const auto& r : p.stability->modes)
          if (r.found && r.mode == s.state_labels[static_cast<size_t>(m)]) o << fmt::format("   {:12.6f}", r.real);
      }
      o << "\n";
    }
  o << "  (each row: the exponent with frequency >= 0 of the largest share of the row's mode and group; p = 1 the "
       "regressive, p = N - 1 the progressive cyclic mode; all "
    << s.exponents.size() << " in the results file)\n";
}

nlohmann::json rotor_inflow_json(const solve::RotorInflowStability& s) {
  nlohmann::json groups = nlohmann::json::array(), all = nlohmann::json::array();
  auto one = [&](const solve::RotorExponent& e) {
    return nlohmann::json{{"label", rotor_group_label(s.state_labels[static_cast<size_t>(e.mode)], e.group)},
                          {"mode", s.state_labels[static_cast<size_t>(e.mode)]},
                          {"group", e.group},
                          {"group_name", solve::interblade_group_name(e.group, s.blades, solve::is_real_multiplier(e.exponent))},
                          {"real", e.exponent.exponent.real()},
                          {"imag", e.exponent.exponent.imag()},
                          {"frequency_per_rev", e.frequency},
                          {"participation", e.participation[static_cast<size_t>(e.mode)]},
                          {"group_share", e.group_share[static_cast<size_t>(e.group)]}};
  };
  for (int m = 0; m < static_cast<int>(s.state_labels.size()); ++m)
    for (int g = 0; g < s.blades; ++g)
      if (const solve::RotorExponent* e = s.find(m, g)) groups.push_back(one(*e));
  for (const auto& e : s.exponents) all.push_back(one(e));
  // (no step count: it depends on the last digits of the response, which a distributed run's cold block start moves)
  return {{"blades", s.blades}, {"states", s.states}, {"groups", groups}, {"all", all}};
}

// The states the stability analysis carries (Pitt-Peters or Peters-He): labels, M, L^-1, the closure's
// mean drive and the free inflow's exponents.
nlohmann::json stability_model_json(const solve::DynamicInflowPoint& d) {
  const aero::FiniteStateInflow& m = d.equations.model;
  nlohmann::json M = nlohmann::json::array(), Li = nlohmann::json::array(), ex = nlohmann::json::array();
  for (int j = 0; j < m.size(); ++j) {
    M.push_back(m.apparent_mass(j, j));
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < m.size(); ++k) row.push_back(m.gain_inverse(j, k));
    Li.push_back(row);
  }
  for (const auto& e : aero::free_inflow_exponents(m)) ex.push_back({{"real", e.real()}, {"imag", e.imag()}});
  nlohmann::json j{{"name", d.spec.model == model::DynamicInflowModel::PetersHe ? "Peters-He" : "Pitt-Peters"},
                   {"states", m.labels()},
                   {"M_diagonal", M},
                   {"L_inverse", Li},
                   {"drive_reference", std::vector<double>(d.equations.reference.data(),
                                                           d.equations.reference.data() + d.equations.reference.size())},
                   {"free_inflow_exponents", ex}};
  if (d.spec.model == model::DynamicInflowModel::PetersHe)
    j["harmonics"] = d.spec.harmonics, j["highest_power"] = d.spec.highest_power;
  return j;
}

nlohmann::json dynamic_inflow_json(const solve::DynamicInflowPoint& d) {
  const aero::PittPeters& m = d.model;
  auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v[0], v[1], v[2]}); };
  nlohmann::json L = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) L.push_back(vec(m.L.row(i).transpose()));
  nlohmann::json ex = nlohmann::json::array();
  for (const auto& e : m.exponents()) ex.push_back({{"real", e.real()}, {"imag", e.imag()}});
  // C(psi) = Re(C_pN e^{i pN psi}), w likewise.
  nlohmann::json pn = nlohmann::json::array();
  for (const auto& h : d.harmonics) {
    auto part = [](const Eigen::Vector3cd& v, bool imag) {
      return nlohmann::json::array({imag ? v[0].imag() : v[0].real(), imag ? v[1].imag() : v[1].real(),
                                    imag ? v[2].imag() : v[2].real()});
    };
    pn.push_back({{"order", h.order},
                  {"loads_real", part(h.loads, false)},
                  {"loads_imag", part(h.loads, true)},
                  {"states_real", part(h.states, false)},
                  {"states_imag", part(h.states, true)},
                  {"states_amplitude", {std::abs(h.states[0]), std::abs(h.states[1]), std::abs(h.states[2])}}});
  }
  return {{"model", "Pitt-Peters"},
          {"states", {"lambda_0", "lambda_1c", "lambda_1s"}},
          {"closure", model::inflow_closure_name(d.spec.closure)},
          {"closure_weights", {d.equations.thrust_weight, d.equations.moment_weight}},
          {"mass_scale", d.spec.mass_scale},
          {"trim_inflow", d.spec.steady_base ? "steady Pitt-Peters" : "momentum"},
          {"wake_skew_deg", m.chi * kDeg},
          {"V_T", m.VT},
          {"V", m.V},
          {"M_diagonal", {m.M(0, 0), m.M(1, 1), m.M(2, 2)}},
          {"L", L},
          {"free_inflow_exponents", ex},
          {"trim_states", vec(d.trim_states)},
          {"steady_states", vec(d.steady_states)},
          {"mean_loads", vec(d.mean_loads)},
          {"pn_harmonics", pn},
          {"stability_model", stability_model_json(d)}};
}
}  // namespace

int forward_flight_listing(std::ostringstream& o, const model::AnalysisCase& ac, const solve::ForwardFlightResults& r,
                           int n) {
  const model::ForwardFlightCase& ff = ac.forward;
  const double sigma = ac.rotor.solidity();
  heading(o, std::to_string(n++) + ". FORWARD FLIGHT: TRIM (" + model::trim_kind_name(ff.trim.kind) + ", " +
                 (ff.dynamic_inflow.active() && ff.dynamic_inflow.steady_base
                      ? std::string("steady Pitt-Peters inflow of the mean aerodynamic loads, DYNINF BASE PITT")
                  : ff.trim.inflow == model::InflowModel::Drees    ? "Drees linear inflow"
                  : ff.trim.inflow == model::InflowModel::None  ? "no induced inflow"
                  : ff.trim.inflow == model::InflowModel::Given ? "given uniform inflow lambda_i = " +
                                                                      fmt::format("{:.6f}", ff.trim.given_inflow)
                                                                : std::string("uniform Glauert inflow")) +
                 ")");
  o << "  strip theory: angle of attack at the " << (ff.aero.quarter_chord ? "quarter chord (no pitch-rate term)"
                                                                            : "three-quarter chord (pitch-rate terms)")
    << ", reversed flow " << (ff.aero.reverse_flow ? "modelled" : "neglected (normal-flow lift continued)")
    << ", radial drag " << (ff.aero.radial_drag ? "on" : "off") << ", apparent mass "
    << (ff.aero.noncirculatory ? "on" : "off") << ", tip loss B = " << fmt::format("{:.3f}", ff.aero.tip_loss) << "\n";
  o << "  advance ratio mu = V/(Omega R) " << fmt::format("{:.4f}", ff.advance_ratio);
  if (ff.trim.kind == model::TrimKind::Propulsive)
    o << ", C_W " << fmt::format("{:.5f}", ff.trim.weight_coefficient) << ", C_W/sigma "
      << fmt::format("{:.4f}", ff.trim.weight_coefficient / sigma) << ", f/A " << fmt::format("{:.4f}", ff.trim.flat_plate);
  else if (ff.trim.kind == model::TrimKind::WindTunnel)
    o << ", C_T target " << fmt::format("{:.5f}", ff.trim.weight_coefficient) << ", shaft angle "
      << fmt::format("{:.3f} deg", ff.trim.shaft_angle * kDeg);
  else
    o << ", controls theta0 " << fmt::format("{:.3f}", ff.trim.theta0 * kDeg) << " theta1c " << fmt::format("{:.3f}", ff.trim.theta1c * kDeg)
      << " theta1s " << fmt::format("{:.3f} deg", ff.trim.theta1s * kDeg);
  o << "\n";
  o << "  response harmonics in the trim: " << ff.response.harmonics << ", tolerance " << ff.trim.tolerance << "\n";
  if (!ff.aero.c81_file.empty())
    o << "  airfoil: C81 table " << ff.aero.c81_file << "\n           sha256 " << ff.aero.c81_sha256 << "\n";
  else
    o << "  airfoil: linear (AERO card)\n";
  if (ff.aero.airfoil_states > 0)
    o << "  airfoil states (AIRSTAT): Jones attached-flow lift at " << ff.aero.airfoil_states
      << " spanwise stations, " << 2 * ff.aero.airfoil_states << " states AIRF1.. in the stability analysis, rates x "
      << fmt::format("{:g}", ff.aero.airfoil_rate_scale) << "\n";
  for (const auto& p : r.points) {
    o << "\n  point " << p.label << ": " << p.status << "\n";
    if (!p.ok() && p.trim.history.empty()) {
      o << "  " << p.failure << "\n";
      continue;
    }
    o << "  iter        cost      |gradient|        |step|\n";
    for (const auto& h : p.trim.history)
      o << "  " << fmt::format("{:4d}", h.iteration) << "  " << fmt::format("{:12.4e}", h.cost) << "  " << fmt::format("{:12.4e}", h.gradient) << "  "
        << fmt::format("{:12.4e}", h.step) << "\n";
    o << "  " << p.trim.message << "\n";
    if (!p.corrections.empty()) {
      // DYNINF BASE PITT: a column for the steady Pitt-Peters inflow's mismatch (the moments' fixed point).
      const bool pitt = p.corrections.front().inflow_mismatch >= 0.0;
      o << "  trim corrected on the " << p.response.method << " response:\n  corr   max |trim residual|"
        << (pitt ? "   inflow mismatch (steady Pitt-Peters)" : "") << "\n";
      for (const auto& c : p.corrections) {
        o << "  " << fmt::format("{:4d}", c.iteration) << "   " << fmt::format("{:12.4e}", c.trim_residual);
        if (pitt) o << "        " << fmt::format("{:12.4e}", c.inflow_mismatch);
        o << "\n";
      }
    }
    if (p.trim_variables.size()) {
      o << "  trim variable          value\n";
      for (size_t i = 0; i < r.trim_variable_names.size(); ++i) {
        const std::string& nm = r.trim_variable_names[i];
        if (is_angle(nm))
          o << fmt::format("  {:<12} {:14.6f} deg\n", nm.c_str(), p.trim_variables[static_cast<Eigen::Index>(i)] * kDeg);
        else
          o << fmt::format("  {:<12} {:14.8f}\n", nm.c_str(), p.trim_variables[static_cast<Eigen::Index>(i)]);
      }
    }
    if (p.ok()) {
      const aero::FreeStream& fs = p.flight.stream;
      o << "  flight state: shaft angle alpha_s " << fmt::format("{:.4f} deg", p.shaft_angles[0] * kDeg) << " (lateral "
        << fmt::format("{:.4f} deg", p.shaft_angles[1] * kDeg) << "), mu_x " << fmt::format("{:.6f}", fs.mu_x) << ", mu_z "
        << fmt::format("{:.6f}", fs.inflow.lambda_free + 0.0) << " (through the disk, down), lambda induced " << fmt::format("{:.6f}", fs.inflow.lambda_induced)
        << ", total " << fmt::format("{:.6f}", fs.inflow.total()) << "\n";
    }
    if (!p.ok()) o << "  " << p.failure << "\n";
  }

  heading(o, std::to_string(n++) + ". PERIODIC RESPONSE (" + model::response_method_name(ff.response.method) + ")");
  for (const auto& p : r.points) {
    if (p.response.history.empty()) continue;
    o << "\n  point " << p.label << ": " << (p.response.converged ? "converged" : "NOT CONVERGED") << "\n";
    o << "  iter      max |R|       max |dx|\n";
    for (const auto& h : p.response.history)
      o << "  " << fmt::format("{:4d}", h.iteration) << "  " << fmt::format("{:12.4e}", h.residual) << "  " << fmt::format("{:12.4e}", h.correction)
        << "  " << h.note << "\n";
    if (ac.report_timing)
      o << fmt::format("  time: {} iterations, {:.3f} s CPU per iteration ({:.3f} s wall); point {:.3f} s CPU, stability "
                     "{:.3f} s CPU\n",
                     p.timing.response_iterations, p.timing.cpu_per_iteration(), p.timing.wall_per_iteration(),
                     p.timing.point_cpu, p.timing.stability_cpu);
    if (!p.ok() || p.tip.size() == 0) continue;
    const Eigen::MatrixXd c = tip_harmonics(p, 5);
    o << "  tip response harmonics (v/R, w/R, phi deg): value = c0 + sum (a_n cos n psi + b_n sin n psi)\n";
    o << "   n        lag a_n       lag b_n      flap a_n      flap b_n   torsion a_n   torsion b_n\n";
    for (int h = 0; h <= 5; ++h) {
      const double a0 = h == 0 ? c(0, 0) : c(0, 2 * h - 1), b0 = h == 0 ? 0.0 : c(0, 2 * h);
      const double a1 = h == 0 ? c(1, 0) : c(1, 2 * h - 1), b1 = h == 0 ? 0.0 : c(1, 2 * h);
      const double a2 = (h == 0 ? c(2, 0) : c(2, 2 * h - 1)) * kDeg, b2 = (h == 0 ? 0.0 : c(2, 2 * h)) * kDeg;
      o << fmt::format("  {:2d} {:14.6e} {:13.6e} {:13.6e} {:13.6e} {:13.6e} {:13.6e}\n", h, a0, b0, a1, b1, a2, b2);
    }
    for (const auto& ck : p.checks)
      o << "  cross-check " << ck.method << ": "
        << (ck.converged ? "max |dy| = " + fmt::format("{:.3e}", ck.max_difference) + " (max |y| = " + fmt::format("{:.3e}", ck.reference) + ", " +
                               fmt::format("{:.2e}", ck.max_difference / ck.reference) + " relative)"
                         : std::string("did not converge"))
        << "\n";
  }

  heading(o, std::to_string(n++) + ". HUB LOADS (steady, all blades, shaft axes; coefficients on rho pi R^2 (Omega R)^2 [R])");
  for (const auto& p : r.points) {
    if (!p.ok()) continue;
    o << "  point " << p.label << "\n";
    for (const auto& row : load_rows(p.loads, sigma)) {
      o << fmt::format("    {:<40} {:14.6e}\n", row.name, row.value);
    }
  }

  if (ff.hub_loads.requested) {
    heading(o, std::to_string(n++) +
                   ". VIBRATORY HUB LOADS (all blades, shaft axes, about the hub centre; rho pi R^2 (Omega R)^2 [R])");
    o << "  value = steady + sum over p of (cos pN psi, sin pN psi) parts; psi the azimuth of blade 1\n";
    for (const auto& p : r.points)
      if (p.ok() && p.hub) vibratory_hub_listing(o, p);
  }

  if (ff.stability.requested) {
    heading(o, std::to_string(n++) + ". FLOQUET STABILITY (characteristic exponents eta = ln(Lambda)/(2 pi), per rev)");
    for (const auto& p : r.points) {
      if (!p.stability) continue;
      if (p.stability->eigen_route())
        o << "  point " << p.label << "   (" << p.stability->route << ": one eigenproblem, no transition matrix)\n";
      else
        o << "  point " << p.label << "   (" << p.stability->steps
          << (p.stability->magnus ? " Magnus steps, all step doublings" : " CVODE steps")
          << (p.stability->route_note.empty() ? std::string() : "; " + p.stability->route_note) << ")\n";
      exponents_table(o, *p.stability);
    }
  }
  if (ff.dynamic_inflow.active()) {
    heading(o, std::to_string(n++) + (ff.dynamic_inflow.model == model::DynamicInflowModel::PetersHe
                                           ? ". DYNAMIC INFLOW (Pitt-Peters diagnostics; Peters-He states of the stability analysis)"
                                           : ". DYNAMIC INFLOW (Pitt-Peters states lambda_0, lambda_1c, lambda_1s of the stability analysis)"));
    o << "  M a' + L^-1 a = tau - tau_ref; perturbations about the trim's inflow (doc/theory/dynamic-inflow.md)\n";
    for (const auto& p : r.points)
      if (p.inflow) dynamic_inflow_listing(o, p);
  }
  if (ff.dynamic_inflow.active() && ff.dynamic_inflow.rotor) {
    heading(o, std::to_string(n++) + ". ROTOR INFLOW STABILITY (all " + std::to_string(ac.rotor.n_blades) +
                   " blades coupled through the inflow states: the exact closure)");
    o << "  x_k' = A_bb(psi_k) x_k + A_bw(psi_k) w,  w' = sum_k [A_wb(psi_k) x_k + D(psi_k) w] - M^-1 L^-1 w,  psi_k = psi + 2 pi k / N\n";
    for (const auto& p : r.points)
      if (p.rotor_inflow) rotor_inflow_listing(o, p);
  }
  if (r.sweep) {
    heading(o, std::to_string(n++) + ". SWEEP OF " + r.sweep_parameter + " (" + sweep_label(r.sweep_parameter) + ")");
    o << "  value       status              ";
    std::vector<std::string> columns = r.mode_labels;  // with DYNINF: the inflow states' rows too
    for (const auto& p : r.points)
      if (p.stability && p.stability->labels.size() > columns.size()) columns = p.stability->labels;
    for (const auto& m : columns) o << m << std::string(m.size() < 12 ? 12 - m.size() : 1, ' ');
    o << "   (Re eta, 1/rev)\n";
    for (const auto& p : r.points) {
      o << "  " << fmt::format("{:<10.4f}", p.value) << "  " << p.status << std::string(p.status.size() < 18 ? 18 - p.status.size() : 1, ' ');
      if (p.stability)
        for (const auto& m : p.stability->modes) o << (m.found ? fmt::format("{:11.6f} ", m.real) : std::string("         -- "));
      o << "\n";
      if (p.stability) {
        bool any = false;
        for (const auto& m : p.stability->modes) any = any || (m.real_pair && m.lower_index >= 0);
        if (any) {
          o << "  " << std::string(10, ' ') << "  " << std::string(18, ' ');
          for (const auto& m : p.stability->modes)
            o << (m.real_pair && m.lower_index >= 0 ? fmt::format("{:11.6f} ", m.lower_real) : std::string("            "));
          o << "  (lower members of real pairs)\n";
        }
      }
    }
  }
  return n;
}

std::string forward_flight_summary(const solve::ForwardFlightResults& r) {
  std::ostringstream o;
  for (const auto& p : r.points) {
    o << "  forward flight " << p.label << ": " << p.status << "\n";
    if (!p.ok()) continue;
    if (!r.trim_variable_names.empty()) {
      o << "    trim:";
      for (size_t i = 0; i < r.trim_variable_names.size(); ++i) {
        const std::string& nm = r.trim_variable_names[i];
        const double v = p.trim_variables[static_cast<Eigen::Index>(i)];
        o << (i % 3 == 0 && i > 0 ? "\n          " : "") << " " << nm << " = "
          << (is_angle(nm) ? fmt::format("{:.3f} deg", v * kDeg) : fmt::format("{:.5f}", v));
      }
    }
    o << "\n    C_T = " << fmt::format("{:.6f}", p.loads.force[2]) << ", response " << p.response.method << " in "
      << p.response.history.size() << " iterations\n";
    if (p.stability) {
      o << "    Floquet characteristic exponents (per rev):\n      mode     Re eta   frequency   damping ratio\n";
      for (const auto& m : p.stability->modes) {
        if (!m.found) continue;
        o << fmt::format("      {:<6} {:9.5f} {:11.4f} {:15.5f}\n", m.mode.c_str(), m.real, m.frequency, m.damping_ratio);
      }
    }
  }
  return o.str();
}

nlohmann::json timing_json(const solve::FlightPoint& p) {
  const auto& t = p.timing;
  return {{"response_iterations", t.response_iterations}, {"response_cpu_s", t.response_cpu},
          {"response_wall_s", t.response_wall},           {"cpu_s_per_iteration", t.cpu_per_iteration()},
          {"wall_s_per_iteration", t.wall_per_iteration()}, {"stability_cpu_s", t.stability_cpu},
          {"stability_wall_s", t.stability_wall},         {"point_cpu_s", t.point_cpu},
          {"point_wall_s", t.point_wall}};
}

void forward_flight_json(nlohmann::json& j, const model::AnalysisCase& ac, const solve::ForwardFlightResults& r,
                         const solve::FlightPoint* response_point) {
  const solve::FlightPoint* first = first_converged(r);
  const model::ForwardFlightCase& ff = ac.forward;
  if (!ff.aero.c81_file.empty()) j["airfoil_table"] = {{"path", ff.aero.c81_file}, {"sha256", ff.aero.c81_sha256}};
  auto trim_json = [&](const solve::FlightPoint& q) {
    nlohmann::json vars = nlohmann::json::object(), hist = nlohmann::json::array(), res = nlohmann::json::object();
    for (size_t i = 0; i < r.trim_variable_names.size() && q.trim_variables.size(); ++i) {
      const std::string& nm = r.trim_variable_names[i];
      const double v = q.trim_variables[static_cast<Eigen::Index>(i)];
      vars[nm] = v;
      if (is_angle(nm)) vars[nm + "_deg"] = v * kDeg;
    }
    for (size_t i = 0; i < r.trim_residual_names.size() && i < static_cast<size_t>(q.trim.residuals.size()); ++i)
      res[r.trim_residual_names[i]] = q.trim.residuals[static_cast<Eigen::Index>(i)];
    for (const auto& h : q.trim.history)
      hist.push_back({{"iteration", h.iteration}, {"cost", h.cost}, {"gradient", h.gradient}, {"step", h.step}});
    const double sigma = ac.rotor.solidity();
    nlohmann::json loads = {{"CT", q.loads.force[2]},  {"CT_sigma", q.loads.force[2] / sigma},
                            {"CH", q.loads.force[0]},  {"CY", q.loads.force[1]},
                            {"CMX", q.loads.moment[0]}, {"CMY", q.loads.moment[1]},
                            {"CQ", -q.loads.moment[2]}};
    const aero::FreeStream& fs = q.flight.stream;
    nlohmann::json state = {{"shaft_angle_deg", q.shaft_angles[0] * kDeg},
                            {"lateral_shaft_angle_deg", q.shaft_angles[1] * kDeg},
                            {"mu_x", fs.mu_x},
                            {"mu_y", fs.mu_y},
                            {"mu_z", fs.inflow.lambda_free + 0.0},
                            {"lambda_induced", fs.inflow.lambda_induced},
                            {"lambda_total", fs.inflow.total()},
                            {"theta0_deg", q.flight.controls.theta0 * kDeg},
                            {"theta1c_deg", q.flight.controls.theta1c * kDeg},
                            {"theta1s_deg", q.flight.controls.theta1s * kDeg}};
    return nlohmann::json{{"kind", model::trim_kind_name(ff.trim.kind)},
                          {"advance_ratio", q.advance_ratio},
                          {"flight_state", state},
                          {"converged", q.ok()},
                          {"variables", vars},
                          {"residuals_harmonic_balance", res},
                          {"history", hist},
                          {"hub_loads", loads}};
  };
  if (first) {
    j["trim"] = trim_json(*first);
    const solve::FlightPoint* p = response_point && response_point->ok() ? response_point : first;
    nlohmann::json resp;
    resp["method"] = p->response.method;
    resp["converged"] = p->response.converged;
    resp["advance_ratio"] = p->advance_ratio;
    resp["tolerance"] = p->response.tolerance;
    std::vector<double> az, lag, flap, tors;
    for (int k = 0; k < p->response.points(); ++k) {
      az.push_back(p->response.psi[static_cast<size_t>(k)] * kDeg);
      lag.push_back(p->tip(0, k));
      flap.push_back(p->tip(1, k));
      tors.push_back(p->tip(2, k) * kDeg);
    }
    resp["azimuth_deg"] = az;
    resp["tip"] = {{"lag", lag}, {"flap", flap}, {"torsion_deg", tors}};
    const Eigen::MatrixXd c = tip_harmonics(*p, 5);
    nlohmann::json harm;
    const char* names[3] = {"lag", "flap", "torsion_deg"};
    for (int k = 0; k < 3; ++k) {
      nlohmann::json a = nlohmann::json::array();
      const double s = k == 2 ? kDeg : 1.0;
      for (int h = 0; h <= 5; ++h)
        a.push_back({{"n", h}, {"cos", s * (h == 0 ? c(k, 0) : c(k, 2 * h - 1))}, {"sin", h == 0 ? 0.0 : s * c(k, 2 * h)}});
      harm[names[k]] = a;
    }
    resp["harmonics"] = harm;
    nlohmann::json hist = nlohmann::json::array();
    for (const auto& h : p->response.history)
      hist.push_back({{"iteration", h.iteration}, {"residual", h.residual}, {"correction", h.correction}});
    resp["history"] = hist;
    nlohmann::json checks = nlohmann::json::array();
    for (const auto& ck : p->checks)
      checks.push_back({{"method", ck.method}, {"label", ck.method}, {"converged", ck.converged},
                        {"max_difference", ck.max_difference}, {"reference", ck.reference},
                        {"relative_difference", ck.reference > 0 ? ck.max_difference / ck.reference : 0.0}});
    resp["cross_check"] = checks;
    if (ac.report_timing) resp["timing"] = timing_json(*p);
    j["response"] = resp;
    if (p->hub) j["hub_loads"] = hub_loads_json(*p->hub);
    if (p->inflow) j["dynamic_inflow"] = dynamic_inflow_json(*p->inflow);
    if (p->rotor_inflow) j["rotor_inflow"] = rotor_inflow_json(*p->rotor_inflow);
    if (first->stability)
      j["stability"] = {{"converged", true},
                        {"route", first->stability->route},
                        {"integrator", first->stability->eigen_route() ? "none"
                                       : first->stability->magnus    ? "Magnus"
                                                                     : "CVODE Adams"},
                        {"exponents", exponents_json(*first->stability)},
                        {"all", all_exponents_json(*first->stability)}};
  }
  if (r.sweep) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& q : r.points) {
      nlohmann::json e = {{"value", q.value}, {"label", q.label}, {"status", q.status}};
      if (!q.ok()) e["failure"] = q.failure;
      if (q.ok()) e["trim"] = trim_json(q);
      e["exponents"] = q.stability ? exponents_json(*q.stability) : nlohmann::json::array();
      if (q.stability) e["all"] = all_exponents_json(*q.stability);
      if (ac.report_timing) e["timing"] = timing_json(q);
      if (q.hub) e["hub_loads"] = hub_harmonics_json(*q.hub);
      if (q.inflow) e["dynamic_inflow"] = dynamic_inflow_json(*q.inflow);
      if (q.rotor_inflow) e["rotor_inflow"] = rotor_inflow_json(*q.rotor_inflow);
      pts.push_back(e);
    }
    j["sweep"] = {{"parameter", r.sweep_parameter}, {"label", sweep_label(r.sweep_parameter)}, {"points", pts}};
  }
}

std::vector<std::pair<std::string, std::string>> tip_response_csv(const std::string& name,
                                                                  const solve::ForwardFlightResults& r) {
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t k = 0; k < r.points.size(); ++k) {
    const solve::FlightPoint& p = r.points[k];
    if (!p.ok()) continue;
    std::ostringstream s;
    s << "# IMRA tip response, " << p.label << " (" << p.response.method << ")\n";
    s << "psi_deg,lag_v_over_R,flap_w_over_R,torsion_phi_deg\n";
    for (int j = 0; j < p.response.points(); ++j) {
      s << fmt::format("{:.4f},{:.10e},{:.10e},{:.10e}\n", p.response.psi[static_cast<size_t>(j)] * kDeg, p.tip(0, j),
                    p.tip(1, j), p.tip(2, j) * kDeg);
    }
    out.emplace_back(r.sweep ? name + "_tip_" + std::to_string(k) + ".csv" : name + "_tip.csv", s.str());
  }
  return out;
}

}  // namespace imra::report

namespace imra::report {

std::vector<std::pair<std::string, std::string>> hub_loads_csv(const std::string& name,
                                                               const solve::ForwardFlightResults& r) {
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t k = 0; k < r.points.size(); ++k) {
    const solve::FlightPoint& p = r.points[k];
    if (!p.ok() || !p.hub) continue;
    const solve::VibratoryHubLoads& v = *p.hub;
    std::ostringstream s;
    s << "# IMRA blade root loads (rotating frame, per blade) and hub loads (" << v.blades
      << " blades, shaft frame), " << p.label << "; coefficients on rho pi R^2 (Omega R)^2 [R]\n";
    s << "psi_deg";
    for (const char* c : kRootNames) s << ",root_" << c;
    for (const char* c : kHubNames) s << ",hub_" << c;
    s << "\n";
    for (Eigen::Index j = 0; j < v.root.cols(); ++j) {
      s << fmt::format("{:.4f}", v.psi[static_cast<size_t>(j)] * kDeg);
      for (int i = 0; i < 6; ++i) s << fmt::format(",{:.10e}", v.root(i, j));
      for (int i = 0; i < 6; ++i) s << fmt::format(",{:.10e}", v.hub(i, j));
      s << "\n";
    }
    out.emplace_back(r.sweep ? name + "_hub_" + std::to_string(k) + ".csv" : name + "_hub.csv", s.str());
  }
  return out;
}

}  // namespace imra::report
