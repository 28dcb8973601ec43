#pragma once
// Spanwise blade properties: stations with linear interpolation between them.
// All quantities nondimensional (doc/theory/nondimensionalization.md).
#include <vector>

namespace imra::model {

struct SectionProperties {
  double mass = 1.0;     // m / m0
  double ei_flap = 0.0;  // EI_flap / (m0 Omega^2 R^4): bending out of the chord plane
  double ei_lag = 0.0;   // EI_lag  / (m0 Omega^2 R^4): bending in the chord plane
  double gj = 0.0;       // GJ / (m0 Omega^2 R^4)
  double ea = 0.0;       // EA / (m0 Omega^2 R^2); 0 = inextensional
  double km1 = 0.0;      // mass radius of gyration about the chord line (thickness-wise) / R
  double km2 = 0.0;      // mass radius of gyration about the normal to the chord (chordwise) / R
  double eg = 0.0;       // centre of mass ahead of the elastic axis / R
  double xa = 0.0;       // aerodynamic centre ahead of the elastic axis / R
  double chord = 0.0;    // c / R
  double twist = 0.0;    // built-in twist, rad

  double km_squared() const { return km1 * km1 + km2 * km2; }  // polar mass radius^2
};

struct Station {
  double x = 0.0;  // radial position / R, from the rotation axis
  SectionProperties p;
};

class BladeProperties {
 public:
  BladeProperties() = default;
  explicit BladeProperties(std::vector<Station> stations);  // strictly increasing x

  // Linear interpolation; constant extrapolation outside the stations.
  SectionProperties at(double x) const;
  const std::vector<Station>& stations() const { return stations_; }
  // Station positions strictly inside (a, b): where the interpolant has kinks.
  std::vector<double> breakpoints(double a, double b) const;

  // Multiplies a stiffness at every station (used by TUNE).
  void scale_ei_flap(double f);
  void scale_ei_lag(double f);
  void scale_gj(double f);

 private:
  std::vector<Station> stations_;
};

}  // namespace imra::model
