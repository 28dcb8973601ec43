#include "deck/subcase_builder.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "deck/choice_tables.hpp"
#include "deck/section_rules.hpp"
#include "deck/shear_table.hpp"

namespace imra::deck {

bool subcase_uses_shear_table(const Deck& deck) {
  for (const Card* c : deck.all("SUBCASE"))
    if (c->has("SHEAR") && choose(*c, subcase_shear_table_choices())) return true;
  return false;
}

bool subcase_uses_warping(const Deck& deck) {
  for (const Card* c : deck.all("SUBCASE"))
    if (c->has("WARPING") && choose(*c, subcase_warping_choices())) return true;
  return false;
}

void build_subcases(const Deck& deck, model::AnalysisCase& ac, Diagnostics& diag) {
  if (const Card* t = deck.first("CPUTIME")) ac.report_timing = t->text("REPORT") == "YES";
  auto cards = deck.all("SUBCASE");
  if (cards.empty()) return;
  if (!ac.forward.requested) {
    diag.error(cards.front()->where, "SUBCASE cards configure the forward-flight analysis: they need a TRIM card", 7);
    return;
  }
  if (static_cast<int>(cards.size()) > kMaxSubcases)
    diag.error(cards[kMaxSubcases]->where,
               "at most " + std::to_string(kMaxSubcases) + " SUBCASE cards (found " + std::to_string(cards.size()) + ")", 7);
  const model::SectionChoice& deck_section = ac.structure.section;
  const bool sweep_path = ac.forward.sweep && ac.forward.sweep->parameter == model::SweepParameter::Path;
  const bool sweep_ply = ac.forward.sweep && ac.forward.sweep->parameter == model::SweepParameter::PlyAngle;
  // The SHEARTB table, when a subcase asks for it and the SECTION card did not read it.
  std::optional<std::vector<std::pair<double, double>>> table = deck_section.shear_table;
  std::vector<std::pair<int, const Card*>> seen;
  for (const Card* c : cards) {
    model::Subcase sc;
    sc.id = static_cast<int>(c->integer("ID"));
    sc.label = c->text("LABEL");
    sc.structure = ac.structure;
    model::SectionChoice& s = sc.structure.section;
    for (const auto& [id, prev] : seen)
      if (id == sc.id)
        diag.error((*c)["ID"].where,
                   c->describe("ID") + " = " + std::to_string(sc.id) + " is already used by the SUBCASE card at " +
                       prev->where.str(),
                   (*c)["ID"].width);
    seen.emplace_back(sc.id, c);
    auto fail = [&](const char* field, const std::string& rule) {
      diag.error((*c)[field].where, c->describe(field) + " = " + c->text(field) + " " + rule, (*c)[field].width);
    };
    if (c->has("PATH")) {
      sc.structure.path = choose(*c, subcase_path_choices());
      if (sc.structure.path != model::StructuralPath::Explicit &&
          sc.structure.jacobian == model::JacobianMethod::Analytic)
        sc.structure.jacobian = model::JacobianMethod::Automatic;  // ANALYTIC exists on the explicit path only
      if (sweep_path) fail("PATH", "cannot be set when the SWEEP is over PATH");
    }
    if (c->has("PLY")) {
      s.ply_angle = c->real("PLY");  // radians already (an Angle field)
      if (!(s.shape == model::SectionChoice::Shape::Box && s.composite))
        fail("PLY", "needs SECTION SHAPE = BOX, LAYUP = COMP");
      if (sweep_ply) fail("PLY", "cannot be set when the SWEEP is over PLY");
    }
    if (c->has("WARPING")) {
      s.warping = choose(*c, subcase_warping_choices());
      if (const std::string rule = warping_rule(s); !rule.empty()) fail("WARPING", rule);
    }
    if (c->has("SHEAR")) {
      const bool use = choose(*c, subcase_shear_table_choices());
      if (const std::string rule = shear_table_rule(s, use); !rule.empty()) fail("SHEAR", rule);
      if (use && !table) {
        auto points = deck.all("SHEARTB");
        if (points.size() < 2) {
          fail("SHEAR", "needs at least two SHEARTB cards");
          table = std::vector<std::pair<double, double>>{};
        } else {
          std::vector<std::pair<double, double>> t = shear_table_points(points, diag);
          if (!t.empty() && t.front().first == 0.0) t.erase(t.begin());  // the law starts at the origin
          table = t;
        }
      }
      if (use) s.shear_table = table;
      else s.shear_table.reset();
    }
    if (sc.structure.path != model::StructuralPath::FullyImplicit &&
        (c->has("PLY") || c->has("WARPING") || c->has("SHEAR")))
      diag.warning(c->where, "SUBCASE " + std::to_string(sc.id) + ": the section fields are used by PATH = IMPLICIT only", 7);
    ac.subcases.push_back(std::move(sc));
  }
  std::stable_sort(ac.subcases.begin(), ac.subcases.end(),
                   [](const model::Subcase& a, const model::Subcase& b) { return a.id < b.id; });
}

}  // namespace imra::deck
