#pragma once
// The cross section of a SECTION choice at one blade station, calibrated to the station's EI_flap,
// EI_lag and GJ (and EA on an extensible blade): what the fully implicit structural operator
// integrates (structure/blade_structural_operator.cpp) and what the listing reports of it
// (report/subcase_report.cpp), built in one place. doc/theory/structural-operator.md, "Sections".
#include <optional>

#include "model/blade_properties.hpp"
#include "model/structural_options.hpp"
#include "structure/section_model.hpp"

namespace imra::structure {

struct CalibratedSection {
  SectionModel section;
  std::optional<BoxDimensions> box;          // SHAPE = BOX: the calibrated box
  double scale_axial = 1.0, scale_shear = 1.0;  // the box's moduli scale factors
  std::optional<double> box_formula_beta;    // SHAPE = BOX: Eq. 63 on its wall mid-lines, used or not
};

// Throws SectionCalibrationError when no box fits the station (a property of the input) and
// std::invalid_argument for a BOX on an extensible blade (the deck checker refuses both earlier).
CalibratedSection calibrated_section(const model::SectionProperties& p, const model::SectionChoice& c,
                                     bool extensible);

// d(torque)/d(twist rate) of the section at zero strain, warping included: the torsion
// stiffness the fully implicit path actually has (GJ without warping; below it with warping).
double torsion_stiffness(const SectionModel& s);

}  // namespace imra::structure
