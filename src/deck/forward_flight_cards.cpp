#include "deck/forward_flight_cards.hpp"

#include "deck/field_builders.hpp"

namespace imra::deck {

using field_builders::choice;
using field_builders::integer;
using field_builders::real;
using field_builders::text;

void declare_forward_flight_cards(std::vector<CardSpec>& r) {
  using D = Dimension;
  r.push_back(
      {"TRIM", "Forward-flight analysis: trim of the rotor.",
       "Requests the forward-flight analysis at the FLIGHT card's advance ratio MU = V / (Omega R) (doc/theory/trim.md). "
       "KIND PROPUL: propulsive trim of a helicopter in steady level flight, unknowns theta0, theta1c, theta1s, the "
       "shaft tilts ALPHAS (forward) and PHIS (lateral) and the induced inflow; equations: force equilibrium with the "
       "weight C_W = FLIGHT CT and the fuselage drag 1/2 mu^2 f/A (FLATPL = f / (pi R^2)), pitch and roll moments about "
       "the c.g. (XCG aft of the shaft, HCG below the hub), and the inflow. KIND WINDTUN: the shaft at ALPHAS, "
       "unknowns theta0, theta1c, theta1s and the inflow; equations: C_T = FLIGHT CT, and TARGET FLAP (zero first-"
       "harmonic tip flapping) or MOMENT (zero hub roll and pitch moments). KIND PRESCR: the controls of the CONTROL "
       "card, only the inflow is solved (INFLOW NONE: no induced inflow at all; INFLOW GIVEN: the uniform induced "
       "inflow LAMBDA, in hover and forward flight, nothing is solved). INFLOW: UNIFORM (Glauert momentum "
       "theory), DREES (linear inflow), GIVEN or NONE (KIND PRESCR only; doc/theory/inflow.md). The trim and the harmonic-balance response are solved together by Ceres to "
       "TOL, then the periodic response method of the PERIOD card refines the response and the trim is corrected "
       "with it (coupled trim).",
       CardKind::Data, false, 0,
       {choice("KIND", {"PROPUL", "WINDTUN", "PRESCR"}, "Trim kind.").def("PROPUL"),
        choice("TARGET", {"FLAP", "MOMENT"}, "Wind-tunnel trim target.").def("FLAP"),
        choice("INFLOW", {"UNIFORM", "DREES", "NONE", "GIVEN"}, "Induced inflow model.").def("UNIFORM"),
        real("FLATPL", D::None, "Fuselage equivalent flat-plate area / disk area (PROPUL).").def("0.0").ge(0).le(0.2),
        real("XCG", D::Length, "Centre of gravity aft of the shaft (PROPUL).").def("0.0"),
        real("HCG", D::Length, "Centre of gravity below the hub (PROPUL).").def("0.0"),
        real("ALPHAS", D::Angle, "Shaft tilt forward (WINDTUN, PRESCR; PROPUL: starting value).").def("0.0").ge(-30).le(30),
        real("PHIS", D::Angle, "Lateral shaft tilt (PRESCR, WINDTUN; PROPUL: starting value).").def("0.0").ge(-30).le(30),
        real("TOL", D::None, "Tolerance of the trim and harmonic-balance residuals.").def("1.0e-8").gt(0).le(1e-3),
        integer("MAXIT", "Most Ceres iterations.").def("60").ge(1).le(500),
        real("LAMBDA", D::None, "Uniform induced inflow lambda_i / (Omega R), positive down (INFLOW GIVEN).").ge(-0.5).le(0.5)}});

  r.push_back({"CONTROL", "Blade pitch controls: prescribed, or the trim's starting values.",
               "Pitch theta = THETA0 + THETA1C cos psi + THETA1S sin psi at the pitch bearing (psi = 0 over the tail, "
               "rotation counterclockwise seen from above). With TRIM KIND PRESCR these are the controls; otherwise "
               "the trim starts from them (blank THETA0: a blade-element estimate).",
               CardKind::Data, false, 0,
               {real("THETA0", D::Angle, "Collective pitch.").def("0.0").ge(-30).le(30),
                real("THETA1C", D::Angle, "Lateral cyclic (cos psi).").def("0.0").ge(-30).le(30),
                real("THETA1S", D::Angle, "Longitudinal cyclic (sin psi).").def("0.0").ge(-30).le(30)}});

  r.push_back({"PERIOD", "Periodic response method.",
               "QL: quasilinearization (Celi 1992, Eqs. 41-44), Newton's method in function space with the "
               "periodicity condition through the transition matrix, on NPSI azimuths. HB: harmonic balance with "
               "NHARM harmonics. TIME: CVODE time integration of the nonlinear equations, revolutions chained by "
               "periodic shooting (at most MAXREV). All stop when max |R| and the update are below TOL. CHECK YES "
               "also runs the other two methods at the trim and tabulates their differences (doc/theory/"
               "periodic-response.md). NHARM is also the harmonic count of the trim's response.",
               CardKind::Data, false, 0,
               {choice("METHOD", {"QL", "HB", "TIME"}, "Periodic response method.").def("QL"),
                integer("NHARM", "Harmonics of the harmonic balance (and of the trim).").def("6").ge(1).le(30),
                integer("NPSI", "Azimuths of the response (QL grid, outputs).").def("72").ge(8).le(720),
                real("TOL", D::None, "Tolerance on max |R| and the update.").def("1.0e-8").gt(0).le(1e-3),
                integer("MAXIT", "Most iterations (QL).").def("30").ge(1).le(200),
                choice("CHECK", {"YES", "NO"}, "Cross-check with the other two methods.").def("NO"),
                integer("MAXREV", "Most revolutions (TIME).").def("60").ge(1).le(2000)}});

  r.push_back({"FLOQUET", "Floquet stability of the periodic response.",
               "The blade equations linearized about the periodic response, the transition matrix over one "
               "revolution at relative tolerance TOL, and the characteristic exponents eta = ln(Lambda) / "
               "(2 pi) per rev, each identified with a mode of the basis (doc/theory/floquet.md). ROUTE AUTO: in an "
               "axisymmetric condition (MU = 0, no cyclic pitch, no first-harmonic inflow) the linearized system "
               "has constant coefficients and the exponents are the eigenvalues of its state matrix A, one "
               "eigenproblem (checked: A at three azimuths must agree to round-off, else the transition matrix is "
               "used and the listing says why; doc/theory/constant-coefficient-exponents.md). ROUTE FLOQUET: always "
               "the transition matrix. INTEGRATOR MAGNUS (the default) integrates it by the sixth-order Magnus "
               "integrator with step doubling to TOL; ADAMS by CVODE (Adams, column blocks), an independent second "
               "method (doc/theory/floquet.md, \"Magnus integrator\").",
               CardKind::Data, false, 0,
               {real("TOL", D::None, "Relative tolerance of the transition matrix.").def("1.0e-11").gt(0).le(1e-6),
                choice("ROUTE", {"AUTO", "FLOQUET"}, "Exponents from eig(A) when time invariant, or always Floquet.")
                    .def("AUTO"),
                choice("INTEGRATOR", {"ADAMS", "MAGNUS"}, "Transition-matrix integrator.").def("MAGNUS")}});

  r.push_back({"DYNINF", "Dynamic inflow: Pitt-Peters inflow, steady in the trim, states in the stability analysis.",
               "MODEL PITT adds the three Pitt-Peters inflow states lambda_0, lambda_1c, lambda_1s (fixed frame; Pitt & "
               "Peters 1981, the wake-skew L matrix of Peters & HaQuang 1988) to the blade equations linearized for "
               "the FLOQUET analysis, M lambda' + L^-1 lambda = C, driven by the rotor's aerodynamic thrust and first "
               "moments of thrust, as perturbations about the inflow the trim and the periodic response fly on. "
               "BASE PITT (default): that inflow is the steady Pitt-Peters inflow of the rotor's mean aerodynamic "
               "thrust and moments, lambda_0 (1 + kx r cos psi + ky r sin psi) with lambda_0, kx, ky from the same "
               "L matrix, iterated with the trim (it replaces the TRIM card's UNIFORM or DREES distribution; in "
               "hover with no mean moments it is momentum theory), so the steady part of the inflow states is "
               "the trim's inflow; BASE MOMENT: the TRIM card's momentum inflow (UNIFORM or DREES) as without "
               "the card, the states perturbations about it. "
               "CLOSURE: how the rotor loads are made from the one blade's thrust T and flap moment m at its azimuth "
               "psi, C = (k_T T, k_M m cos psi, k_M m sin psi): CYCLIC (0, N/2), the cyclic mode group (regressive and "
               "progressive modes); COLLECT (N, 0), the collective group; COINC (N, N), N blades at the same azimuth; "
               "DIFFER (0, N), the differential group (an even number of blades; with PITT on four or more blades "
               "it drives no state, the differential group having no first harmonic). With more harmonics (PETERS) a "
               "group's closure drives only the states of harmonics m = +-p (mod N), p its interblade phase "
               "number (0 collective, 1 cyclic, N/2 differential; COINC every harmonic). "
               "MSCALE multiplies the apparent mass M (1: Pitt-Peters; small values approach the quasi-static "
               "inflow). ROTOR YES adds the exact closure beside the single-blade one: the Floquet exponents of all "
               "N blades (each the response shifted by 2 pi k / N) coupled through the K inflow states (3 with PITT), "
               "2 n N + K of them, each labelled by its mode and interblade phase group p (0 collective, N/2 "
               "differential, the others cyclic); listing section ROTOR INFLOW STABILITY, results member "
               "rotor_inflow. The three Pitt-Peters inflow exponents are listed as INFL0, INFL1C, INFL1S "
               "(doc/theory/dynamic-inflow.md). "
               "MODEL PETERS: the Peters-He finite-state inflow (Peters, Boyd & He 1989; Peters & He 1991) in the "
               "stability analysis instead of the three Pitt-Peters states: harmonics m = 0 .. HARMS, radial shapes "
               "phi_n^m(r) with n = m + 1, m + 3, ... up to the power r^POWER (n - 1 <= POWER), cos for every m and "
               "sin for m >= 1 (HARMS 3, POWER 3: 10 states), the wake-skew gain of Peters & He, driven by the "
               "strips' thrust at their deformed positions; the states are labelled A<m>_<n> (cos) and B<m>_<n> (sin) "
               "(doc/theory/peters-he-inflow.md). The closure weights, MSCALE, BASE and ROTOR act as for PITT; the "
               "trim and the response fly on the same inflow as with PITT (BASE), the Peters-He states are "
               "perturbations about it. Default: no card, no inflow states.",
               CardKind::Data, false, 0,
               {choice("MODEL", {"NONE", "PITT", "PETERS"}, "Dynamic inflow model.").def("NONE"),
                choice("CLOSURE", {"CYCLIC", "COLLECT", "COINC", "DIFFER"}, "Rotor loads from the one blade's (mode group).")
                    .def("CYCLIC"),
                real("MSCALE", D::None, "Factor on the model's apparent mass M.").def("1.0").gt(0).le(10),
                choice("BASE", {"PITT", "MOMENT"}, "Inflow of the trim and response: steady Pitt-Peters or momentum.")
                    .def("PITT"),
                choice("ROTOR", {"NO", "YES"}, "Also the exponents of all N blades coupled through the states.")
                    .def("NO"),
                integer("HARMS", "Peters-He: the highest harmonic m of the states.").def("3").ge(0).le(12),
                integer("POWER", "Peters-He: the highest power of r of the shapes (n - 1 <= POWER).").def("3").ge(0).le(12)}});

  r.push_back({"AIRSTAT", "Attached-flow airfoil states (indicial lift) in the stability analysis.",
               "MODEL JONES adds the attached-flow unsteady lift of thin-airfoil theory in state-space form to the blade "
               "equations linearized for the FLOQUET analysis: Wagner's indicial function in R. T. Jones' two-term "
               "approximation (NACA Report 681, 1940), two lag states per station, in the rotating frame. The blade is "
               "cut into NSTA equal strips from root to tip; the states of a strip are driven by the rate of the "
               "normal velocity W3 at the angle-of-attack chord point of the strip's middle, at the rates "
               "2 b_i U beta^2 / c of its local speed U and Mach number (beta^2 = 1 - M^2, AIRFOIL MTIP), and give the "
               "deficit of the normal velocity of every load point of the strip: the coefficients are read at the "
               "effective angle of W3 + deficit (the lift stays normal to the relative wind; the apparent-mass loads "
               "are unchanged). At zero frequency the states vanish and the loads are the quasi-steady ones. RATE "
               "multiplies the rates b_i (1: Jones; large values approach the quasi-steady loads). RESPONSE NO (the "
               "default): the trim and the periodic response are those without the card (quasi-steady; the states "
               "vanish in steady flow only). RESPONSE YES: the periodic response carries the states too (PERIOD "
               "METHOD QL), and the trim is corrected on that response's loads, so that the response, the rotor loads, "
               "the hub loads and the linearization of the stability analysis all have the unsteady lift. The 2 NSTA "
               "exponents of the states are listed as AIRF1, AIRF2, ... (AIRF2s-1 the slow and AIRF2s the fast state "
               "of station s; doc/theory/unsteady-airfoil.md). Default: no card, no airfoil states.",
               CardKind::Data, false, 0,
               {choice("MODEL", {"NONE", "JONES"}, "Airfoil-state model.").def("NONE"),
                integer("NSTA", "Spanwise airfoil-state stations (strips).").def("4").ge(1).le(40),
                real("RATE", D::None, "Factor on the states' rates b_i.").def("1.0").gt(0).le(1e4),
                choice("RESPONSE", {"NO", "YES"}, "The states in the periodic response and the trim too.").def("NO")}});

  r.push_back({"HUBLOAD", "Vibratory hub loads of the N-bladed rotor.",
               "For every converged forward-flight point: the blade's root loads over the azimuth (rotating hub "
               "frame), the hub loads of the N identical blades in the shaft frame over the azimuth, their steady "
               "part (the trim's C_H, C_Y, C_T and moments) and the harmonics pN/rev for p = 1 .. NPMAX, and the "
               "largest of the other harmonics (which cancel between the blades: round-off). Listing section, "
               "results member hub_loads and the file <case>_hub.csv (doc/theory/vibratory-hub-loads.md). "
               "NPMAX N must stay below PERIOD NPSI / 2 (the harmonics the response's azimuths resolve). Without "
               "the card the hub loads are not computed.",
               CardKind::Data, false, 0,
               {integer("NPMAX", "Highest multiple p of the pN/rev hub-load harmonics reported.").def("3").ge(1).le(20)}});

  r.push_back({"AIRFOIL", "Airfoil data, tip loss and apparent mass of the aerodynamic operator.",
               "FILE: a C81 table of cl, cd, cm against angle of attack and Mach number (doc/theory/airfoil-tables.md; "
               "relative to the deck; blank: the linear airfoil of the AERO card); a name longer than 8 characters "
               "is written in free-field or large-field form. MTIP: tip Mach number Omega R / a (tables). TIPLOSS: "
               "the lift is zero outboard of TIPLOSS R. NONCIRC NO leaves out the apparent-mass (non-circulatory) "
               "loads. The strip-theory variant (doc/theory/aerodynamic-operator.md): AOAPT C34 takes the angle of "
               "attack at the three-quarter chord (the pitch-rate terms of thin-airfoil theory), C14 at the quarter "
               "chord (no pitch-rate term); REVFLOW YES models reversed flow (the lift of the edge the flow meets "
               "first), NO continues the normal-flow lift over the reversed region (the classical U_T > 0 form); "
               "RADDRAG YES adds the spanwise component of the profile drag.",
               CardKind::Data, false, 0,
               {text("FILE", "C81 table file."),
                real("MTIP", D::None, "Tip Mach number.").def("0.0").ge(0).le(1.2),
                real("TIPLOSS", D::None, "Tip-loss factor B.").def("1.0").gt(0.5).le(1),
                choice("NONCIRC", {"YES", "NO"}, "Non-circulatory loads.").def("YES"),
                choice("AOAPT", {"C34", "C14"}, "Chord point of the angle of attack.").def("C34"),
                choice("REVFLOW", {"YES", "NO"}, "Reversed flow modelled.").def("YES"),
                choice("RADDRAG", {"YES", "NO"}, "Radial (spanwise) profile drag.").def("NO")}});

  r.push_back({"SWEEP", "A sweep of one parameter of the forward-flight analysis.",
               "Runs the analysis at every value from START to END in steps of STEP (PARAM MU: advance ratio; CT: "
               "the weight or thrust coefficient; PLY: the SECTION card's ply angle, degrees; RHO: the air density as a "
               "fraction of the deck's, i.e. the Lock number, from 0 for the continuation of the exponents from the "
               "vacuum modes, TRIM KIND PRESCR) or on the three "
               "structural paths (PATH; START, END, STEP blank). Each point starts from the last converged one; a "
               "point that fails is marked and the others still run. At most 200 points.",
               CardKind::Data, false, 0,
               {choice("PARAM", {"MU", "CT", "PLY", "PATH", "RHO"}, "Swept parameter.").req(),
                real("START", D::None, "First value.").ge(-90).le(90),
                real("END", D::None, "Last value.").ge(-90).le(90),
                real("STEP", D::None, "Step.").gt(0).le(90)}});
  r.push_back({"CPUTIME", "CPU time of the forward-flight analysis in the listing and the results.",
               "REPORT YES writes the CPU time (std::clock of the process, all threads) and the wall time of the periodic "
               "response, per quasilinearization iteration and per point, of the Floquet stability and of each subcase, "
               "in the listing (section PERIODIC RESPONSE, and a table per SUBCASE) and in the results (members "
               "\"timing\", \"cpu_s\", \"wall_s\"). Without the card (or with NO) no time is written: times differ "
               "from run to run, and the listing and the results are otherwise the same bytes for the same deck.",
               CardKind::Data, false, 0,
               {choice("REPORT", {"YES", "NO"}, "Write the CPU times.").def("YES")}});
  r.push_back({"SUBCASE", "One configuration of the forward-flight analysis (NASTRAN-style subcase).",
               "Each SUBCASE card is one configuration of the blade's structural model, solved in turn by the whole "
               "forward-flight analysis (trim, periodic response, Floquet stability, and the SWEEP, if any, on every "
               "subcase): a blank field keeps the deck's own value (STRUCT PATH; SECTION PLY, WARPING, SHEAR). "
               "The modes, the tuning, the statics and the fan plot are solved once, with the deck's own cards "
               "(the paper's Example III uses the Lambda = 0 modes for every ply angle). The listing and the results "
               "file are organised by subcase (results member \"subcases\", doc/results-schema.md), and the TIPRESP "
               "and DAMPING figures overlay the subcases, one curve each, labelled LABEL. IDs are unique; subcases run "
               "in ID order. At most 20 subcases.",
               CardKind::Data, true, 0,
               {integer("ID", "Subcase number.").req().ge(1).le(999),
                text("LABEL", "Subcase label (legend, listing, results).").req(),
                choice("PATH", {"EXPLICIT", "SEMIIMP", "IMPLICIT"}, "Structural path (blank: the STRUCT card's)."),
                real("PLY", D::Angle, "Ply angle of the inner side walls (blank: the SECTION card's; LAYUP COMP).")
                    .ge(-90)
                    .le(90),
                choice("WARPING", {"NONE", "BILINEAR"}, "Cross-sectional warping (blank: the SECTION card's; BOX)."),
                choice("SHEAR", {"LINEAR", "TABLE"}, "Shear law (blank: the SECTION card's; TABLE: SHEARTB cards).")}});
}

}  // namespace imra::deck
