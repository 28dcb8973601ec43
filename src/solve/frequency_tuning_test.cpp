#include "solve/frequency_tuning.hpp"

#include <gtest/gtest.h>

#include "fem/rotating_modes.hpp"
#include "model/uniform_rotor.hpp"

namespace imra::solve {

namespace {
model::RotorModel blade() {
  model::SectionProperties p;
  p.ei_flap = 0.008;
  p.ei_lag = 0.04;
  p.gj = 0.002;
  p.km2 = 0.025;
  return model::uniform_rotor(p);
}
}  // namespace

// The tuned model, solved again independently, has the target frequencies.
TEST(FrequencyTuning, HitsTargets) {
  model::RotorModel r = blade();
  std::vector<model::TuneTarget> t{{"FLAP1", 1.12, model::TunedStiffness::EiFlap},
                                   {"LAG1", 0.73, model::TunedStiffness::EiLag},
                                   {"TORS1", 3.17, model::TunedStiffness::Gj}};
  TuningResult res = tune_frequencies(r, t, 8, 0.0);
  ASSERT_TRUE(res.converged) << res.report;
  const fem::ModalSolution s = fem::rotating_modes(r, 8, 0.0);
  EXPECT_NEAR(fem::find_mode(s, "FLAP1")->frequency, 1.12, 1e-8);
  EXPECT_NEAR(fem::find_mode(s, "LAG1")->frequency, 0.73, 1e-8);
  EXPECT_NEAR(fem::find_mode(s, "TORS1")->frequency, 3.17, 1e-8);
  // Uniform blade: the lag frequency alone fixes EI_lag: nu_lag^2 + 1 = flap-like frequency^2.
  EXPECT_NEAR(r.blade.at(0.3).ei_lag, 0.04 * res.factors[1], 1e-15);
}

// With k_m1 = 0 the rotating torsion frequency is at least 1/rev: 0.5 is
// unreachable, so tuning reports failure and leaves the model untouched.
TEST(FrequencyTuning, UnreachableTargetIsReported) {
  model::RotorModel r = blade();
  const double gj0 = r.blade.at(0.5).gj;
  std::vector<model::TuneTarget> t{{"TORS1", 0.5, model::TunedStiffness::Gj}};
  TuningResult res = tune_frequencies(r, t, 6, 0.0);
  EXPECT_FALSE(res.converged);
  EXPECT_FALSE(res.history.empty());
  EXPECT_DOUBLE_EQ(r.blade.at(0.5).gj, gj0);
}

}  // namespace imra::solve
