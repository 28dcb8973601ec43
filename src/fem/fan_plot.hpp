#pragma once
// Fan (Campbell) diagram data: rotating frequencies against rotor speed, each
// mode followed by its label (kind and order at each speed).
#include <string>
#include <vector>

#include "model/analysis_case.hpp"

namespace imra::fem {

struct FanCurve {
  std::string label;
  std::vector<double> frequency;  // per nominal rev, one per speed (NaN where the label is absent)
};

struct FanPlotData {
  std::vector<double> speed_ratio;
  std::vector<FanCurve> curves;   // the labels of the lowest n_modes at nominal speed
};

FanPlotData fan_plot(const model::RotorModel& rotor, int n_elements, double pitch,
                     const model::FanPlotRequest& req, int n_modes);

}  // namespace imra::fem
