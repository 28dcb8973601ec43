#include "report/subcase_report.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <fmt/format.h>

#include "report/forward_flight_report.hpp"
#include "structure/section_calibration.hpp"

namespace imra::report {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

// Chordwise and normal extent of a section's patches.
std::pair<double, double> extent(const structure::CrossSection& g) {
  double y0 = 1e300, y1 = -1e300, z0 = 1e300, z1 = -1e300;
  auto add = [&](double y, double z) { y0 = std::min(y0, y), y1 = std::max(y1, y), z0 = std::min(z0, z), z1 = std::max(z1, z); };
  for (const auto& patch : g.patches()) {
    if (const auto* r = std::get_if<structure::RectanglePatch>(&patch.shape)) {
      add(r->y_min, r->z_min), add(r->y_max, r->z_max);
    } else {
      for (const auto& v : std::get<structure::PolygonPatch>(patch.shape).vertices) add(v.y, v.z);
    }
  }
  return {y1 - y0, z1 - z0};
}

void heading(std::ostringstream& o, const std::string& h) { o << "\n" << h << "\n" << std::string(h.size(), '=') << "\n"; }

std::string configuration(const model::Subcase& s) {
  const auto& so = s.structure;
  std::string t = std::string(model::path_name(so.path)) + " path";
  if (so.path == model::StructuralPath::FullyImplicit) {
    const char* shapes[] = {"solid rectangle", "solid ellipse", "thin-walled box"};
    t += ", " + std::string(shapes[static_cast<int>(so.section.shape)]);
    if (so.section.composite) t += fmt::format(", composite, ply {:.1f} deg", so.section.ply_angle * kDeg);
    t += so.section.warping ? ", warping on" : ", no warping";
    t += so.section.shear_table ? ", tabulated shear law" : ", linear shear law";
  }
  return t;
}
}  // namespace

nlohmann::json calibrated_section_json(const model::RotorModel& rotor, const model::StructuralOptions& so, double x) {
  if (so.path != model::StructuralPath::FullyImplicit) return nlohmann::json::object();
  const model::SectionProperties p = rotor.blade.at(x);
  const structure::StationStiffness k{p.ei_flap, p.ei_lag, p.gj};
  const model::SectionChoice& c = so.section;
  nlohmann::json j = {{"station_x", x}, {"chord", p.chord}};
  // The calibration the structural operator does (structure/section_calibration.hpp). A run
  // reaches the listing only once its operator was built, so this cannot fail there; a results
  // object put together otherwise (a blade without stiffness) is reported, not thrown.
  structure::CalibratedSection cs;
  try {
    cs = structure::calibrated_section(p, c, rotor.extensible);
  } catch (const std::invalid_argument& e) {
    j["error"] = e.what();
    return j;
  }
  const structure::SectionModel& s = cs.section;
  const structure::SectionStiffness st = s.stiffness();
  if (cs.box) {
    j["kind"] = c.composite ? "composite thin-walled box" : "isotropic thin-walled box";
    j["width_over_chord"] = cs.box->c / p.chord;
    j["height_over_chord"] = cs.box->h / p.chord;
    j["t1_over_chord"] = cs.box->t1 / p.chord;
    j["t2_over_chord"] = cs.box->t2 / p.chord;
    j["moduli_scale_axial"] = cs.scale_axial;
    j["moduli_scale_shear"] = cs.scale_shear;
    j["ply_angle_deg"] = c.ply_angle * kDeg;
    // Eq. 63 (re-derived, structure/warping.hpp) on the box's wall mid-lines, whether or not warping is on.
    j["eq63_beta"] = *cs.box_formula_beta;
  } else {
    j["kind"] = c.shape == model::SectionChoice::Shape::Rectangle ? "solid rectangle" : "solid ellipse";
    const auto [w, h] = extent(s.geometry());
    j["width_over_chord"] = w / p.chord;
    j["height_over_chord"] = h / p.chord;
  }
  j["warping"] = c.warping;
  j["warping_beta"] = s.warping_beta();
  j["shear_law"] = c.shear_table ? "tabulated" : "linear";
  j["gj_with_warping"] = structure::torsion_stiffness(s);
  j["stiffness"] = {{"ei_flap", st.ei_flap},         {"ei_lag", st.ei_lag},
                    {"gj", st.gj},                   {"ea", st.ea},
                    {"ei_lag_torsion", st.ei_lag_torsion}, {"ei_flap_torsion", st.ei_flap_torsion}};
  j["station_stiffness"] = {{"ei_flap", k.ei_flap}, {"ei_lag", k.ei_lag}, {"gj", k.gj}};
  return j;
}

void calibrated_section_listing(std::ostringstream& o, const nlohmann::json& sec, const model::StructuralOptions& so,
                                const std::string& in) {
  if (sec.empty()) {
    o << in << "no section integrated on the " << model::path_name(so.path) << " path\n";
    return;
  }
  if (sec.contains("error")) {
    o << in << "no calibrated section at the root station: " << sec["error"].get<std::string>() << "\n";
    return;
  }
  o << in << "calibrated section at the root station (x/R = 0), as integrated by the fully implicit path:\n";
  o << in << "  " << sec["kind"].get<std::string>() << ", width " << fmt::format("{:.5f}", sec["width_over_chord"].get<double>())
    << " chord, height " << fmt::format("{:.5f}", sec["height_over_chord"].get<double>()) << " chord";
  if (sec.contains("t1_over_chord"))
    o << ", walls t1 " << fmt::format("{:.4f}", sec["t1_over_chord"].get<double>()) << " t2 "
      << fmt::format("{:.4f}", sec["t2_over_chord"].get<double>()) << " chord\n" << in << "  moduli scaled: axial x "
      << fmt::format("{:.6g}", sec["moduli_scale_axial"].get<double>()) << ", shear x "
      << fmt::format("{:.6g}", sec["moduli_scale_shear"].get<double>()) << "; Eq. 63 beta = "
      << fmt::format("{:.6f}", sec["eq63_beta"].get<double>());
  o << "\n" << in << "  warping " << (so.section.warping ? "on" : "off") << ", beta used = "
    << fmt::format("{:.6f}", sec["warping_beta"].get<double>())
    << (so.section.warping ? (so.section.warping_beta ? " (SECTION BETA)" : " (Eq. 63)") : "") << "; shear law "
    << sec["shear_law"].get<std::string>() << "\n";
  const auto& st = sec["stiffness"];
  const auto& k = sec["station_stiffness"];
  o << in << "  linear-theory stiffness of the section (warping term not included), nondimensional:\n"
    << in << "                                             section          station          section/station\n";
  for (const char* q : {"ei_flap", "ei_lag", "gj"})
    o << in << fmt::format("  {:<42} {:14.6e}   {:14.6e}   {:.8f}\n", q, st[q].get<double>(), k[q].get<double>(),
                           st[q].get<double>() / k[q].get<double>());
  if (so.section.warping)
    o << in << fmt::format("  {:<42} {:14.6e}   {:14.6e}   {:.8f}\n", "gj with warping (d torque / d twist rate)",
                           sec["gj_with_warping"].get<double>(), k["gj"].get<double>(),
                           sec["gj_with_warping"].get<double>() / k["gj"].get<double>());
  o << in << fmt::format("  {:<42} {:14.6e}\n", "ea", st["ea"].get<double>()) << in
    << fmt::format("  {:<42} {:14.6e}\n", "ei_lag_torsion (coupling)", st["ei_lag_torsion"].get<double>()) << in
    << fmt::format("  {:<42} {:14.6e}\n", "ei_flap_torsion (coupling)", st["ei_flap_torsion"].get<double>());
}

int subcase_listing(std::ostringstream& o, const CaseResults& r, int n) {
  const double root_x = 0.0;
  for (const auto& sr : r.subcases) {
    const model::Subcase& s = sr.subcase;
    heading(o, std::to_string(n++) + ". SUBCASE " + std::to_string(s.id) + ": " + s.label + " (" + configuration(s) + ")");
    calibrated_section_listing(o, calibrated_section_json(r.analysis.rotor, s.structure, root_x), s.structure, "    ");
    if (r.analysis.report_timing) {
      o << "  CPU time (std::clock, the process; wall in brackets), seconds:\n";
      o << "    point            QL its   per iteration        response          stability          point\n";
      for (const auto& p : sr.forward.points) {
        const auto& t = p.timing;
        o << fmt::format("    {:<16} {:6d}   {:7.3f} [{:7.3f}]   {:7.3f} [{:7.3f}]  {:7.3f} [{:7.3f}]  {:7.3f} [{:7.3f}]\n",
                         p.label.c_str(), t.response_iterations, t.cpu_per_iteration(), t.wall_per_iteration(),
                         t.response_cpu, t.response_wall, t.stability_cpu, t.stability_wall, t.point_cpu, t.point_wall);
      }
      o << fmt::format("    subcase total: {:.3f} s CPU [{:.3f} s wall]\n", sr.cpu_seconds, sr.wall_seconds);
    }
    model::AnalysisCase one = r.analysis;
    one.structure = s.structure;
    n = forward_flight_listing(o, one, sr.forward, n);
  }
  return n;
}

std::string subcase_summary(const CaseResults& r) {
  std::string out;
  for (const auto& sr : r.subcases) {
    out += "  subcase " + std::to_string(sr.subcase.id) + " (" + sr.subcase.label + "): " + configuration(sr.subcase) +
           (r.analysis.report_timing ? fmt::format(", {:.2f} s CPU", sr.cpu_seconds) : std::string()) + "\n";
    out += forward_flight_summary(sr.forward);
  }
  return out;
}

void subcase_json(nlohmann::json& j, const CaseResults& r) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& sr : r.subcases) {
    const model::Subcase& s = sr.subcase;
    const auto& c = s.structure.section;
    nlohmann::json e = {{"id", s.id},
                        {"label", s.label},
                        {"case", s.label},
                        {"path", model::path_name(s.structure.path)},
                        {"ply_angle_deg", c.ply_angle * kDeg},
                        {"warping", c.warping},
                        {"shear_law", c.shear_table ? "tabulated" : "linear"},
                        {"section", calibrated_section_json(r.analysis.rotor, s.structure, 0.0)}};
    if (r.analysis.report_timing) e["cpu_s"] = sr.cpu_seconds, e["wall_s"] = sr.wall_seconds;
    model::AnalysisCase one = r.analysis;
    one.structure = s.structure;
    // "response": the last converged point's (with a sweep: the highest value, e.g. Fig. 2's mu = 0.4).
    const solve::FlightPoint* last = nullptr;
    for (const auto& p : sr.forward.points)
      if (p.ok()) last = &p;
    forward_flight_json(e, one, sr.forward, last);
    if (r.analysis.report_timing) {
      nlohmann::json timing = nlohmann::json::array();
      for (const auto& p : sr.forward.points) {
        nlohmann::json t = timing_json(p);
        t["label"] = p.label;
        timing.push_back(t);
      }
      e["timing"] = timing;
    }
    e["status"] = sr.forward.all_converged() ? "ok" : "some points failed";
    a.push_back(e);
  }
  j["subcases"] = a;
}

}  // namespace imra::report
