#pragma once
// What a SECTION choice must satisfy before the structural operator can build it, in one place for
// the SECTION card and the SUBCASE cards that change the choice (structure_builder.cpp,
// subcase_builder.cpp): empty when allowed, else the rule the field's value breaks.
#include <string>

#include "model/structural_options.hpp"

namespace imra::deck {

// Eq. 63 gives beta for the thin-walled box only; another shape needs SECTION BETA.
inline std::string warping_rule(const model::SectionChoice& s) {
  if (!s.warping || s.shape == model::SectionChoice::Shape::Box || s.warping_beta) return {};
  return "needs SECTION SHAPE = BOX (Eq. 63) or a SECTION BETA (the warping constant of another shape)";
}

// The table replaces an isotropic shear law; the composite box's laminae keep their linear law.
inline std::string shear_table_rule(const model::SectionChoice& s, bool table) {
  if (!table || !s.composite) return {};
  return "needs an isotropic section: the laminae of SECTION LAYUP = COMP have a linear law";
}

}  // namespace imra::deck
