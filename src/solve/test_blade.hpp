#pragma once
// Test support: a blade for the solver tests (rotor, its rotating modes and the modal basis) and
// its equations on the explicit path with analytic Jacobians (the fast one).
#include <cmath>
#include <vector>

#include "fem/rotating_modes.hpp"
#include "model/rotor_model.hpp"
#include "model/uniform_rotor.hpp"
#include "solve/blade_equations.hpp"

namespace imra::solve::test {

struct Blade {
  model::RotorModel rotor;
  fem::ModalSolution modes;
  std::vector<int> basis;
};

// The baseline blade (model::baseline_rotor) at Lock number 5.5 with its default modal basis.
inline Blade baseline(int n_el = 8) {
  Blade b;
  b.rotor = model::baseline_rotor();
  b.rotor.air_density = 5.5 / 3.0 / (2 * M_PI * 0.055);
  b.modes = fem::rotating_modes(b.rotor, n_el, 0.0);
  b.basis = fem::select_modal_basis(b.modes, {});
  return b;
}

inline BladeEquations explicit_equations(const Blade& b) {
  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  so.jacobian = model::JacobianMethod::Analytic;
  return BladeEquations(b.rotor, b.modes, b.basis, 8, so, {});
}

}  // namespace imra::solve::test
