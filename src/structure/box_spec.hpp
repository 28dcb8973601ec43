#pragma once
// The thin-walled box of a SECTION BOX choice at a station of chord `chord` (width and walls
// scale with the chord): what the structural operator calibrates
// (structure/blade_structural_operator.cpp) and what the subcase listing reports
// (report/subcase_report.cpp). doc/theory/structural-operator.md, "Sections".
#include "model/structural_options.hpp"
#include "structure/section_model.hpp"

namespace imra::structure {

inline BoxSpec box_spec(const model::SectionChoice& c, double chord) {
  BoxSpec b;
  b.width = c.width_ratio * chord;
  b.t1 = c.t1_ratio * chord;
  b.t2 = c.t2_ratio * chord;
  b.isotropic = !c.composite;
  b.lamina = {c.e1, c.e2, c.g12, c.nu12};
  b.ply_angle = c.ply_angle;
  b.warping = c.warping;
  return b;
}

}  // namespace imra::structure
