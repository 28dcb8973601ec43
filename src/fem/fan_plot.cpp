#include "fem/fan_plot.hpp"

#include <limits>

#include "fem/rotating_modes.hpp"

namespace imra::fem {

FanPlotData fan_plot(const model::RotorModel& rotor, int n_elements, double pitch, const model::FanPlotRequest& req,
                     int n_modes) {
  FanPlotData out;
  // The matrices do not depend on speed: K(r) = K_e + r^2 K_r.
  const ModalSolution nominal = rotating_modes(rotor, n_elements, pitch, 1.0);
  for (int i = 0; i < n_modes && i < static_cast<int>(nominal.modes.size()); ++i)
    out.curves.push_back({nominal.modes[static_cast<size_t>(i)].label, {}});
  for (int k = 0; k <= req.steps; ++k) {
    const double r = req.speed_min + (req.speed_max - req.speed_min) * k / req.steps;
    out.speed_ratio.push_back(r);
    // an extensible blade's prestress depends on the speed: reassemble it
    const ModalSolution s = rotor.extensible ? rotating_modes(rotor, n_elements, pitch, r)
                                             : rotating_modes(rotor, nominal.matrices, r);
    for (auto& c : out.curves) {
      const Mode* m = find_mode(s, c.label);
      c.frequency.push_back(m ? m->frequency : std::numeric_limits<double>::quiet_NaN());
    }
  }
  return out;
}

}  // namespace imra::fem
