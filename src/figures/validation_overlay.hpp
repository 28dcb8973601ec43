#pragma once
// Validation overlay: computed fan-plot frequencies (lines) against the
// reference values of a validation case (markers) with the case's tolerance
// as a band; a second panel shows the deviation in percent with the
// tolerance band, where a band of a few thousandths of a percent can be seen.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "figures/figure_common.hpp"
#include "plot/figure.hpp"

namespace imra::figures {

// One `check` of a validation case on fan_plot.curves[CURVE].frequency_per_rev[INDEX].
struct ReferencePoint {
  std::string curve;  // "FLAP1"
  int index = 0;      // speed index into fan_plot.speed_ratio
  double value = 0;   // the reference value
  bool relative = true;
  double tolerance = 0;        // fraction (relative) or absolute value
  std::string tolerance_text;  // as written: "0.002%"
};

struct ValidationOverlayData {
  std::string title;            // the case title
  std::string reference_label;  // legend text of the markers
  std::vector<ReferencePoint> points;
  std::vector<std::string> tables;  // reference tables used (names)
};

// Reads validation/cases/<case>/case.txt (the harness's reader) and the reference
// tables it names from ref_dir; keeps the checks on fan-plot frequencies.
// Throws FigureError (case or table unreadable, no such check, unknown id).
ValidationOverlayData read_validation_overlay(const std::string& case_dir, const std::string& ref_dir);

plot::Figure validation_overlay(const nlohmann::json& results, const ValidationOverlayData& d,
                                const FigureOptions& o = {}, const std::string& what = "results");

}  // namespace imra::figures
