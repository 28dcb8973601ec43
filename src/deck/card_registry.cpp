#include "deck/card_registry.hpp"

#include "deck/field_builders.hpp"
#include "deck/forward_flight_cards.hpp"
#include "deck/plot_cards.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace imra::deck {

bool Range::contains(double v) const {
  if (lo && (lo_open ? !(v > *lo) : !(v >= *lo))) return false;
  if (hi && (hi_open ? !(v < *hi) : !(v <= *hi))) return false;
  return true;
}

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::string Range::describe(std::string_view f) const {
  std::string name(f);
  if (lo && hi)
    return num(*lo) + (lo_open ? " < " : " <= ") + name + (hi_open ? " < " : " <= ") + num(*hi);
  if (lo) return name + (lo_open ? " > " : " >= ") + num(*lo);
  if (hi) return name + (hi_open ? " < " : " <= ") + num(*hi);
  return {};
}

const FieldSpec* CardSpec::field(std::string_view n) const {
  for (const auto& f : fields)
    if (f.name == n) return &f;
  return nullptr;
}

int CardSpec::field_index(std::string_view n) const {
  for (size_t i = 0; i < fields.size(); ++i)
    if (fields[i].name == n) return static_cast<int>(i);
  return -1;
}

namespace {

using field_builders::choice;
using field_builders::integer;
using field_builders::real;
using field_builders::text;

std::vector<CardSpec> declare() {
  using D = Dimension;
  std::vector<CardSpec> r;

  r.push_back({"UNITS", "Unit system of every dimensional field of the deck.",
               "Selects how dimensional fields are read. SI: m, kg, s, N. ENGLISH: ft, slug, s, lbf. "
               "NONDIM: lengths divided by the rotor radius R, masses per length by the reference mass "
               "per length m0, times multiplied by the rotor speed Omega (so RADIUS and OMEGA are 1.0). "
               "Angles are in degrees in every system. Every field is converted once, when the deck is read.",
               CardKind::Data, false, 1,
               {choice("SYSTEM", {"SI", "ENGLISH", "NONDIM"}, "Unit system.").req()}});

  r.push_back({"TITLE", "Case title, printed in the listing and results.",
               "Columns 9-80 are the title text (free text, no fields).", CardKind::FreeText, false, 0,
               {text("TEXT", "Title text.")}});

  r.push_back({"ROTOR", "Rotor geometry, speed and air density.",
               "One per deck. The blade's flexible span runs from ROOTOFF (the root offset, or hinge offset "
               "of an articulated rotor) to RADIUS. Either RHO here or LOCK on the AERO card fixes the "
               "aerodynamic scale; give one of them.",
               CardKind::Data, false, 1,
               {integer("NBLADE", "Number of blades.").req().ge(1).le(12),
                real("RADIUS", D::Length, "Rotor radius R (NONDIM: 1.0).").req().gt(0),
                real("OMEGA", D::AngularVelocity, "Nominal rotor speed (NONDIM: 1.0).")
                    .req()
                    .gt(0)
                    .why("every result is nondimensional with the rotor speed (frequencies per rev, times in "
                         "radians of azimuth), so OMEGA = 0 has no scale; the non-rotating blade is point OMIN = 0 "
                         "of a FANPLOT card"),
                real("PRECONE", D::Angle, "Precone angle (carried for the forward-flight operators; the "
                                          "vacuum modes are computed without it).")
                    .def("0.0").ge(-15).le(15),
                real("ROOTOFF", D::Length, "Root offset: radial position of the blade root (hingeless) or of "
                                           "the flap and lag hinges (articulated).")
                    .def("0.0").ge(0),
                real("RHO", D::Density, "Air density (NONDIM: rho R^2 / m0). Blank if AERO LOCK is given.").gt(0),
                real("MREF", D::MassPerLength, "Reference mass per length m0 used to make the model "
                                               "nondimensional. Blank: the mean mass per length of the "
                                               "flexible span. Ignored in NONDIM decks (m0 = 1).")
                    .gt(0)}});

  r.push_back({"ROOT", "Root condition: hingeless, or articulated with springs and dampers.",
               "CLAMPED (a hingeless rotor): the blade is clamped at ROOTOFF in lag and flap. ARTICUL: flap and lag hinges at "
               "ROOTOFF (coincident), each with a rotational spring and a damper. In both cases the pitch "
               "bearing is at the root: KPITCH blank means a rigid pitch link (torsion clamped at the root), "
               "a value gives a pitch-link spring. Without a ROOT card the root is CLAMPED with a rigid "
               "pitch link.",
               CardKind::Data, false, 0,
               {choice("TYPE", {"CLAMPED", "ARTICUL"}, "Root type: CLAMPED (hingeless) or ARTICUL (articulated).").def("CLAMPED"),
                real("KFLAP", D::RotationalSpring, "Flap hinge spring (ARTICUL).").def("0.0").ge(0),
                real("CFLAP", D::RotationalDamper, "Flap hinge damper (ARTICUL).").def("0.0").ge(0),
                real("KLAG", D::RotationalSpring, "Lag hinge spring (ARTICUL).").def("0.0").ge(0),
                real("CLAG", D::RotationalDamper, "Lag damper (ARTICUL).").def("0.0").ge(0),
                real("KPITCH", D::RotationalSpring, "Pitch-link stiffness about the pitch axis; blank = rigid.")
                    .gt(0)}});

  r.push_back({"BLSTA", "Blade property station (two or more, radially increasing).",
               "Sectional properties at radial station X, linearly interpolated between stations. The "
               "stations must increase strictly and cover the flexible span [ROOTOFF, RADIUS]. Offsets are "
               "measured from the elastic axis along the chord, positive toward the leading edge. The "
               "continuation line carries offsets, chord and twist.",
               CardKind::Data, true, 2,
               {real("X", D::Length, "Radial station, from the rotation axis.").req().ge(0),
                real("MASS", D::MassPerLength, "Mass per unit length.").req().gt(0),
                real("EIFLAP", D::BendingStiffness, "Flap (out-of-plane, about the chord line) bending "
                                                    "stiffness at zero pitch.")
                    .req()
                    .gt(0),
                real("EILAG", D::BendingStiffness, "Lag (in-plane, chordwise) bending stiffness.").req().gt(0),
                real("GJ", D::BendingStiffness, "Torsion stiffness.").req().gt(0),
                real("EA", D::Force, "Axial stiffness (blank: inextensional blade).").gt(0),
                real("KM1", D::Length, "Mass radius of gyration about the chord line (thickness-wise).")
                    .def("0.0")
                    .ge(0),
                real("KM2", D::Length, "Mass radius of gyration about the normal to the chord (chordwise). "
                                       "KM1^2 + KM2^2 must exceed EG^2 at every station (torsion inertia).")
                    .def("0.0")
                    .ge(0),
                real("EG", D::Length, "Centre-of-mass offset from the elastic axis, + toward the leading edge.")
                    .def("0.0"),
                real("XA", D::Length, "Aerodynamic-centre offset from the elastic axis, + toward the leading "
                                      "edge.")
                    .def("0.0"),
                real("CHORD", D::Length, "Chord (blank or 0 for a blade in vacuum: modes and statics; TRIM needs "
                                         "CHORD > 0).")
                    .def("0.0")
                    .ge(0),
                real("TWIST", D::Angle, "Built-in twist (nose up positive).").def("0.0").ge(-45).le(45)}});

  r.push_back({"CONM", "Concentrated mass on the elastic axis (a tip mass, say).",
               "A point mass at radial station X, with an optional rotary inertia about the elastic axis "
               "(it adds to the torsional inertia).",
               CardKind::Data, true, 0,
               {real("X", D::Length, "Radial station.").req().ge(0),
                real("MASS", D::Mass, "Mass.").req().gt(0),
                real("IX", D::MassInertia, "Rotary inertia about the elastic axis.").def("0.0").ge(0)}});

  r.push_back({"DAMP", "Structural damping of the blade.",
               "Structural damping coefficients g (hysteretic, as a fraction of the elastic force); the "
               "equivalent viscous damping ratio of a mode is g/2 weighted by its strain-energy fractions.",
               CardKind::Data, false, 0,
               {real("GFLAP", D::None, "Flap structural damping g.").def("0.0").ge(0).le(1),
                real("GLAG", D::None, "Lag structural damping g.").def("0.0").ge(0).le(1),
                real("GTORS", D::None, "Torsion structural damping g.").def("0.0").ge(0).le(1)}});

  r.push_back({"AERO", "Section aerodynamics (linear) and the Lock number.",
               "Lift slope, profile drag and moment coefficients of a linear airfoil. LOCK, when given, fixes "
               "the Lock number gamma = rho a c R^4 / I_b and the air density is derived from it (then ROTOR "
               "RHO must be blank). The reference chord c is the chord at 0.75 R.",
               CardKind::Data, false, 0,
               {real("A", D::None, "Lift-curve slope, per radian.").def("6.283185307").gt(0).le(10),
                real("CD0", D::None, "Profile drag coefficient.").def("0.01").ge(0).le(1),
                real("CM0", D::None, "Moment coefficient about the aerodynamic centre.").def("0.0").ge(-1).le(1),
                real("LOCK", D::None, "Lock number (blank: computed from ROTOR RHO).").gt(0).le(50)}});

  r.push_back({"FLIGHT", "Flight condition.",
               "Advance ratio and thrust coefficient of the operating point (C_T = T / (rho pi R^2 (Omega "
               "R)^2)). Used by the forward-flight analyses; the listing prints C_T/sigma.",
               CardKind::Data, false, 0,
               {real("MU", D::None, "Advance ratio V / (Omega R).").def("0.0").ge(0).le(2.5),
                real("CT", D::None, "Thrust coefficient.").gt(0).le(0.1)}});

  r.push_back({"MESH", "Finite-element mesh of the blade.",
               "NELEM equal beam elements over the flexible span. Each element has Hermite cubic lag and flap "
               "bending and quadratic torsion with a mid node (11 degrees of freedom).",
               CardKind::Data, false, 0, {integer("NELEM", "Number of elements.").def("10").ge(1).le(200)}});

  r.push_back({"THREADS", "Threads used inside the case.",
               "The azimuth loops of the linearizations and residuals (quasilinearization, the harmonic-balance "
               "trim's collocation points and its Jacobian, Floquet's state matrices) and the transition matrix's "
               "columns run on N threads. The environment variable IMRA_THREADS, when set, wins over this card "
               "(the machine decides its cores; the deck stays portable). Without either: the hardware threads, "
               "divided by the MPI ranks on the node in a distributed run. The results do not depend on N "
               "(doc/parallel.md).",
               CardKind::Data, false, 0, {integer("N", "Number of threads.").req().ge(1).le(256)}});

  r.push_back({"MODES", "Rotating coupled normal modes kept in the modal basis.",
               "Free vibration in vacuum at the given collective pitch. The basis keeps the lowest NLAG lag, "
               "NFLAP flap and NTORS torsion modes (classified by kinetic-energy fractions); the listing "
               "prints the lowest NPRINT modes. CHECK YES (with FLOQUET) re-solves every stability point with "
               "two enlarged bases, CHKADD more modes of each kind and again, and tabulates Re eta of each mode "
               "for each basis; a mode whose Re eta moves by more than CHKTOL (relative, against the largest "
               "basis; absolute below 1e-4 per rev) between the deck's basis and the largest is warned about "
               "in the listing and on stderr (doc/theory/modal-basis-convergence.md).",
               CardKind::Data, false, 0,
               {integer("NLAG", "Lag modes kept.").def("2").ge(0).le(20),
                integer("NFLAP", "Flap modes kept.").def("3").ge(0).le(20),
                integer("NTORS", "Torsion modes kept.").def("1").ge(0).le(20),
                real("PITCH", D::Angle, "Collective pitch at which the modes are computed.").def("0.0").ge(-30).le(30),
                integer("NPRINT", "Modes printed in the listing.").def("10").ge(1).le(100),
                choice("CHECK", {"YES", "NO"}, "Convergence of the exponents with the basis.").def("NO"),
                integer("CHKADD", "Modes of each kind added per enlarged basis (CHECK).").def("1").ge(1).le(10),
                real("CHKTOL", D::None, "Tolerated relative change of Re eta (CHECK).").def("0.02").gt(0).le(1)}});

  r.push_back({"FANPLOT", "Fan (Campbell) diagram data: frequencies against rotor speed.",
               "Rotating frequencies for rotor speeds from OMIN to OMAX times the nominal speed, in NSTEP "
               "equal steps; frequencies are given per nominal rev. OMIN = 0 gives the non-rotating blade. Curves "
               "are computed and drawn only for the lowest NPRINT modes of the MODES card (default 10).",
               CardKind::Data, false, 0,
               {real("OMIN", D::None, "Lowest rotor speed / nominal.").def("0.0").ge(0),
                real("OMAX", D::None, "Highest rotor speed / nominal.").def("1.2").gt(0).le(20),
                integer("NSTEP", "Number of steps.").def("12").ge(1).le(200)}});

  r.push_back({"TUNE", "Adjust a stiffness scale factor so a rotating frequency hits a target.",
               "Each TUNE card pairs one mode (LAG1, FLAP2, TORS1, ...: kind and order as classified at the "
               "MODES pitch) with one stiffness (EIFLAP, EILAG or GJ) whose values at every station are "
               "multiplied by a common factor. All TUNE cards are solved together by Ceres least squares; "
               "the listing shows the factors found and the frequencies reached.",
               CardKind::Data, true, 0,
               {text("MODE", "Mode label: LAG<n>, FLAP<n> or TORS<n>.").req(),
                real("TARGET", D::None, "Target frequency, per rev.").req().gt(0).le(50),
                choice("PARAM", {"EIFLAP", "EILAG", "GJ"}, "Stiffness to scale.").req()}});

  r.push_back({"STRUCT", "Structural operator: path and Jacobian.",
               "Selects how the structural operator is built (doc/theory/structural-operator.md). EXPLICIT: the "
               "moderate-deflection theory expanded analytically (generated by sympy) with an analytic Jacobian. "
               "SEMIIMP: the same theory with numeric elastic moments inserted in the quadrature (Eq. 11). "
               "IMPLICIT: the fully implicit operator, every ingredient numeric and exact (no ordering scheme), on "
               "the section of the SECTION card. JACOBIAN: AD (automatic differentiation, exact), FD (central "
               "differences, step FDSTEP (1 + |q|), blank FDSTEP = eps^(1/3)) or ANALYTIC (EXPLICIT only). "
               "TENSION AXIAL adds the axial displacement u (quadratic elements) to the blade model: the modes are "
               "then computed about the centrifugally stretched state and include axial modes.",
               CardKind::Data, false, 0,
               {choice("PATH", {"EXPLICIT", "SEMIIMP", "IMPLICIT"}, "Structural path.").def("IMPLICIT"),
                choice("JACOBIAN", {"AD", "FD", "ANALYTIC"}, "Jacobian method.").def("AD"),
                real("FDSTEP", D::None, "Relative finite-difference step (blank: cube root of machine epsilon).")
                    .gt(0)
                    .le(0.1),
                choice("TENSION", {"CENTRIF", "AXIAL"},
                       "CENTRIF: inextensional blade, tension from the centrifugal integral (Eq. 53). AXIAL: an "
                       "axial degree of freedom, the tension from the axial strain (needs EA at every station).")
                    .def("CENTRIF")}});

  r.push_back({"SECTION", "Cross section of the fully implicit path.",
               "The section the fully implicit path integrates stresses over. At every station it is calibrated to "
               "the station's EIFLAP, EILAG and GJ: RECT, a solid rectangle of width WIDTH x chord (its height, E "
               "and G chosen to match); ELLIPSE, a solid ellipse of that width; BOX, a thin-walled box of that "
               "width with walls T1 (top and bottom) and T2 (sides) x chord, its height chosen to match EI_lag / "
               "EI_flap and its moduli scaled. LAYUP COMP makes the box of laminae (COMPMAT card): top and bottom "
               "flanges and the outer halves of the side walls at 0 deg, the inner halves at PLY (positive: fibres "
               "toward the top flange); the calibration is done at PLY = 0 (Example III). WARPING BILINEAR adds "
               "phi~ = beta y0 z0 (Example IV) with beta = BETA when given, else the thin-walled box beta of "
               "Eq. 63 (BOX only); the section is calibrated without warping, which then lowers its torsion "
               "stiffness. SHEAR TABLE replaces the linear shear law by the SHEARTB table, scaled to the station's "
               "G (Example II): any shape with isotropic material (not LAYUP COMP, whose laminae stay linear).",
               CardKind::Data, false, 0,
               {choice("SHAPE", {"RECT", "ELLIPSE", "BOX"}, "Section shape.").def("RECT"),
                real("WIDTH", D::None, "Section width / chord.").def("0.5").gt(0).le(1),
                real("T1", D::None, "Box top/bottom wall thickness / chord.").def("0.02").gt(0).le(0.2),
                real("T2", D::None, "Box side wall thickness / chord.").def("0.02").gt(0).le(0.2),
                choice("LAYUP", {"ISO", "COMP"}, "Isotropic, or composite laminae (BOX only).").def("ISO"),
                real("PLY", D::Angle, "Ply angle of the inner halves of the side walls (LAYUP COMP).")
                    .def("0.0")
                    .ge(-90)
                    .le(90),
                choice("WARPING", {"NONE", "BILINEAR"}, "Cross-sectional warping (BOX, or any shape with BETA).").def("NONE"),
                choice("SHEAR", {"LINEAR", "TABLE"}, "Shear stress-strain law (TABLE: SHEARTB cards).").def("LINEAR"),
                real("BETA", D::None,
                     "Warping constant beta of phi~ = beta y0 z0 (WARPING BILINEAR); blank: Eq. 63 on the box. "
                     "The energy-optimal value of a solid section, (Izz - Iyy) / (Izz + Iyy), and Eq. 63 both lie in "
                     "[-1, 1].")
                    .ge(-1)
                    .le(1)}});

  r.push_back({"COMPMAT", "Lamina properties of the composite box.",
               "Orthotropic lamina moduli for classical lamination theory. Any consistent unit: the box is "
               "calibrated to the blade stiffness, so only ratios matter. Published graphite/epoxy T300/5208: "
               "E1 = 181, E2 = 10.3, G12 = 7.17 GPa, NU12 = 0.28 (Tsai and Hahn, 1980).",
               CardKind::Data, false, 0,
               {real("E1", D::None, "Fibre-direction modulus.").req().gt(0),
                real("E2", D::None, "Transverse modulus.").req().gt(0),
                real("G12", D::None, "In-plane shear modulus.").req().gt(0),
                real("NU12", D::None, "Major Poisson ratio.").req().ge(0).lt(1)}});

  r.push_back({"SHEARTB", "One point of a tabulated shear stress-strain law.",
               "Engineering shear strain and shear stress of a tabulated law tau(gamma), applied by linear "
               "interpolation (odd extension to negative strain, linear extrapolation past the last point). Any "
               "stress unit: the law is scaled so its initial slope is the station's shear modulus, so only its "
               "shape matters. tools/make_shear_table.py writes decks/shear_law_table.dat from the paper's cubic law.",
               CardKind::Data, true, 0,
               {real("STRAIN", D::None, "Engineering shear strain gamma.").req().ge(0),
                real("STRESS", D::None, "Shear stress tau.").req().ge(0)}});

  r.push_back({"STATIC", "A static load case of the blade.",
               "Nonlinear static solution under tip forces FY (in-plane, toward the leading edge) and FZ (up), tip "
               "torque MX (nose up), and uniform distributed loads PY and PZ, by Newton iteration with the "
               "structural operator's Jacobian in NSTEP load increments; ROTATE YES adds the centrifugal effects "
               "at the nominal speed. COMPARE YES also solves with the other two structural paths and tabulates "
               "the differences. Loads act on the undeformed directions (dead loads).",
               CardKind::Data, true, 0,
               {real("FY", D::Force, "Tip force, in-plane.").def("0.0"),
                real("FZ", D::Force, "Tip force, out of plane.").def("0.0"),
                real("MX", D::Moment, "Tip torque.").def("0.0"),
                real("PY", D::ForcePerLength, "Uniform in-plane load.").def("0.0"),
                real("PZ", D::ForcePerLength, "Uniform out-of-plane load.").def("0.0"),
                choice("ROTATE", {"YES", "NO"}, "Rotating at the nominal speed.").def("NO"),
                integer("NSTEP", "Load increments.").def("1").ge(1).le(100),
                choice("COMPARE", {"YES", "NO"}, "Also solve with the other paths.").def("NO")}});

  declare_forward_flight_cards(r);
  declare_plot_cards(r);

  r.push_back({"INCLUDE", "Read another deck file here.",
               "INCLUDE 'file' reads the named file (relative to the including file) as if its cards stood "
               "here: airfoil tables, shared blade data. Included files need no ENDDATA.",
               CardKind::Directive, true, 0, {text("FILE", "Quoted file name.").req()}, CardContext::Both});

  r.push_back({"ENDDATA", "End of the deck.",
               "Required as the last card of the main deck; anything after it is ignored.",
               CardKind::Directive, false, 0, {}, CardContext::Both});
  return r;
}

// Levenshtein distance, but only as far as `cap`: the result is min(distance, cap + 1).
// Only the diagonal band |i - j| <= cap can hold values <= cap, and a row whose band
// is all above cap ends the search (the fuzzer's long mistyped names made this hot).
int edit_distance(std::string_view a, std::string_view b, int cap) {
  const int n = static_cast<int>(a.size()), m = static_cast<int>(b.size());
  if (std::abs(n - m) > cap) return cap + 1;
  const int over = cap + 1;
  std::vector<int> prev(static_cast<size_t>(m) + 1, over), cur(static_cast<size_t>(m) + 1, over);
  for (int j = 0; j <= std::min(m, cap); ++j) prev[static_cast<size_t>(j)] = j;
  for (int i = 1; i <= n; ++i) {
    const int lo = std::max(1, i - cap), hi = std::min(m, i + cap);
    std::fill(cur.begin(), cur.end(), over);
    if (i <= cap) cur[0] = i;
    int row_min = cur[0];
    for (int j = lo; j <= hi; ++j) {
      const size_t J = static_cast<size_t>(j);
      const int v = std::min({prev[J] + 1, cur[J - 1] + 1, prev[J - 1] + (a[static_cast<size_t>(i - 1)] == b[J - 1] ? 0 : 1)});
      cur[J] = std::min(v, over);
      row_min = std::min(row_min, cur[J]);
    }
    if (row_min > cap) return over;
    std::swap(prev, cur);
  }
  return std::min(prev[static_cast<size_t>(m)], over);
}

}  // namespace

const std::vector<CardSpec>& card_registry() {
  static const std::vector<CardSpec> registry = declare();
  return registry;
}

const CardSpec* find_card(std::string_view name) {
  for (const auto& c : card_registry())
    if (c.name == name) return &c;
  return nullptr;
}

std::vector<std::string> suggest_cards(std::string_view name) {
  std::vector<std::pair<int, std::string>> scored;
  for (const auto& c : card_registry()) {
    const int d = edit_distance(name, c.name, 2);  // 3 stands for "more than 2"
    bool prefix = name.size() >= 3 && c.name.rfind(name.substr(0, 3), 0) == 0;
    if (d <= 2 || prefix) scored.emplace_back(prefix && d > 2 ? 3 : d, c.name);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (auto& [d, n] : scored) out.push_back(n);
  return out;
}

}  // namespace imra::deck
