#include "structure/section_calibration.hpp"

#include <stdexcept>

#include <ceres/jet.h>

#include "structure/section_resultants.hpp"

#include "structure/warping.hpp"

namespace imra::structure {

CalibratedSection calibrated_section(const model::SectionProperties& p, const model::SectionChoice& c,
                                     bool extensible) {
  const StationStiffness k{p.ei_flap, p.ei_lag, p.gj};
  const double width = c.width_ratio * p.chord;
  // Warping on a solid section needs a given beta (the deck checker says so); Eq. 63 is the box's.
  SectionLawOptions law{c.shear_table, c.warping ? c.warping_beta.value_or(0.0) : 0.0};
  CalibratedSection out;
  switch (c.shape) {
    case model::SectionChoice::Shape::Rectangle:
      out.section = extensible ? axial_rectangle(k, p.ea, law) : equivalent_rectangle(k, width, law);
      break;
    case model::SectionChoice::Shape::Ellipse:
      out.section = extensible ? axial_ellipse(k, p.ea, law) : equivalent_ellipse(k, width, law);
      break;
    case model::SectionChoice::Shape::Box: {
      if (extensible)
        throw std::invalid_argument(
            "a BOX section cannot also be calibrated to EA: with TENSION AXIAL use RECT or ELLIPSE");
      // Width and walls scale with the chord.
      BoxSpec b;
      b.width = width;
      b.t1 = c.t1_ratio * p.chord;
      b.t2 = c.t2_ratio * p.chord;
      b.isotropic = !c.composite;
      b.lamina = {c.e1, c.e2, c.g12, c.nu12};
      b.ply_angle = c.ply_angle;
      b.warping = c.warping;
      b.beta = c.warping_beta;
      b.shear_table = c.shear_table;
      CalibratedBox cb = composite_box(k, b);
      out.section = std::move(cb.section);
      out.box = cb.dimensions;
      out.scale_axial = cb.scale_axial;
      out.scale_shear = cb.scale_shear;
      out.box_formula_beta = thin_walled_box_warping_beta(cb.dimensions);
      break;
    }
  }
  return out;
}

double torsion_stiffness(const SectionModel& s) {
  using J = ceres::Jet<double, 1>;
  const GeneralizedStrains<J> g{J(0.0), J(0.0), J(0.0, 0), J(0.0)};
  return section_resultants(s, g, GeometricPitch{})[2].v[0];
}

}  // namespace imra::structure
