// The axial degree of freedom (STRUCT TENSION AXIAL): prestress, axial modes,
// and the effect of extensibility on the bending frequencies.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fem/rotating_modes.hpp"
#include "fem/shape_functions.hpp"
#include "model/uniform_rotor.hpp"

namespace imra::fem {

namespace {
model::RotorModel extensible_blade(double ea) {
  model::SectionProperties p;
  p.ei_flap = 0.01;
  p.ei_lag = 0.03;
  p.gj = 0.0023;
  p.km2 = 0.025;
  p.ea = ea;
  model::RotorModel r = model::uniform_rotor(p);
  r.extensible = true;
  return r;
}
}  // namespace

// Steady stretch of a uniform rotating bar: EA u'' + m Omega^2 (x + u) = 0,
// u(0) = 0, u'(1) = 0, so u = sin(k x) / (k cos k) - x with k^2 = m Omega^2 / EA.
TEST(AxialDof, PrestressMatchesClosedForm) {
  const double ea = 50.0, k = std::sqrt(1.0 / ea);
  const BladeMatrices bm = assemble_blade(extensible_blade(ea), 16, 0.0, 1.0);
  for (int i = 0; i < bm.mesh.n_nodes(); ++i) {
    const double x = bm.mesh.nodes()[static_cast<size_t>(i)];
    const double exact = std::sin(k * x) / (k * std::cos(k)) - x;
    EXPECT_NEAR(bm.prestress[bm.mesh.axial_node_dof(i)], exact, 1e-9) << x;
  }
}

// Axial modes of the uniform rotating bar: omega_n^2 = ((2n - 1) pi / 2)^2 EA / m - Omega^2
// (the centrifugal softening of the axial motion), per rev at speed ratio 1 and 0.
TEST(AxialDof, AxialModesClosedForm) {
  const double ea = 400.0;
  const model::RotorModel r = extensible_blade(ea);
  for (double speed : {0.0, 1.0}) {
    const ModalSolution s = rotating_modes(r, 32, 0.0, speed);
    for (int n = 1; n <= 2; ++n) {
      const Mode* m = find_mode(s, "AXIAL" + std::to_string(n));
      ASSERT_NE(m, nullptr);
      const double beta = (2 * n - 1) * std::numbers::pi / 2;
      EXPECT_NEAR(m->frequency, std::sqrt(beta * beta * ea - speed * speed), 2e-6 * m->frequency) << n << " " << speed;
      EXPECT_GT(m->kinetic_fractions[3], 0.999);
    }
  }
}

// Extensibility raises the tension (the stretched blade's mass sits farther out:
// T0 = int m Omega^2 (s + u0) ds), so the flap frequency rises, by an amount
// proportional to 1/EA (measured 0.172 / EA relative here); as EA grows it tends to the
// inextensional one (at EA = 1e8 the physical shift, 1.7e-9, is below the mesh's
// representation error of the prestress, ~1e-9 at 24 elements).
TEST(AxialDof, FlapFrequencyTendsToInextensional) {
  model::RotorModel rigid = extensible_blade(1.0);
  rigid.extensible = false;
  const double f0 = find_mode(rotating_modes(rigid, 24, 0.0), "FLAP1")->frequency;
  const double f100 = find_mode(rotating_modes(extensible_blade(100.0), 24, 0.0), "FLAP1")->frequency;
  const double f200 = find_mode(rotating_modes(extensible_blade(200.0), 24, 0.0), "FLAP1")->frequency;
  const double fbig = find_mode(rotating_modes(extensible_blade(1e8), 24, 0.0), "FLAP1")->frequency;
  EXPECT_GT(f100, f200);
  EXPECT_GT(f200, f0);
  EXPECT_NEAR((f100 - f0) / (f200 - f0), 2.0, 0.02);
  EXPECT_NEAR(fbig, f0, 1e-8 * f0);
}

}  // namespace imra::fem
