#include "deck/structure_builder.hpp"
#include "deck/choice_tables.hpp"
#include "deck/section_rules.hpp"
#include "deck/shear_table.hpp"
#include "deck/subcase_builder.hpp"

namespace imra::deck {

void build_structural_options(const Deck& deck, const Nondimensionalizer& nd, model::AnalysisCase& ac,
                              Diagnostics& diag) {
  model::StructuralOptions& o = ac.structure;
  if (const Card* c = deck.first("STRUCT")) {
    o.path = choose(*c, path_choices());
    o.jacobian = choose(*c, jacobian_choices());
    if (c->has("FDSTEP")) o.fd_step = c->real("FDSTEP");
    if (o.jacobian == model::JacobianMethod::Analytic && o.path != model::StructuralPath::Explicit)
      diag.error((*c)["JACOBIAN"].where,
                 c->describe("JACOBIAN") + " = ANALYTIC is available for PATH = EXPLICIT only (use AD or FD)",
                 (*c)["JACOBIAN"].width);
    if (choose(*c, tension_axial_choices())) {
      ac.rotor.extensible = true;
      for (const Card* st : deck.all("BLSTA"))
        if (!st->has("EA"))
          diag.error((*st)["EA"].where, st->describe("EA") + " is required when " + c->describe("TENSION") + " = AXIAL",
                     (*st)["EA"].width);
    }
    if (c->has("FDSTEP") && o.jacobian != model::JacobianMethod::FiniteDifference)
      diag.warning((*c)["FDSTEP"].where, c->describe("FDSTEP") + " is ignored unless JACOBIAN = FD",
                   (*c)["FDSTEP"].width);
  }
  model::SectionChoice& s = o.section;
  if (const Card* c = deck.first("SECTION")) {
    s.shape = choose(*c, section_shape_choices());
    s.width_ratio = c->real("WIDTH");
    s.t1_ratio = c->real("T1");
    s.t2_ratio = c->real("T2");
    s.composite = choose(*c, section_composite_choices());
    s.ply_angle = c->real("PLY");
    s.warping = choose(*c, section_warping_choices());
    const bool table = choose(*c, section_shear_table_choices());
    auto only = [&](bool ok, const char* field, const std::string& rule) {
      if (!ok) diag.error((*c)[field].where, c->describe(field) + " = " + c->text(field) + " " + rule, (*c)[field].width);
    };
    only(!s.composite || s.shape == model::SectionChoice::Shape::Box, "LAYUP", "needs SHAPE = BOX");
    if (c->has("BETA")) s.warping_beta = c->real("BETA");
    if (const std::string rule = warping_rule(s); !rule.empty()) only(false, "WARPING", rule);
    if (const std::string rule = shear_table_rule(s, table); !rule.empty()) only(false, "SHEAR", rule);
    if (s.warping_beta && !s.warping && !subcase_uses_warping(deck))
      diag.warning((*c)["BETA"].where, c->describe("BETA") + " is ignored unless WARPING = BILINEAR", (*c)["BETA"].width);
    only(s.shape != model::SectionChoice::Shape::Box || 2 * s.t2_ratio < s.width_ratio, "T2",
         "violates 2 T2 < WIDTH: the box's two side walls must fit in its width");
    only(!(ac.rotor.extensible && s.shape == model::SectionChoice::Shape::Box), "SHAPE",
         "cannot be used with STRUCT TENSION = AXIAL: a box cannot be calibrated to EA as well (use RECT or ELLIPSE)");
    if ((*c)["PLY"].given && !s.composite)
      diag.warning((*c)["PLY"].where, c->describe("PLY") + " is ignored unless LAYUP = COMP", (*c)["PLY"].width);
    if (s.composite) {
      const Card* m = deck.first("COMPMAT");
      if (!m) diag.error(c->where, "SECTION LAYUP = COMP needs a COMPMAT card (lamina properties)", 7);
      else s.e1 = m->real("E1"), s.e2 = m->real("E2"), s.g12 = m->real("G12"), s.nu12 = m->real("NU12");
      // An orthotropic lamina's compliance is positive definite only if NU12^2 < E1 / E2.
      if (m && !(s.nu12 * s.nu12 < s.e1 / s.e2))
        diag.error((*m)["NU12"].where,
                   m->describe("NU12") + " = " + m->text("NU12") + " violates NU12^2 < E1 / E2 = " + m->text("E1") +
                       " / " + m->text("E2") + " (the lamina's compliance must be positive definite)",
                   (*m)["NU12"].width);
    }
    auto points = deck.all("SHEARTB");
    if (table) {
      if (points.size() < 2) diag.error(c->where, "SECTION SHEAR = TABLE needs at least two SHEARTB cards", 7);
      std::vector<std::pair<double, double>> t = shear_table_points(points, diag);
      if (!t.empty() && t.front().first == 0.0) t.erase(t.begin());  // the law starts at the origin
      s.shear_table = t;
    } else if (!points.empty() && !subcase_uses_shear_table(deck)) {
      diag.warning(points.front()->where, "SHEARTB cards are ignored unless SECTION SHEAR = TABLE", 7);
    }
  }
  if (o.path != model::StructuralPath::FullyImplicit && deck.first("SECTION"))
    diag.warning(deck.first("SECTION")->where, "the SECTION card is used by STRUCT PATH = IMPLICIT only", 7);

  for (const Card* c : deck.all("STATIC")) {
    model::StaticLoadCase L;
    L.tip_fy = nd(*c, "FY");
    L.tip_fz = nd(*c, "FZ");
    L.tip_mx = nd(*c, "MX");
    L.py = nd(*c, "PY");
    L.pz = nd(*c, "PZ");
    L.rotating = c->text("ROTATE") == "YES";
    L.steps = static_cast<int>(c->integer("NSTEP"));
    L.compare_paths = c->text("COMPARE") == "YES";
    if (L.tip_fy == 0 && L.tip_fz == 0 && L.tip_mx == 0 && L.py == 0 && L.pz == 0)
      diag.error(c->where, "STATIC card has no load (FY, FZ, MX, PY and PZ are all zero)", 6);
    ac.statics.push_back(L);
  }
}

}  // namespace imra::deck
