#include "deck/plot_cards.hpp"

#include "deck/field_builders.hpp"

namespace imra::deck {

namespace {

using field_builders::choice;
using field_builders::integer;
using field_builders::text;
// The figure cards' reals are mostly pure numbers: help before the (optional) dimension.
FieldSpec real(std::string name, std::string help, Dimension dim = Dimension::None) {
  return field_builders::real(std::move(name), dim, std::move(help));
}

CardSpec card(std::string name, std::string summary, std::string help, bool repeatable, int min_count,
              std::vector<FieldSpec> fields, CardContext context) {
  CardSpec c;
  c.name = std::move(name);
  c.summary = std::move(summary);
  c.help = std::move(help);
  c.kind = CardKind::Data;
  c.repeatable = repeatable;
  c.min_count = min_count;
  c.fields = std::move(fields);
  c.context = context;
  return c;
}

}  // namespace

void declare_plot_cards(std::vector<CardSpec>& r) {
  using C = CardContext;

  // ---- analysis decks -------------------------------------------------------
  r.push_back(card(
      "PLOT", "Figure to render after the run (PNG in the output folder).",
      "Each PLOT card makes one figure from the results of the run, written next to the listing and the results "
      "file. FAN: the fan (Campbell) diagram (needs a FANPLOT card). MODES: the shapes of the coupled modes (lag v, "
      "flap w and torsion phi against x/R). TIPRESP: the periodic forward-flight tip response (lag v/R, flap w/R, "
      "torsion phi in deg) against azimuth. DAMPING: the damping Re(eta) of the mode MODE (blank: LAG1) against the "
      "sweep parameter. ROOTLOC: the root locus (Re eta, Im eta) of every mode along the sweep (MODE: only that "
      "mode); without a sweep, the exponents of the run's one stability point. HUBLOAD: the blade's root "
      "loads against azimuth and a bar chart of the pN/rev hub-load amplitudes (needs a HUBLOAD card). DAMPING "
      "needs a SWEEP card, ROOTLOC a SWEEP or a FLOQUET card. FILE is a plain file name ending in .png (blank: "
      "<case>_<kind>.png, kind in lower case); a name longer than 8 characters is written in free-field or "
      "large-field form. WIDTH and HEIGHT are in pixels at 100 dpi (blank: 1000 x 700 for FAN and DAMPING, 1000 x "
      "950 for MODES, 1000 x 900 for TIPRESP and HUBLOAD, 1000 x 750 for ROOTLOC). SELECT chooses the modes drawn by FAN and "
      "MODES: BASIS (the modal basis) or ALL (every mode of the results). See doc/figures.md.",
      true, 0,
      {choice("KIND", {"FAN", "MODES", "TIPRESP", "DAMPING", "ROOTLOC", "HUBLOAD"}, "Figure kind.").req(),
       text("FILE", "Output file name (.png), in the output folder; blank = <case>_<kind>.png."),
       integer("WIDTH", "Image width, pixels (blank: the kind's default).").ge(300).le(4000),
       integer("HEIGHT", "Image height, pixels (blank: the kind's default).").ge(200).le(4000),
       choice("SELECT", {"BASIS", "ALL"}, "FAN, MODES: the modal basis, or all modes of the results.").def("BASIS"),
       text("MODE",
            "DAMPING: the mode drawn (LAG1, FLAP2, TORS1, ...; blank: LAG1). ROOTLOC: only this mode "
            "(blank: every mode).")},
      C::Deck));

  // ---- figure specification files (plots/*.spec, `imra plot`) ---------------
  r.push_back(card(
      "FIGURE", "The figure a specification file describes (kind, file, size).",
      "Required, once, in a figure specification file. KIND: FAN (fan diagram) and MODES (mode shapes) from a "
      "results file (RESULTS); VALID (computed against reference with the tolerance band) from a results file and "
      "a validation case (VALCASE); STRESS (shear stress-strain laws, Celi 1992 Fig. 3) from a SHEARTB table "
      "(SHEAR); SECTION (the composite box cross section to scale, Fig. 4) from BOXSEC; TIPRESP (tip response "
      "against azimuth, Fig. 2) and DAMPING (damping of the mode MODE against the sweep parameter, Figs. 5-6) "
      "from one or more results files (one RESULTS card each, overlaid); ROOTLOC (root locus along the sweep) "
      "from one results file; HUBLOAD (root loads against azimuth and the pN/rev hub-load bar chart) from one "
      "results file with hub loads; STALL (dynamic-stall loop of a pitching airfoil) from a STALLPT card. FILE is the output name in the output folder (blank: <spec file stem>.png). File "
      "names are resolved relative to the specification file.",
      false, 1,
      {choice("KIND", {"FAN", "MODES", "VALID", "STRESS", "SECTION", "TIPRESP", "DAMPING", "ROOTLOC", "HUBLOAD", "STALL"},
              "Figure kind.")
           .req(),
       text("FILE", "Output file name (.png); blank = <spec stem>.png."),
       integer("WIDTH", "Image width, pixels (blank: the kind's default).").ge(300).le(4000),
       integer("HEIGHT", "Image height, pixels (blank: the kind's default).").ge(200).le(4000),
       choice("SELECT", {"BASIS", "ALL"}, "FAN, MODES: the modes drawn.").def("BASIS"),
       text("MODE",
            "DAMPING: the mode drawn (LAG1, FLAP2, TORS1, ...; blank: LAG1). ROOTLOC: only this mode "
            "(blank: every mode).")},
      C::PlotSpec));

  r.push_back(
      card("RESULTS", "Results file (<case>.json) a figure is drawn from, with its legend label.",
           "The results JSON written by `imra run` (doc/results-schema.md), relative to the specification file. "
           "`imra plot --results-dir DIR` reads DIR/<file name> instead. Used by FAN, MODES, VALID, TIPRESP, DAMPING "
           "and ROOTLOC; nothing is solved. TIPRESP and DAMPING overlay several results files, one RESULTS card each, "
           "in the order of the cards; the other kinds take one. LABEL is the case's legend text in plot markup "
           "(blank: the results' case name); it cannot contain ',' and must be quoted ('...') if it contains '$'. "
           "Write the card in free-field form.",
           true, 0,
           {text("FILE", "Results file (free-field or large-field form for long names).").req(),
            text("LABEL", "Legend label of this results file (TIPRESP, DAMPING); blank = its case name.")},
           C::PlotSpec));

  r.push_back(
      card("VALCASE", "Validation case and reference tables of a VALID figure.",
           "CASE is a validation case folder (validation/cases/<case>, with case.txt) and REFDIR the folder of the "
           "reference tables (reference/), both relative to the specification file. Every `check` of the case on a "
           "fan-plot frequency (fan_plot.curves[LABEL].frequency_per_rev[i]) becomes a reference marker at the "
           "speed of point i, with the check's tolerance as a band; the computed curves are drawn as lines. Write "
           "the card in free-field form.",
           false, 0, {text("CASE", "Validation case folder.").req(), text("REFDIR", "Reference table folder.").req()},
           C::PlotSpec));

  r.push_back(card("REFLAB", "Legend text of the reference values of a VALID figure.",
                   "Replaces the default legend text of the reference markers (\"reference: <table>\"). Free-field "
                   "form; the text cannot contain ',' and must be quoted ('...') if it contains '$'. Plot markup "
                   "(doc/plotting.md) is allowed.",
                   false, 0, {text("TEXT", "Legend text.").req()}, C::PlotSpec));

  {
    std::vector<FieldSpec> f{
        text("TABLE", "Reference table file (reference/<name>.csv format), relative to the specification file.").req(),
        text("LABEL", "Legend text of the points (blank: 'reference: <table title>').")};
    for (int i = 1; i <= 6; ++i) {
      const std::string n = std::to_string(i);
      f.push_back(i == 1 ? real("X" + n, "Abscissa of point " + n + " (the sweep parameter).").req()
                         : real("X" + n, "Abscissa of point " + n + " (the sweep parameter)."));
      f.push_back(i == 1 ? text("ID" + n, "Row id of point " + n + " in the table (its value is the ordinate).").req()
                         : text("ID" + n, "Row id of point " + n + " in the table (its value is the ordinate)."));
    }
    r.push_back(card("REFPTS", "Published points drawn over a DAMPING figure.",
                     "Up to six points (X, value of row ID of the reference table TABLE) drawn as unconnected black "
                     "markers over the computed curves, with their own legend entry: e.g. a paper's tabulated "
                     "exponents at the sweep values they were computed at. TABLE is a reference table in the format "
                     "of reference/ ('# title:' / '# source:' lines, then id,value,note rows: doc/validation.md), "
                     "relative to the specification file. One card per set of points (repeatable); the abscissa is "
                     "the sweep parameter as the figure shows it (mu, or the ply angle in deg). Write the card in "
                     "free-field form; LABEL cannot contain ','.",
                     true, 0, std::move(f), C::PlotSpec));
  }

  r.push_back(card(
      "STALLPT", "The pitching airfoil of a STALL figure.",
      "A two-dimensional airfoil pitching about its three-quarter chord, alpha = MEAN + AMP sin(k s) (s in "
      "semichords travelled, K = omega b / U), through the Leishman-Beddoes dynamic-stall model "
      "(doc/theory/unsteady-airfoil.md) driven by the static data of the C81 table TABLE at Mach MACH (the "
      "normal-force slope is the table's at alpha = 0). TP, TF, TV and TVL are the pressure, separation-point, "
      "vortex and vortex-passage time constants in semichords and CN1 the critical normal force of "
      "leading-edge separation: the defaults are values quoted for a NACA 0012 section near M = 0.3 "
      "(Leishman and Beddoes 1989). The figure draws the normal force and quarter-chord moment of the last of "
      "six cycles beside the table's static curves. TABLE is relative to the specification file; nothing is "
      "read from a results file.",
      false, 0,
      {text("TABLE", "C81 airfoil table (free-field form for long names).").req(),
       real("MACH", "Mach number of the table look-up.").def("0.3").ge(0).lt(1),
       real("MEAN", "Mean angle of attack, deg.").def("10.0").ge(-30).le(30),
       real("AMP", "Pitch amplitude, deg.").def("10.0").gt(0).le(30),
       real("K", "Reduced frequency omega b / U.").def("0.1").gt(0).le(2),
       real("TP", "Pressure lag time constant, semichords.").def("1.7").gt(0),
       real("TF", "Separation-point lag time constant, semichords.").def("3.0").gt(0),
       real("TV", "Vortex lift decay time constant, semichords.").def("6.0").gt(0),
       real("TVL", "Vortex passage time, semichords.").def("7.0").gt(0),
       real("CN1", "Critical normal force (leading-edge separation).").def("1.31").gt(0)},
      C::PlotSpec));

  r.push_back(
      card("SHEAR", "Shear stress-strain laws of a STRESS figure.",
           "FILE is a SHEARTB table (decks/shear_law_table.dat, tools/make_shear_table.py), read by the "
           "deck reader as a data file (deck/shear_table.hpp: SHEARTB cards and comments only) and drawn as the tabulated law; S1 gives the linear law tau = gamma / "
           "S1 drawn beside it. Strains are engineering shear strains; stresses in psi. GMAX is the largest strain "
           "shown (blank: the end of the table).",
           false, 0,
           {text("FILE", "SHEARTB table file.").req(),
            real("S1", "Linear compliance S1 of gamma = S1 tau + S2 tau^3, 1/psi.").def("1.25E-6").gt(0),
            real("GMAX", "Largest engineering shear strain shown (blank: end of table).").gt(0).le(1)},
           C::PlotSpec));

  r.push_back(
      card("BOXSEC", "Thin-walled composite box of a SECTION figure.",
           "The box of structure::thin_walled_box: outer width C (chordwise, y0) and height H (z0), thickness T1 of "
           "the horizontal flanges and T2 of the vertical flanges, in the length unit UNIT (the figure is drawn in "
           "it); YC, ZC place the box centre relative to the elastic axis. The horizontal flanges and the outer "
           "halves of the vertical flanges are 0 deg plies, the inner halves are at the ply angle LAMBDA (Celi 1992 "
           "Example III). An analysis deck declares its box on the SECTION card (SHAPE BOX); this card "
           "declares the box a figure specification draws.",
           false, 0,
           {real("C", "Outer width along y0.").req().gt(0), real("H", "Outer height along z0.").req().gt(0),
            real("T1", "Thickness of the horizontal flanges.").req().gt(0),
            real("T2", "Thickness of the vertical flanges.").req().gt(0),
            real("LAMBDA", "Ply angle of the inner halves (blank: shown as the symbol only).", Dimension::Angle)
                .ge(-90)
                .le(90),
            choice("UNIT", {"MM", "CM", "M", "IN"}, "Length unit of C, H, T1, T2, YC, ZC.").def("MM"),
            real("YC", "Box centre from the elastic axis, chordwise (+ toward the leading edge).").def("0.0"),
            real("ZC", "Box centre from the elastic axis, normal to the chord.").def("0.0")},
           C::PlotSpec));

  r.push_back(
      card("AXES", "Axis limits of a figure (overrides).",
           "Replaces the automatic limits: x of every panel, y of the first panel. A blank field keeps the automatic "
           "choice for that side.",
           false, 0,
           {real("XMIN", "Lower x limit."), real("XMAX", "Upper x limit."), real("YMIN", "Lower y limit."),
            real("YMAX", "Upper y limit.")},
           C::PlotSpec));

  r.push_back(card("XLABEL", "x-axis label of a figure (override).",
                   "Replaces the automatic x-axis label (of every panel). Free-field form; the text cannot contain "
                   "',' and must be quoted ('...') if it contains '$'. Plot markup (doc/plotting.md): \\Omega_0, "
                   "x^{1/2}, ...",
                   false, 0, {text("TEXT", "Label.").req()}, C::PlotSpec));

  r.push_back(card("YLABEL", "y-axis label of a figure (override).",
                   "Replaces the automatic y-axis label of the first panel. Free-field form, as XLABEL.", false, 0,
                   {text("TEXT", "Label.").req()}, C::PlotSpec));
}

}  // namespace imra::deck
