#include "deck/model_builder.hpp"
#include "deck/subcase_builder.hpp"
#include "deck/choice_tables.hpp"
#include "deck/letter_case.hpp"

#include "deck/forward_flight_builder.hpp"
#include "deck/nondimensionalizer.hpp"
#include "deck/plot_request_builder.hpp"
#include "deck/structure_builder.hpp"

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>

namespace imra::deck {

namespace {

using model::AnalysisCase;

// Physical sense of each station once nondimensional (doc/user-guide.md, "What a
// blade section may be"): the torsion dof has rotary inertia, and masses and
// stiffnesses lie within the decades a double-precision eigenproblem resolves.
void check_sections(const std::vector<const Card*>& cards, const std::vector<model::Station>& st, Diagnostics& diag) {
  constexpr double kMinStiffness = 1e-8, kMaxStiffness = 1e4, kMaxAxial = 1e10, kMassDecades = 1e6;
  for (size_t i = 0; i < st.size(); ++i) {
    const Card& c = *cards[i];
    const model::SectionProperties& p = st[i].p;
    if (!(p.km_squared() > p.eg * p.eg))
      diag.error(c["KM1"].where,
                 c.describe("KM1") + " = " + c.text("KM1") + " and " + c.describe("KM2") + " = " + c.text("KM2") +
                     " violate KM1^2 + KM2^2 > EG^2 (EG = " + c.text("EG") +
                     "): the section's polar radius of gyration about the elastic axis must exceed the centre-of-"
                     "mass offset, or the torsion degree of freedom has no (or negative) rotary inertia",
                 c["KM1"].width, "a blade without torsion inertia data: give KM2 (about 0.25 CHORD for a solid "
                                 "section) and KM1 (about 0.03 CHORD)");
    auto in_range = [&](const char* f, double v, double lo, double hi, const char* scale) {
      if (v >= lo && v <= hi) return;
      std::ostringstream o;
      o << c.describe(f) << " = " << c.text(f) << " is " << v << " as " << f << " / (" << scale
        << "), outside " << lo << " .. " << hi
        << ": so far from the centrifugal stiffness (1 in these units) the eigenproblem cannot be solved in double "
           "precision";
      diag.error(c[f].where, o.str(), c[f].width);
    };
    in_range("EIFLAP", p.ei_flap, kMinStiffness, kMaxStiffness, "m0 Omega^2 R^4");
    in_range("EILAG", p.ei_lag, kMinStiffness, kMaxStiffness, "m0 Omega^2 R^4");
    in_range("GJ", p.gj, kMinStiffness, kMaxStiffness, "m0 Omega^2 R^4");
    if (c.has("EA")) in_range("EA", p.ea, kMinStiffness, kMaxAxial, "m0 Omega^2 R^2");
    in_range("MASS", p.mass, 1.0 / kMassDecades, kMassDecades, "m0");
  }
}

}  // namespace

std::optional<AnalysisCase> build_analysis_case(const Deck& deck, Diagnostics& diag) {
  const int errors_before = diag.error_count();
  AnalysisCase ac;
  ac.name = std::filesystem::path(deck.main_file).stem().string();
  if (const Card* t = deck.first("TITLE")) ac.title = t->free_text;

  const Card* rotor = deck.first("ROTOR");
  auto stations = deck.all("BLSTA");
  if (!rotor || stations.size() < 2) return std::nullopt;  // already reported by the checker
  const bool nondim = deck.units == UnitSystem::Nondim;

  Nondimensionalizer nd;
  nd.diag = &diag;
  model::RotorModel& rm = ac.rotor;
  if (nondim) {
    for (const char* f : {"RADIUS", "OMEGA"})
      if (std::abs(rotor->real(f) - 1.0) > 1e-12)
        diag.error((*rotor)[f].where,
                   rotor->describe(f) + " = " + rotor->text(f) + " but a NONDIM deck has " + f + " = 1.0",
                   (*rotor)[f].width);
    rm.scales.dimensional = false;
  } else {
    nd.R = rotor->real("RADIUS");
    nd.W = rotor->real("OMEGA");
    rm.scales.radius = nd.R;
    rm.scales.omega = nd.W;
  }
  const double root_offset_si = rotor->real("ROOTOFF");
  const double radius_si = nondim ? 1.0 : nd.R;
  if (!(root_offset_si < radius_si))
    diag.error((*rotor)["ROOTOFF"].where,
               rotor->describe("ROOTOFF") + " = " + rotor->text("ROOTOFF") + " violates ROOTOFF < RADIUS",
               (*rotor)["ROOTOFF"].width);

  // Stations: strictly increasing and covering the flexible span.
  for (size_t i = 1; i < stations.size(); ++i) {
    const Card& c = *stations[i];
    const Card& p = *stations[i - 1];
    if (!(c.real("X") > p.real("X")))
      diag.error(c["X"].where,
                 c.describe("X") + " = " + c.text("X") + " is not greater than the previous station's X = " +
                     p.text("X") + " (" + p.where.str() + "): stations must increase strictly",
                 c["X"].width);
  }
  const double tol = 1e-9 * radius_si;
  const bool ordered = diag.error_count() == errors_before;
  if (ordered && stations.front()->real("X") > root_offset_si + tol)
    diag.error((*stations.front())["X"].where,
               "first BLSTA station X = " + stations.front()->text("X") +
                   " starts outboard of the blade root ROOTOFF = " + rotor->text("ROOTOFF") +
                   ": stations must cover the flexible span",
               (*stations.front())["X"].width);
  if (ordered && stations.back()->real("X") < radius_si - tol)
    diag.error((*stations.back())["X"].where,
               "last BLSTA station X = " + stations.back()->text("X") + " ends inboard of the tip RADIUS = " +
                   rotor->text("RADIUS") + ": stations must cover the flexible span",
               (*stations.back())["X"].width);

  // Reference mass per length m0.
  if (!nondim) {
    if (rotor->has("MREF")) {
      nd.m0 = rotor->real("MREF");
    } else {
      // mean mass per length over the flexible span (trapezoids on the stations)
      double a = root_offset_si, b = radius_si, s = 0.0;
      for (size_t i = 1; i < stations.size(); ++i) {
        double x0 = std::max(a, stations[i - 1]->real("X")), x1 = std::min(b, stations[i]->real("X"));
        if (x1 <= x0) continue;
        auto mass_at = [&](double x) {
          double xa = stations[i - 1]->real("X"), xb = stations[i]->real("X");
          double t = (x - xa) / (xb - xa);
          return stations[i - 1]->real("MASS") + t * (stations[i]->real("MASS") - stations[i - 1]->real("MASS"));
        };
        s += 0.5 * (mass_at(x0) + mass_at(x1)) * (x1 - x0);
      }
      nd.m0 = s > 0 ? s / (b - a) : 1.0;
    }
    if (!std::isfinite(nd.m0) || !(nd.m0 > 0))
      diag.error(rotor->has("MREF") ? (*rotor)["MREF"].where : (*stations.front())["MASS"].where,
                 "the reference mass per length m0 (" +
                     std::string(rotor->has("MREF") ? "ROTOR MREF" : "the mean of the BLSTA MASS values") +
                     ") is not a finite positive number",
                 rotor->has("MREF") ? (*rotor)["MREF"].width : (*stations.front())["MASS"].width);
    rm.scales.mass_per_length = nd.m0;
  }
  if (diag.error_count() > errors_before) return std::nullopt;

  rm.n_blades = static_cast<int>(rotor->integer("NBLADE"));
  rm.root_offset = nd(*rotor, "ROOTOFF");
  rm.precone = rotor->real("PRECONE");

  std::vector<model::Station> st;
  for (const Card* c : stations) {
    model::Station s;
    s.x = nd(*c, "X");
    s.p.mass = nd(*c, "MASS");
    s.p.ei_flap = nd(*c, "EIFLAP");
    s.p.ei_lag = nd(*c, "EILAG");
    s.p.gj = nd(*c, "GJ");
    s.p.ea = c->has("EA") ? nd(*c, "EA") : 0.0;
    s.p.km1 = nd(*c, "KM1");
    s.p.km2 = nd(*c, "KM2");
    s.p.eg = nd(*c, "EG");
    s.p.xa = nd(*c, "XA");
    s.p.chord = nd(*c, "CHORD");
    s.p.twist = c->real("TWIST");
    st.push_back(s);
  }
  check_sections(stations, st, diag);
  if (diag.error_count() > errors_before) return std::nullopt;
  rm.blade = model::BladeProperties(std::move(st));

  if (const Card* r = deck.first("ROOT")) {
    rm.root.type = choose(*r, root_type_choices());
    rm.root.k_flap = nd(*r, "KFLAP");
    rm.root.c_flap = nd(*r, "CFLAP");
    rm.root.k_lag = nd(*r, "KLAG");
    rm.root.c_lag = nd(*r, "CLAG");
    if (r->has("KPITCH")) rm.root.k_pitch = nd(*r, "KPITCH");
    if (rm.root.type == model::RootType::Hingeless)
      for (const char* f : {"KFLAP", "CFLAP", "KLAG", "CLAG"})
        if ((*r)[f].given)
          diag.warning((*r)[f].where, r->describe(f) + " is ignored for a CLAMPED (hingeless) root", (*r)[f].width);
  }

  for (const Card* c : deck.all("CONM")) {
    model::ConcentratedMass m{nd(*c, "X"), nd(*c, "MASS"), nd(*c, "IX")};
    if (m.x < rm.root_offset - 1e-12 || m.x > 1.0 + 1e-12)
      diag.error((*c)["X"].where, c->describe("X") + " = " + c->text("X") + " is outside the flexible span",
                 (*c)["X"].width);
    rm.masses.push_back(m);
  }
  if (const Card* d = deck.first("DAMP"))
    rm.damping = {d->real("GFLAP"), d->real("GLAG"), d->real("GTORS")};

  const Card* aero = deck.first("AERO");
  if (aero) rm.airfoil = {aero->real("A"), aero->real("CD0"), aero->real("CM0")};
  const bool has_lock = aero && aero->has("LOCK");
  const bool has_rho = rotor->has("RHO");
  if (has_lock && has_rho)
    diag.error((*aero)["LOCK"].where,
               aero->describe("LOCK") + " and " + rotor->describe("RHO") +
                   " are both given; give one of them (LOCK derives RHO)",
               (*aero)["LOCK"].width);
  else if (has_lock && !(rm.reference_chord() > 0))
    diag.error((*aero)["LOCK"].where,
               aero->describe("LOCK") + " derives the air density from the chord at 0.75 R, which is 0: give "
                                        "BLSTA CHORD",
               (*aero)["LOCK"].width);
  if (diag.error_count() > errors_before) return std::nullopt;
  // Neither RHO nor LOCK: a blade in vacuum (modes and statics need no air; the
  // forward-flight builder asks for it).
  if (has_rho) {
    rm.air_density = nd(*rotor, "RHO");
  } else if (has_lock) {
    rm.air_density = aero->real("LOCK") * rm.blade_inertia() / (rm.airfoil.lift_slope * rm.reference_chord());
  }

  if (const Card* f = deck.first("FLIGHT")) {
    rm.flight.advance_ratio = f->real("MU");
    if (f->has("CT")) rm.flight.thrust_coefficient = f->real("CT");
  }

  if (const Card* m = deck.first("MESH")) ac.n_elements = static_cast<int>(m->integer("NELEM"));
  if (const Card* t = deck.first("THREADS")) ac.threads = static_cast<int>(t->integer("N"));
  if (const Card* m = deck.first("MODES")) {
    ac.modes.n_lag = static_cast<int>(m->integer("NLAG"));
    ac.modes.n_flap = static_cast<int>(m->integer("NFLAP"));
    ac.modes.n_torsion = static_cast<int>(m->integer("NTORS"));
    ac.modes.pitch = m->real("PITCH");
    ac.modes.n_print = static_cast<int>(m->integer("NPRINT"));
    ac.modes.check = m->text("CHECK") == "YES";
    ac.modes.check_add = static_cast<int>(m->integer("CHKADD"));
    ac.modes.check_tolerance = m->real("CHKTOL");
  }
  if (const Card* f = deck.first("FANPLOT")) {
    ac.fan.requested = true;
    ac.fan.speed_min = f->real("OMIN");
    ac.fan.speed_max = f->real("OMAX");
    ac.fan.steps = static_cast<int>(f->integer("NSTEP"));
    if (!(ac.fan.speed_max > ac.fan.speed_min))
      diag.error((*f)["OMAX"].where, f->describe("OMAX") + " = " + f->text("OMAX") + " violates OMAX > OMIN",
                 (*f)["OMAX"].width);
  }

  static const std::regex label_re("^(LAG|FLAP|TORS)([1-9][0-9]?)$");
  std::vector<std::pair<std::string, const Card*>> seen_params;
  for (const Card* t : deck.all("TUNE")) {
    model::TuneTarget tt;
    tt.mode_label = upper(t->text("MODE"));
    if (!std::regex_match(tt.mode_label, label_re))
      diag.error((*t)["MODE"].where,
                 t->describe("MODE") + " = '" + t->text("MODE") + "' is not a mode label (LAG<n>, FLAP<n>, TORS<n>)",
                 (*t)["MODE"].width);
    const std::string& p = t->text("PARAM");
    tt.param = choose(*t, tuned_stiffness_choices());
    tt.target = t->real("TARGET");
    for (auto& [q, prev] : seen_params)
      if (q == p)
        diag.error((*t)["PARAM"].where,
                   t->describe("PARAM") + " = " + p + " is already tuned by the TUNE card at " + prev->where.str() +
                       ": each stiffness can be tuned by one card",
                   (*t)["PARAM"].width);
    seen_params.emplace_back(p, t);
    ac.tune.push_back(tt);
  }
  build_plot_requests(deck, ac, diag);
  build_structural_options(deck, nd, ac, diag);
  build_forward_flight(deck, nd, ac, diag);
  build_subcases(deck, ac, diag);
  if (const Card* m = deck.first("MODES"); m && ac.modes.check && !ac.forward.stability.requested)
    diag.warning((*m)["CHECK"].where,
                 m->describe("CHECK") + " = YES checks the Floquet exponents; without a FLOQUET card there is "
                 "nothing to check",
                 (*m)["CHECK"].width);
  if (diag.error_count() > errors_before) return std::nullopt;
  return ac;
}

}  // namespace imra::deck
