#include "model/nondimensional_groups.hpp"

namespace imra::model {

std::vector<NondimensionalGroup> nondimensional_groups(const RotorModel& r) {
  std::vector<NondimensionalGroup> g;
  g.push_back({"n_blades", "N", "number of blades", static_cast<double>(r.n_blades)});
  g.push_back({"lock_number", "gamma", "rho a c R^4 / I_b", r.lock_number()});
  g.push_back({"solidity", "sigma", "N c / (pi R)", r.solidity()});
  g.push_back({"chord_ratio", "c/R", "reference chord (at 0.75 R) / R", r.reference_chord()});
  g.push_back({"root_offset", "e/R", "root (or hinge) offset / R", r.root_offset});
  g.push_back({"blade_inertia", "I_b", "int m r^2 dr / (m0 R^3)", r.blade_inertia()});
  g.push_back({"blade_mass", "M_b", "int m dr / (m0 R)", r.blade_mass()});
  g.push_back({"lift_slope", "a", "section lift-curve slope, 1/rad", r.airfoil.lift_slope});
  g.push_back({"advance_ratio", "mu", "V cos(alpha) / (Omega R)", r.flight.advance_ratio});
  if (r.flight.thrust_coefficient) {
    g.push_back({"thrust_coefficient", "C_T", "T / (rho pi R^2 (Omega R)^2)", *r.flight.thrust_coefficient});
    g.push_back({"ct_over_sigma", "C_T/sigma", "blade loading", *r.flight.thrust_coefficient / r.solidity()});
  }
  return g;
}

}  // namespace imra::model
