#include "solve/frequency_tuning.hpp"

#include <ceres/ceres.h>

#include <cmath>

#include "fem/rotating_modes.hpp"

namespace imra::solve {

namespace {

model::RotorModel scaled(const model::RotorModel& base, const std::vector<model::TuneTarget>& t, const double* logf) {
  model::RotorModel r = base;
  for (size_t i = 0; i < t.size(); ++i) {
    const double f = std::exp(logf[i]);
    switch (t[i].param) {
      case model::TunedStiffness::EiFlap: r.blade.scale_ei_flap(f); break;
      case model::TunedStiffness::EiLag: r.blade.scale_ei_lag(f); break;
      case model::TunedStiffness::Gj: r.blade.scale_gj(f); break;
    }
  }
  return r;
}

// Residuals: reached minus target frequency, per rev. Unknowns: log of the factors
// (keeps them positive and the problem well scaled).
struct FrequencyResiduals {
  const model::RotorModel* base;
  const std::vector<model::TuneTarget>* targets;
  int n_elements;
  double pitch;
  bool operator()(double const* const* p, double* res) const {
    const model::RotorModel r = scaled(*base, *targets, p[0]);
    const fem::ModalSolution s = fem::rotating_modes(r, n_elements, pitch);
    for (size_t i = 0; i < targets->size(); ++i) {
      const fem::Mode* m = fem::find_mode(s, (*targets)[i].mode_label);
      if (!m) return false;  // the label vanished at this trial point: Ceres shortens the step
      res[i] = m->frequency - (*targets)[i].target;
    }
    return true;
  }
};

struct History : ceres::IterationCallback {
  std::vector<TuningIteration>* out;
  explicit History(std::vector<TuningIteration>* o) : out(o) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    out->push_back({s.iteration, s.cost, std::sqrt(2.0 * s.cost)});
    // Stop once the worst frequency error is well inside the tolerance.
    return std::sqrt(2.0 * s.cost) < 0.01 * kTuneTolerance ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                                           : ceres::SOLVER_CONTINUE;
  }
};

}  // namespace

TuningResult tune_frequencies(model::RotorModel& rotor, const std::vector<model::TuneTarget>& targets, int n_elements,
                              double pitch) {
  TuningResult out;
  const int n = static_cast<int>(targets.size());
  std::vector<double> logf(static_cast<size_t>(n), 0.0);

  auto* cost = new ceres::DynamicNumericDiffCostFunction<FrequencyResiduals, ceres::CENTRAL>(
      new FrequencyResiduals{&rotor, &targets, n_elements, pitch});
  cost->AddParameterBlock(n);
  cost->SetNumResiduals(n);
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, logf.data());

  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.max_num_iterations = 50;
  opt.function_tolerance = 1e-16;
  opt.parameter_tolerance = 1e-14;
  opt.gradient_tolerance = 1e-16;
  opt.logging_type = ceres::SILENT;
  History cb(&out.history);
  opt.callbacks.push_back(&cb);
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);
  out.report = summary.BriefReport();

  // Verify independently of Ceres' own termination test.
  const model::RotorModel tuned = scaled(rotor, targets, logf.data());
  const fem::ModalSolution s = fem::rotating_modes(tuned, n_elements, pitch);
  double worst = 0.0;
  bool all_found = true;
  for (int i = 0; i < n; ++i) {
    out.factors.push_back(std::exp(logf[static_cast<size_t>(i)]));
    const fem::Mode* m = fem::find_mode(s, targets[static_cast<size_t>(i)].mode_label);
    if (!m) {
      all_found = false;
      out.frequencies.push_back(std::nan(""));
      continue;
    }
    out.frequencies.push_back(m->frequency);
    worst = std::max(worst, std::abs(m->frequency - targets[static_cast<size_t>(i)].target));
  }
  out.converged = summary.IsSolutionUsable() && all_found && worst < kTuneTolerance;
  if (out.converged) rotor = tuned;
  return out;
}

}  // namespace imra::solve
