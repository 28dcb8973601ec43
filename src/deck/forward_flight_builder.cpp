#include "deck/forward_flight_builder.hpp"
#include "deck/choice_tables.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "aero/airfoil_table.hpp"
#include "deck/content_hash.hpp"
#include "deck/deck_reader.hpp"
#include "deck/regular_file.hpp"
#include "aero/inflow.hpp"

namespace imra::deck {

namespace {
constexpr int kMaxSweepPoints = 200;  // doc/deck-reference.md, SWEEP
}  // namespace

void build_forward_flight(const Deck& deck, const Nondimensionalizer& nd, model::AnalysisCase& ac, Diagnostics& diag) {
  model::ForwardFlightCase& ff = ac.forward;
  const Card* trim = deck.first("TRIM");
  auto unused_without_trim = [&](const char* name) {
    if (const Card* c = deck.first(name); c && !trim)
      diag.error(c->where, std::string(name) + " needs a TRIM card (it belongs to the forward-flight analysis)",
                 static_cast<int>(std::string(name).size()));
  };
  for (const char* n : {"CONTROL", "PERIOD", "FLOQUET", "AIRFOIL", "SWEEP", "HUBLOAD", "DYNINF", "AIRSTAT"})
    unused_without_trim(n);
  if (!trim) return;
  ff.requested = true;
  const Card* flight = deck.first("FLIGHT");
  ff.advance_ratio = flight ? flight->real("MU") : 0.0;

  model::TrimSpec& t = ff.trim;
  t.kind = choose(*trim, trim_kind_choices());
  t.target = choose(*trim, trim_target_choices());
  t.inflow = choose(*trim, inflow_choices());
  if (trim->has("LAMBDA")) t.given_inflow = trim->real("LAMBDA");
  if (trim->has("LAMBDA") && t.inflow != model::InflowModel::Given)
    diag.warning((*trim)["LAMBDA"].where, trim->describe("LAMBDA") + " is used with INFLOW = GIVEN only",
                 (*trim)["LAMBDA"].width);
  if (!trim->has("LAMBDA") && t.inflow == model::InflowModel::Given)
    diag.error((*trim)["LAMBDA"].where, trim->describe("LAMBDA") + " is required with INFLOW = GIVEN (the uniform "
               "induced inflow lambda_i / (Omega R))", (*trim)["LAMBDA"].width);
  t.flat_plate = trim->real("FLATPL");
  t.x_cg = nd(*trim, "XCG");
  t.h_cg = nd(*trim, "HCG");
  t.shaft_angle = trim->real("ALPHAS");
  t.lateral_angle = trim->real("PHIS");
  t.tolerance = trim->real("TOL");
  t.max_iterations = static_cast<int>(trim->integer("MAXIT"));
  const bool needs_ct = t.kind != model::TrimKind::Prescribed;
  if (needs_ct && (!flight || !flight->has("CT")))
    diag.error(flight ? (*flight)["CT"].where : trim->where,
               std::string("TRIM KIND = ") + trim->text("KIND") + " needs the thrust (weight) coefficient: FLIGHT field 3 (CT)",
               flight ? (*flight)["CT"].width : 4);
  if (flight && flight->has("CT")) t.weight_coefficient = flight->real("CT");
  if ((t.inflow == model::InflowModel::None || t.inflow == model::InflowModel::Given) &&
      t.kind != model::TrimKind::Prescribed)
    diag.error((*trim)["INFLOW"].where, trim->describe("INFLOW") + " = " + trim->text("INFLOW") + " is for KIND = PRESCR only",
               (*trim)["INFLOW"].width);
  if (const Card* c = deck.first("CONTROL")) {
    t.theta0 = c->real("THETA0");
    t.theta1c = c->real("THETA1C");
    t.theta1s = c->real("THETA1S");
  } else if (t.kind == model::TrimKind::Prescribed) {
    diag.error(trim->where, "TRIM KIND = PRESCR needs a CONTROL card with the prescribed pitch", 4);
  }
  // Momentum inflow in hover at prescribed pitch: lambda_i^2 = C_T / 2 has no positive root
  // and a singular derivative when the blade makes no thrust at zero inflow
  // (doc/theory/inflow.md, "Prescribed controls in hover").
  if (t.kind == model::TrimKind::Prescribed &&
      (t.inflow == model::InflowModel::Uniform || t.inflow == model::InflowModel::Drees) && ff.advance_ratio == 0.0 &&
      !(aero::blade_element_thrust_at_zero_inflow(ac.rotor, t.theta0) > 0.0))
    diag.warning(trim->where,
                 "TRIM KIND = PRESCR in hover solves the inflow from the thrust, but the prescribed pitch makes no "
                 "thrust at zero inflow (blade-element estimate C_T <= 0): the inflow equation is singular (use "
                 "INFLOW NONE or GIVEN, or a positive collective)",
                 4);

  if (const Card* r = deck.first("PERIOD")) {
    ff.response.method = choose(*r, response_method_choices());
    ff.response.harmonics = static_cast<int>(r->integer("NHARM"));
    ff.response.azimuths = static_cast<int>(r->integer("NPSI"));
    ff.response.tolerance = r->real("TOL");
    ff.response.max_iterations = static_cast<int>(r->integer("MAXIT"));
    ff.response.cross_check = r->text("CHECK") == "YES";
    ff.response.max_revolutions = static_cast<int>(r->integer("MAXREV"));
    if (ff.response.azimuths <= 2 * ff.response.harmonics)
      diag.error((*r)["NPSI"].where,
                 r->describe("NPSI") + " = " + r->text("NPSI") + " violates NPSI > 2 NHARM (the response's harmonics)",
                 (*r)["NPSI"].width);
  }
  if (const Card* h = deck.first("HUBLOAD")) {
    ff.hub_loads.requested = true;
    ff.hub_loads.multiples = static_cast<int>(h->integer("NPMAX"));
    // The grid of N azimuths resolves harmonics up to (N - 1) / 2 (doc/theory/vibratory-hub-loads.md).
    const int highest = ff.hub_loads.multiples * ac.rotor.n_blades, resolved = (ff.response.azimuths - 1) / 2;
    if (highest > resolved)
      diag.error((*h)["NPMAX"].where,
                 h->describe("NPMAX") + " = " + h->text("NPMAX") + " asks for the " + std::to_string(highest) +
                     "/rev hub loads (" + std::to_string(ac.rotor.n_blades) + " blades); the " +
                     std::to_string(ff.response.azimuths) + " azimuths of the response (PERIOD NPSI) resolve up to " +
                     std::to_string(resolved) + "/rev",
                 (*h)["NPMAX"].width);
  }
  if (const Card* f = deck.first("FLOQUET")) {
    ff.stability.requested = true;
    ff.stability.tolerance = f->real("TOL");
    ff.stability.route = choose(*f, stability_route_choices());
    ff.stability.magnus = f->text("INTEGRATOR") == "MAGNUS";
  }
  if (const Card* d = deck.first("DYNINF")) {
    model::DynamicInflowSpec& di = ff.dynamic_inflow;
    di.model = choose(*d, dynamic_inflow_choices());
    di.closure = choose(*d, inflow_closure_choices());
    di.mass_scale = d->real("MSCALE");
    di.steady_base = d->text("BASE") != "MOMENT";
    di.rotor = d->text("ROTOR") == "YES";
    di.harmonics = static_cast<int>(d->integer("HARMS"));
    di.highest_power = static_cast<int>(d->integer("POWER"));
    if (di.active() && di.closure == model::InflowClosure::Differential && ac.rotor.n_blades % 2 != 0)
      diag.error((*d)["CLOSURE"].where,
                 d->describe("CLOSURE") + " = DIFFER needs an even number of blades (the rotor has " +
                     std::to_string(ac.rotor.n_blades) + "): an odd rotor has no differential group",
                 (*d)["CLOSURE"].width);
    for (const char* f : {"HARMS", "POWER"})
      if (di.model != model::DynamicInflowModel::PetersHe && (*d)[f].given)
        diag.warning((*d)[f].where,
                     d->describe(f) + " is a Peters-He truncation: it is ignored with MODEL = " + d->text("MODEL"),
                     (*d)[f].width);
    // Harmonic m's lowest shape is phi_(m+1)^m, of power r^m (doc/theory/peters-he-inflow.md).
    if (di.model == model::DynamicInflowModel::PetersHe && di.harmonics > di.highest_power)
      diag.error((*d)["HARMS"].where,
                 d->describe("HARMS") + " = " + std::to_string(di.harmonics) + " is above " + d->describe("POWER") +
                     " = " + std::to_string(di.highest_power) +
                     ": harmonic m has no radial shape below the power r^m (expected HARMS <= POWER)",
                 (*d)["HARMS"].width);
    if (di.active() && di.rotor && !deck.first("FLOQUET"))
      diag.warning((*d)["ROTOR"].where, d->describe("ROTOR") + " = YES needs the FLOQUET card; no exponents are computed",
                   (*d)["ROTOR"].width);
    // The inflow states are perturbations of momentum inflow: V, the mass-flow parameter, needs it
    // (doc/theory/dynamic-inflow.md).
    if (di.active() && t.inflow != model::InflowModel::Uniform && t.inflow != model::InflowModel::Drees)
      diag.error((*d)["MODEL"].where,
                 d->describe("MODEL") + " = " + d->text("MODEL") +
                     " needs momentum inflow (TRIM INFLOW = UNIFORM or DREES), not INFLOW = " +
                     trim->text("INFLOW") + ": the inflow states are perturbations of the momentum inflow",
                 (*d)["MODEL"].width);
    if (di.active() && di.steady_base && t.inflow == model::InflowModel::Drees)
      diag.warning((*d)["BASE"].where,
                   d->describe("BASE") + " = PITT: the trim flies on the steady Pitt-Peters inflow, which replaces the "
                       "TRIM card's DREES distribution (BASE MOMENT keeps it)",
                   (*d)["BASE"].width);
    if (di.active() && !di.steady_base && !deck.first("FLOQUET"))
      diag.warning((*d)["MODEL"].where,
                   d->describe("MODEL") + " = " + d->text("MODEL") +
                       " with BASE MOMENT acts on the stability analysis only, and the deck "
                       "has no FLOQUET card",
                   (*d)["MODEL"].width);
  }
  if (const Card* a = deck.first("AIRSTAT")) {
    if (a->text("MODEL") == "JONES") {
      ff.aero.airfoil_states = static_cast<int>(a->integer("NSTA"));
      ff.aero.airfoil_rate_scale = a->real("RATE");
      ff.aero.airfoil_states_in_response = a->text("RESPONSE") == "YES";
      if (ff.aero.airfoil_states_in_response && ff.response.method != model::ResponseMethod::Quasilinearization)
        diag.error((*a)["RESPONSE"].where,
                   a->describe("RESPONSE") + " = YES needs PERIOD METHOD = QL (the first-order state form carries the "
                       "airfoil states; harmonic balance and time integration do not), not " +
                       model::response_method_name(ff.response.method),
                   (*a)["RESPONSE"].width);
      if (ff.aero.airfoil_states_in_response && ff.response.cross_check)
        diag.error((*a)["RESPONSE"].where,
                   a->describe("RESPONSE") + " = YES cannot be cross-checked by PERIOD CHECK = YES (the other two "
                       "methods carry no airfoil states)",
                   (*a)["RESPONSE"].width);
      if (!ff.aero.airfoil_states_in_response && !deck.first("FLOQUET"))
        diag.warning((*a)["MODEL"].where,
                     a->describe("MODEL") + " = JONES acts on the stability analysis only, and the deck has no FLOQUET card",
                     (*a)["MODEL"].width);
    }
  }
  if (const Card* a = deck.first("AIRFOIL")) {
    ff.aero.tip_loss = a->real("TIPLOSS");
    ff.aero.tip_mach = a->real("MTIP");
    ff.aero.noncirculatory = a->text("NONCIRC") != "NO";
    ff.aero.quarter_chord = a->text("AOAPT") == "C14";
    ff.aero.reverse_flow = a->text("REVFLOW") != "NO";
    ff.aero.radial_drag = a->text("RADDRAG") == "YES";
    if (a->has("FILE")) {
      // Relative to the file that names it (an INCLUDEd file in a subfolder), never the working folder.
      const FieldValue& fv = (*a)["FILE"];
      ff.aero.c81_file = fv.where.resolve(a->text("FILE"));
      const FileBytes table = read_regular_file(ff.aero.c81_file, kMaxDeckFileBytes);
      if (!table.ok) {
        diag.error(fv.where, a->describe("FILE") + ": cannot read the C81 table '" + ff.aero.c81_file + "': " + table.why,
                   fv.width);
      } else {
        ff.aero.c81_sha256 = sha256_hex(table.bytes);
        try {
          ff.aero.table =
              std::make_shared<const aero::AirfoilTable>(aero::AirfoilTable::parse_c81(table.bytes, ff.aero.c81_file));
          // MTIP = 0 reads every section at Mach 0: a warning only where the table has a
          // Mach dependence to lose (more than one Mach number).
          if (ff.aero.tip_mach == 0.0 && ff.aero.table->mach_count() > 1)
            diag.warning((*a)["MTIP"].where,
                         a->describe("MTIP") + " is 0: the table (" + std::to_string(ff.aero.table->mach_count()) +
                             " Mach numbers) is read at Mach 0 everywhere",
                         (*a)["MTIP"].width);
        } catch (const aero::AirfoilTableError& e) {
          diag.error(fv.where, a->describe("FILE") + ": the C81 table cannot be used:\n" + e.what(), fv.width);
        }
      }
    }
  }
  if (const Card* s = deck.first("SWEEP")) {
    model::SweepSpec sw;
    sw.parameter = choose(*s, sweep_parameter_choices());
    if (sw.parameter == model::SweepParameter::Path) {
      sw.labels = {"EXPLICIT", "SEMIIMP", "IMPLICIT"};
      for (const char* f : {"START", "END", "STEP"})
        if (s->has(f)) diag.warning((*s)[f].where, s->describe(f) + " is ignored for PARAM = PATH", (*s)[f].width);
    } else {
      bool ok = true;
      for (const char* f : {"START", "END", "STEP"})
        if (!s->has(f)) {
          diag.error((*s)[f].where, s->describe(f) + " is required for PARAM = " + s->text("PARAM"), (*s)[f].width);
          ok = false;
        }
      if (ok) {
        const double a = s->real("START"), b = s->real("END"), h = s->real("STEP");
        if (!(b >= a)) {
          diag.error((*s)["END"].where, s->describe("END") + " = " + s->text("END") + " violates END >= START",
                     (*s)["END"].width);
        } else {
          // The point count in floating point first: a tiny STEP gives a count no integer holds.
          const double count = std::floor((b - a) / h + 1e-9) + 1.0;
          if (!(count <= kMaxSweepPoints)) {
            std::ostringstream o;
            o << s->describe("STEP") << " = " << s->text("STEP") << " gives " << count
              << " points from START to END (at most " << kMaxSweepPoints << ")";
            diag.error((*s)["STEP"].where, o.str(), (*s)["STEP"].width);
          } else {
            for (int k = 0; k < static_cast<int>(count); ++k) sw.values.push_back(a + k * h);
          }
        }
        if (sw.parameter == model::SweepParameter::AdvanceRatio && ok && a < 0)
          diag.error((*s)["START"].where, s->describe("START") + " must be >= 0 for MU", (*s)["START"].width);
        if (sw.parameter == model::SweepParameter::Density && ok && a < 0)
          diag.error((*s)["START"].where, s->describe("START") + " must be >= 0 for RHO", (*s)["START"].width);
        if (sw.parameter == model::SweepParameter::Density && ok && t.kind != model::TrimKind::Prescribed)
          diag.error((*s)["PARAM"].where, s->describe("PARAM") + " = RHO needs TRIM KIND = PRESCR (no thrust to trim "
                     "at zero density)", (*s)["PARAM"].width);
        if (sw.parameter == model::SweepParameter::Density && ok && a == 0.0 &&
            (t.inflow == model::InflowModel::Uniform || t.inflow == model::InflowModel::Drees))
          diag.error((*s)["START"].where, s->describe("START") + " = 0 for RHO needs INFLOW NONE or GIVEN (no thrust: "
                     "the momentum inflow is singular)", (*s)["START"].width);
        if (sw.parameter == model::SweepParameter::Weight && ok && !(a > 0))
          diag.error((*s)["START"].where, s->describe("START") + " must be > 0 for CT", (*s)["START"].width);
        if (sw.parameter == model::SweepParameter::PlyAngle &&
            !(ac.structure.section.shape == model::SectionChoice::Shape::Box && ac.structure.section.composite))
          diag.error((*s)["PARAM"].where, s->describe("PARAM") + " = PLY needs SECTION SHAPE = BOX, LAYUP = COMP",
                     (*s)["PARAM"].width);
      }
    }
    ff.sweep = sw;
  }
  if (ac.rotor.extensible)
    diag.error(trim->where,
               "the forward-flight analysis is built for the inextensional blade: STRUCT TENSION must be CENTRIF", 4);
  if (!(ac.rotor.air_density > 0))
    diag.error(trim->where, "the forward-flight analysis needs air: ROTOR RHO or AERO LOCK", 4);
  if (ac.modes.n_lag + ac.modes.n_flap + ac.modes.n_torsion == 0) {
    const Card* m = deck.first("MODES");
    diag.error(m ? m->where : trim->where,
               "the forward-flight analysis (TRIM) needs at least one mode in its modal basis: MODES NLAG, NFLAP "
               "and NTORS are all 0",
               5);
  }
  for (const Card* st : deck.all("BLSTA"))
    if (!(st->real("CHORD") > 0))
      diag.error((*st)["CHORD"].where,
                 st->describe("CHORD") + " = " + st->text("CHORD") +
                     ": the forward-flight analysis (TRIM) needs the chord at every station (CHORD > 0)",
                 (*st)["CHORD"].width);
}

}  // namespace imra::deck
