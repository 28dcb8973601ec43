#include "structure/stress_strain_law.hpp"

#include <stdexcept>

namespace imra::structure {

HorizontalFlangeLaw horizontal_flange_law(const LaminaProperties& p, double ply_angle, FlangeAssumption a) {
  return {flange_stiffness(transformed_reduced_stiffness(reduced_stiffness(p), ply_angle), a)};
}

VerticalFlangeLaw vertical_flange_law(const LaminaProperties& p, double ply_angle, FlangeAssumption a) {
  return {flange_stiffness(transformed_reduced_stiffness(reduced_stiffness(p), ply_angle), a)};
}

TabulatedShearLaw::TabulatedShearLaw(std::vector<double> strain, std::vector<double> stress, double stress_scale) {
  if (strain.empty() || strain.size() != stress.size()) {
    throw std::invalid_argument("TabulatedShearLaw: need equally many (>= 1) strains and stresses");
  }
  for (double& s : stress) s *= stress_scale;
  if (strain.front() < 0.0) throw std::invalid_argument("TabulatedShearLaw: negative strain in table");
  if (strain.front() == 0.0) {
    if (stress.front() != 0.0) {
      throw std::invalid_argument("TabulatedShearLaw: stress at zero strain must be zero (odd extension)");
    }
  } else {
    strain.insert(strain.begin(), 0.0);
    stress.insert(stress.begin(), 0.0);
  }
  for (std::size_t i = 1; i < strain.size(); ++i) {
    if (!(strain[i] > strain[i - 1])) {
      throw std::invalid_argument("TabulatedShearLaw: strains must be strictly increasing");
    }
  }
  strain_ = std::move(strain);
  stress_ = std::move(stress);
  slope_.resize(strain_.size() - 1);
  for (std::size_t i = 0; i + 1 < strain_.size(); ++i) {
    slope_[i] = (stress_[i + 1] - stress_[i]) / (strain_[i + 1] - strain_[i]);
  }
}

namespace {
std::vector<double> firsts(const std::vector<std::pair<double, double>>& t) {
  std::vector<double> r;
  for (const auto& p : t) r.push_back(p.first);
  return r;
}
std::vector<double> seconds(const std::vector<std::pair<double, double>>& t) {
  std::vector<double> r;
  for (const auto& p : t) r.push_back(p.second);
  return r;
}
}  // namespace

TabulatedShearLaw::TabulatedShearLaw(const std::vector<std::pair<double, double>>& table, double stress_scale)
    : TabulatedShearLaw(firsts(table), seconds(table), stress_scale) {}

std::size_t TabulatedShearLaw::segment(double g) const {
  // First node strictly greater than g; the segment starts one before it.
  // Past the last node the last segment is used (linear extrapolation).
  const auto it = std::upper_bound(strain_.begin(), strain_.end(), g);
  std::size_t i = static_cast<std::size_t>(it - strain_.begin());
  i = (i == 0) ? 0 : i - 1;
  return std::min(i, slope_.size() - 1);
}

double TabulatedShearLaw::slope(double gamma) const { return slope_[segment(gamma < 0.0 ? -gamma : gamma)]; }

}  // namespace imra::structure
