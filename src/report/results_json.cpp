#include "report/results_json.hpp"

#include "report/basis_convergence_report.hpp"

#include "report/forward_flight_report.hpp"
#include "report/subcase_report.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "imra_config.hpp"
#include "model/nondimensional_groups.hpp"

namespace imra::report {

namespace {
using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json shape_json(const fem::BladeMesh& mesh, const Eigen::VectorXd& q) {
  json x = json::array(), v = json::array(), w = json::array(), p = json::array();
  for (int i = 0; i < mesh.n_nodes(); ++i) {
    x.push_back(mesh.nodes()[static_cast<size_t>(i)]);
    v.push_back(q[mesh.node_dof(i, fem::NodeDof::V)]);
    w.push_back(q[mesh.node_dof(i, fem::NodeDof::W)]);
    p.push_back(q[mesh.node_dof(i, fem::NodeDof::Phi)]);
  }
  return {{"x", x}, {"v", v}, {"w", w}, {"phi", p}};
}

}  // namespace

std::vector<int> reported_modes(const CaseResults& r) {
  std::vector<int> idx;
  const int n = std::min<int>(r.analysis.modes.n_print, static_cast<int>(r.modes.modes.size()));
  for (int i = 0; i < n; ++i) idx.push_back(i);
  for (int b : r.basis)
    if (std::find(idx.begin(), idx.end(), b) == idx.end()) idx.push_back(b);
  std::sort(idx.begin(), idx.end());
  return idx;
}

json results_json(const CaseResults& r) {
  const model::RotorModel& rm = r.analysis.rotor;
  json j;
  j["schema"] = kResultsSchema;
  j["imra_version"] = config::version;
  j["case"] = r.analysis.name;
  j["title"] = r.analysis.title;
  j["deck"] = {{"path", r.deck.main_file},
               {"sha256", r.deck.sha256},
               {"units", std::string(deck::unit_system_name(r.deck.units))},
               {"files", r.deck.files_read}};
  j["reference_scales"] = {{"dimensional", rm.scales.dimensional},
                           {"radius_m", rm.scales.radius},
                           {"omega_rad_s", rm.scales.omega},
                           {"mass_per_length_kg_m", rm.scales.mass_per_length}};
  json groups = json::object();
  for (const auto& g : model::nondimensional_groups(rm)) groups[g.key] = number(g.value);
  j["groups"] = groups;
  j["mesh"] = {{"n_elements", r.analysis.n_elements},
               {"n_dofs", r.modes.matrices.mesh.n_dofs()},
               {"n_free_dofs", static_cast<int>(r.modes.matrices.free_dofs.size())}};
  j["modal_analysis"] = {{"pitch_deg", r.analysis.modes.pitch * 180.0 / std::numbers::pi},
                         {"speed_ratio", r.modes.speed_ratio}};
  if (r.tuning) {
    json cards = json::array();
    for (size_t i = 0; i < r.analysis.tune.size(); ++i) {
      const auto& t = r.analysis.tune[i];
      cards.push_back({{"mode", t.mode_label},
                       {"param", model::tuned_stiffness_name(t.param)},
                       {"target_per_rev", t.target},
                       {"factor", r.tuning->factors[i]},
                       {"frequency_per_rev", number(r.tuning->frequencies[i])}});
    }
    json hist = json::array();
    for (const auto& h : r.tuning->history) hist.push_back({{"iteration", h.iteration}, {"cost", h.cost}});
    j["tuning"] = {{"converged", r.tuning->converged}, {"cards", cards}, {"history", hist}};
  }
  json modes = json::array();
  for (int i : reported_modes(r)) {
    const fem::Mode& m = r.modes.modes[static_cast<size_t>(i)];
    const bool in_basis = std::find(r.basis.begin(), r.basis.end(), i) != r.basis.end();
    modes.push_back({{"index", i},
                     {"label", m.label},
                     {"kind", fem::kind_name(m.kind)},
                     {"order", m.order},
                     {"omega_squared", m.omega_squared},
                     {"frequency_per_rev", m.frequency},
                     {"frequency_hz", rm.scales.dimensional ? number(m.frequency * rm.scales.omega / (2 * std::numbers::pi))
                                                            : json(nullptr)},
                     {"kinetic_energy_fraction",
                      {{"lag", m.kinetic_fractions[0]}, {"flap", m.kinetic_fractions[1]}, {"torsion", m.kinetic_fractions[2]},
                       {"axial", m.kinetic_fractions[3]}}},
                     {"structural_damping_ratio", m.structural_damping_ratio},
                     {"in_basis", in_basis},
                     {"shape", shape_json(r.modes.matrices.mesh, m.shape)}});
  }
  j["modes"] = modes;
  json basis = json::array();
  for (int b : r.basis) basis.push_back(r.modes.modes[static_cast<size_t>(b)].label);
  j["modal_basis"] = basis;
  if (r.fan) {
    json curves = json::array();
    for (const auto& c : r.fan->curves) {
      json f = json::array();
      for (double v : c.frequency) f.push_back(number(v));
      curves.push_back({{"label", c.label}, {"frequency_per_rev", f}});
    }
    j["fan_plot"] = {{"speed_ratio", r.fan->speed_ratio}, {"curves", curves}};
  }
  j["structural_operator"] = {{"path", model::path_name(r.analysis.structure.path)},
                              {"jacobian", model::jacobian_abbreviation(r.analysis.structure.jacobian)}};
  if (r.analysis.structure.path == model::StructuralPath::FullyImplicit)
    j["structural_operator"]["section"] = calibrated_section_json(r.analysis.rotor, r.analysis.structure, 0.0);
  if (!r.statics.empty()) {
    json st = json::array();
    auto one = [&](const solve::StaticResult& s) {
      json h = json::array();
      for (const auto& it : s.history) h.push_back({{"step", it.step}, {"iteration", it.iteration}, {"residual", it.residual}});
      json o = {{"path", s.path}, {"converged", s.converged}, {"tip", {{"v", s.tip_v}, {"w", s.tip_w}, {"phi", s.tip_phi}}},
                {"history", h}};
      if (rm.scales.dimensional)
        o["tip_dimensional"] = {{"v_m", s.tip_v * rm.scales.radius}, {"w_m", s.tip_w * rm.scales.radius},
                                {"phi_deg", s.tip_phi * 180.0 / std::numbers::pi}};
      return o;
    };
    for (const auto& sc : r.statics) {
      json c = {{"loads",
                 {{"tip_fy", sc.loads.tip_fy}, {"tip_fz", sc.loads.tip_fz}, {"tip_mx", sc.loads.tip_mx},
                  {"py", sc.loads.py}, {"pz", sc.loads.pz}, {"rotating", sc.loads.rotating}, {"steps", sc.loads.steps}}},
                {"result", one(sc.result)}};
      json others = json::array();
      for (const auto& o : sc.others) others.push_back(one(o));
      if (!sc.others.empty()) c["other_paths"] = others;
      st.push_back(c);
    }
    j["statics"] = st;
  }
  if (r.forward) forward_flight_json(j, r.analysis, *r.forward);
  if (!r.subcases.empty()) subcase_json(j, r);
  if (r.basis_check) j["basis_check"] = basis_convergence_json(*r.basis_check);
  j["status"] = !r.all_converged() ? "some sweep points failed" : "ok";
  return j;
}

}  // namespace imra::report
