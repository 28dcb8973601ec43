// Warnings that mean something: each warns only when its condition
// holds, and both sides are tested.
//   - TRIM KIND PRESCR with momentum inflow in hover: only when the prescribed pitch
//     makes no blade-element thrust at zero inflow (doc/theory/inflow.md);
//   - AIRFOIL MTIP = 0 with a C81 table: only when the table has more than one Mach number;
//   - DYNINF: BASE PITT with INFLOW DREES (the distribution is replaced), BASE MOMENT without FLOQUET
//     (the states act on the stability only), ROTOR YES without FLOQUET.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "aero/inflow.hpp"
#include "deck/deck_checker.hpp"
#include "deck/model_builder.hpp"
#include "model/uniform_rotor.hpp"

namespace imra::deck {
namespace {
namespace fs = std::filesystem;

fs::path scratch() {
  fs::path d = fs::temp_directory_path() /
               ("imra_ffwarn_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// A small hover deck (the baseline blade, nondimensional) with the given extra cards.
std::string deck_text(const std::string& extra) {
  return "UNITS   NONDIM\n"
         "ROTOR   4       1.0     1.0     0.0     0.0\n"
         "BLSTA   0.0     1.0     0.0106  0.0301  0.00191         0.0     0.025\n"
         "+       0.0     0.0     0.055   0.0\n"
         "BLSTA   1.0     1.0     0.0106  0.0301  0.00191         0.0     0.025\n"
         "+       0.0     0.0     0.055   0.0\n"
         "AERO    6.2831850.01    0.0     5.5\n"
         "FLIGHT  0.0     0.005\n"
         "MESH    6\n" +
         extra + "ENDDATA\n";
}

std::vector<std::string> warnings_of(const std::string& path) {
  Diagnostics diag;
  const Deck d = read_deck(path, diag);
  EXPECT_FALSE(diag.has_errors());
  (void)build_analysis_case(d, diag);
  EXPECT_FALSE(diag.has_errors());
  std::vector<std::string> w;
  for (const auto& x : diag.all())
    if (x.severity == Severity::Warning) w.push_back(x.message);
  return w;
}

bool mentions(const std::vector<std::string>& w, const std::string& s) {
  for (const auto& m : w)
    if (m.find(s) != std::string::npos) return true;
  return false;
}

TEST(ForwardFlightWarnings, HoverPrescribedPitchWarnsOnlyWithoutThrust) {
  const fs::path dir = scratch();
  const std::string trim = "TRIM    PRESCR          UNIFORM\n";
  const auto with8 = warnings_of(write(dir / "t8.deck", deck_text(trim + "CONTROL 8.0\n")));
  EXPECT_FALSE(mentions(with8, "singular")) << "theta0 = 8 deg makes thrust";
  const auto with0 = warnings_of(write(dir / "t0.deck", deck_text(trim + "CONTROL 0.0\n")));
  EXPECT_TRUE(mentions(with0, "singular"));
  const auto neg = warnings_of(write(dir / "tm.deck", deck_text(trim + "CONTROL -2.0\n")));
  EXPECT_TRUE(mentions(neg, "singular"));
  // a given inflow needs no thrust
  const auto given = warnings_of(write(dir / "tg.deck", deck_text("TRIM    PRESCR          GIVEN\n+       "
                                                                  "                0.01\nCONTROL 0.0\n")));
  EXPECT_FALSE(mentions(given, "singular"));
}

TEST(ForwardFlightWarnings, BladeElementThrustAtZeroInflow) {
  // Uniform blade, no twist: C_T0 = N_b a c theta0 / (6 pi) (int_0^1 x^2 dx = 1/3).
  model::RotorModel r = model::baseline_rotor();
  const double c = r.blade.at(0.5).chord, th = 0.14;
  EXPECT_NEAR(aero::blade_element_thrust_at_zero_inflow(r, th),
              r.n_blades * r.airfoil.lift_slope * c * th / (6 * std::numbers::pi), 1e-14);
  // with a linear twist -0.2 rad to the tip: int x^2 (theta0 - 0.2 x) = theta0/3 - 0.05
  model::RotorModel t = model::baseline_rotor(-0.2);
  EXPECT_NEAR(aero::blade_element_thrust_at_zero_inflow(t, th),
              t.n_blades * t.airfoil.lift_slope * c * (th / 3 - 0.05) / (2 * std::numbers::pi), 1e-14);
}

// A full-circle C81 table, each block with `mach` Mach numbers (3 angles).
std::string c81(int mach) {
  auto f7 = [](const std::string& s) { return std::string(7 - s.size(), ' ') + s; };
  const std::string m = " " + std::to_string(mach) + " 3";
  std::string t = "ONE OR MORE MACH" + std::string(14, ' ') + m + m + m + "\n";
  for (int b = 0; b < 3; ++b) {
    std::string ml = f7("");
    for (int j = 0; j < mach; ++j) ml += f7(std::to_string(j) + ".3");
    t += ml + "\n";
    for (const char* a : {"-180.", "0.", "180."}) {
      std::string l = f7(a);
      for (int j = 0; j < mach; ++j) l += f7(b == 1 ? "0.01" : "0.0");
      t += l + "\n";
    }
  }
  return t;
}

TEST(ForwardFlightWarnings, TipMachZeroWarnsOnlyForATableWithMachDependence) {
  const fs::path dir = scratch();
  write(dir / "one.c81", c81(1));
  write(dir / "two.c81", c81(2));
  const std::string trim = "TRIM    PRESCR          UNIFORM\nCONTROL 8.0\n";
  const auto one = warnings_of(write(dir / "a1.deck", deck_text(trim + "AIRFOIL one.c81\n")));
  EXPECT_FALSE(mentions(one, "Mach 0 everywhere"));
  const auto two = warnings_of(write(dir / "a2.deck", deck_text(trim + "AIRFOIL two.c81\n")));
  EXPECT_TRUE(mentions(two, "Mach 0 everywhere"));
  const auto two_m = warnings_of(write(dir / "a3.deck", deck_text(trim + "AIRFOIL two.c81 0.6\n")));
  EXPECT_FALSE(mentions(two_m, "Mach 0 everywhere"));
}

TEST(ForwardFlightWarnings, DynamicInflowWarnsWhereTheCardDoesLessThanItSays) {
  const fs::path dir = scratch();
  const std::string uniform = "TRIM    PRESCR          UNIFORM\nCONTROL 8.0\n";
  const std::string drees = "TRIM    PRESCR          DREES\nCONTROL 8.0\n";
  const auto pitt = warnings_of(write(dir / "p.deck", deck_text(uniform + "FLOQUET\nDYNINF  PITT\n")));
  EXPECT_FALSE(mentions(pitt, "DREES"));
  EXPECT_FALSE(mentions(pitt, "FLOQUET"));
  const auto on_drees = warnings_of(write(dir / "d.deck", deck_text(drees + "FLOQUET\nDYNINF  PITT\n")));
  EXPECT_TRUE(mentions(on_drees, "replaces the TRIM card's DREES"));
  const auto kept = warnings_of(write(dir / "k.deck", deck_text(drees + "FLOQUET\nDYNINF, PITT, , , MOMENT\n")));
  EXPECT_FALSE(mentions(kept, "DREES"));
  // Without FLOQUET: BASE PITT still acts on the trim; BASE MOMENT and ROTOR YES do nothing.
  const auto trim_only = warnings_of(write(dir / "t.deck", deck_text(uniform + "DYNINF  PITT\n")));
  EXPECT_FALSE(mentions(trim_only, "FLOQUET"));
  const auto moment = warnings_of(write(dir / "m.deck", deck_text(uniform + "DYNINF, PITT, , , MOMENT\n")));
  EXPECT_TRUE(mentions(moment, "stability analysis only"));
  const auto rotor = warnings_of(write(dir / "r.deck", deck_text(uniform + "DYNINF, PITT, , , , YES\n")));
  EXPECT_TRUE(mentions(rotor, "ROTOR) = YES needs the FLOQUET card"));
  // The Peters-He truncation given with PITT does nothing; with PETERS it is the model's.
  const auto harms = warnings_of(write(dir / "h.deck", deck_text(uniform + "FLOQUET\nDYNINF, PITT, , , , , 4\n")));
  EXPECT_TRUE(mentions(harms, "HARMS) is a Peters-He truncation: it is ignored with MODEL = PITT"));
  EXPECT_FALSE(mentions(harms, "POWER"));
  const auto peters = warnings_of(write(dir / "ph.deck", deck_text(uniform + "FLOQUET\nDYNINF, PETERS, , , , , 4, 4\n")));
  EXPECT_FALSE(mentions(peters, "truncation"));
}

}  // namespace
}  // namespace imra::deck
