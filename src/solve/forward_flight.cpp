#include "solve/forward_flight.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <sstream>
#include <fmt/format.h>

#include "solve/fourier.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/time_integration.hpp"
#include "solve/harmonic_balance_trim.hpp"

namespace imra::solve {

namespace {

// The response with `count` extra states at rest before its own (w, w'): the airfoil states of the
// response (AIRSTAT RESPONSE YES) in the state of a blade that carries the inflow states first.
PeriodicResponse with_leading_zero_states(const PeriodicResponse& r, int count) {
  PeriodicResponse out = r;
  const int e = static_cast<int>(r.w.rows()), N = r.points();
  out.w = out.wd = Eigen::MatrixXd::Zero(count + e, N);
  if (e) out.w.bottomRows(e) = r.w, out.wd.bottomRows(e) = r.wd;
  return out;
}

Eigen::Vector2d tip_flapping(const BladeEquations& eq, const PeriodicResponse& r) {
  Eigen::VectorXd w(r.points());
  for (int j = 0; j < r.points(); ++j) w[j] = eq.tip_deflection(r.y.col(j))[1];
  const Eigen::VectorXd c = harmonics_of(w, 1);
  return {c[1], c[2]};
}

std::string trim_history(const TrimResult& t) {
  std::ostringstream s;
  s << "  coupled trim (harmonic balance + trim equations, Ceres LM):\n  iter        cost      |gradient|        |step|\n";
  for (const auto& h : t.history) {
    s << fmt::format("  {:4d}  {:12.4e}  {:12.4e}  {:12.4e}\n", h.iteration, h.cost, h.gradient, h.step);
  }
  s << "  " << t.message;
  return s.str();
}

std::string response_history(const PeriodicResponse& r) {
  std::ostringstream s;
  s << "  " << r.method << " (tolerance " << r.tolerance << "):\n  iter      max |R|       max |dx|\n";
  for (const auto& h : r.history) {
    s << fmt::format("  {:4d}  {:12.4e}  {:12.4e}  {}\n", h.iteration, h.residual, h.correction, h.note.c_str());
  }
  return s.str();
}

PeriodicResponse run_method(model::ResponseMethod m, const BladeEquations& eq, const FlightState& f,
                            const PeriodicResponse& start, const model::ResponseSpec& rs,
                            const Eigen::MatrixXd& hb_coefficients, const ParallelEquations& par,
                            QuasilinearizationChord* chord = nullptr) {
  switch (m) {
    case model::ResponseMethod::Quasilinearization: {
      QuasilinearizationOptions o;
      o.azimuths = rs.azimuths;
      o.tolerance = rs.tolerance;
      o.max_iterations = rs.max_iterations;
      o.parallel = &par;
      return quasilinearization(eq, f, start, o, chord);
    }
    case model::ResponseMethod::HarmonicBalance: {
      HarmonicBalanceOptions o;
      o.harmonics = rs.harmonics;
      o.tolerance = rs.tolerance;
      o.max_iterations = rs.max_iterations;
      o.parallel = &par;
      const TrimProblem fixed(f);
      TrimResult t = trim_harmonic_balance(eq, fixed, o, &hb_coefficients);
      PeriodicResponse r = resample(t.response, rs.azimuths);
      r.converged = t.converged;
      r.method = "harmonic balance";
      if (!t.converged) r.history.push_back({0, t.response_residual, 0.0, t.message});
      return r;
    }
    case model::ResponseMethod::TimeIntegration: {
      TimeIntegrationOptions o;
      o.azimuths = rs.azimuths;
      o.tolerance = rs.tolerance;
      o.max_revolutions = rs.max_revolutions;
      const Eigen::VectorXd x0 = start.state(0);
      return time_integration(eq, f, o, &x0);
    }
  }
  return start;
}

// CPU (std::clock: the process, all threads) and wall seconds since construction.
struct Stopwatch {
  std::clock_t cpu0 = std::clock();
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu() const { return double(std::clock() - cpu0) / CLOCKS_PER_SEC; }
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); }
};

struct PointSetup {
  model::StructuralOptions structure;
  model::TrimSpec trim;
  double mu = 0.0;
  double density_ratio = 1.0;  // air density / the deck's (SWEEP RHO)
};

// The deck's response method at the trim, and the trim corrected on its response: Newton steps on the
// trim variables with the harmonic-balance trim's reduced Jacobian (doc/theory/trim.md), each on a new
// response whose solve reuses the previous solve's A(psi) (chord method, doc/theory/periodic-response.md,
// "Chord iterations"). `response_eq` is the blade of the response (with the airfoil states of AIRSTAT
// RESPONSE YES), `eq` the quasi-steady blade of the trim. With BASE PITT the corrections also carry the
// fixed point of the inflow's moments: each response gives the rotor's mean aerodynamic moments, the
// trim's inflow takes them, until the trim residuals and the inflow mismatch are both within the
// tolerance (doc/theory/dynamic-inflow.md). fp.response.converged false: not converged (its history says why).
void correct_trim_on_response(FlightPoint& fp, TrimProblem& tp, const model::TrimSpec& ts,
                              const model::ResponseSpec& rs, const BladeEquations& eq,
                              const BladeEquations& response_eq, bool pitt_base, const ParallelEquations& par) {
  PeriodicResponse start = resample(fp.trim.response, rs.azimuths);
  if (response_eq.extra_states() > 0)  // the airfoil states start at rest
    start.w = start.wd = Eigen::MatrixXd::Zero(response_eq.extra_states(), start.points());
  QuasilinearizationChord chord;
  // The fixed points (BASE PITT, the airfoil states' loads) converge linearly: more steps.
  const int max_corrections = pitt_base || response_eq.extra_states() > 0 ? 16 : 8;
  const double lambda_ref = std::sqrt(std::max(ts.weight_coefficient, 1e-6) / 2.0);
  for (int it = 0; it <= max_corrections; ++it) {
    const Stopwatch response_clock;
    fp.response = run_method(rs.method, response_eq, fp.flight, start, rs, fp.trim.coefficients, par, &chord);
    fp.timing.response_cpu += response_clock.cpu();
    fp.timing.response_wall += response_clock.wall();
    fp.timing.response_iterations += static_cast<int>(fp.response.history.size());
    if (!fp.response.converged) return;
    fp.loads = rotor_loads(response_eq, fp.response, fp.flight);
    Eigen::VectorXd res = tp.residuals(fp.trim_variables, fp.loads, tip_flapping(eq, fp.response));
    const double rmax = res.size() ? res.cwiseAbs().maxCoeff() : 0.0;
    fp.corrections.push_back({it, rmax, fp.response.history.empty() ? 0.0 : fp.response.history.back().residual});
    double mismatch = 0.0;
    if (pitt_base) {
      const Eigen::Vector3d C = mean_inflow_loads(response_eq, fp.flight, fp.response);
      mismatch = steady_inflow_mismatch(fp.flight, C, lambda_ref);
      fp.corrections.back().inflow_mismatch = mismatch;
      if (mismatch > ts.tolerance) {
        tp.set_steady_pitt_peters(C.tail<2>());
        res = tp.residuals(fp.trim_variables, fp.loads, tip_flapping(eq, fp.response));
      }
    }
    if ((rmax <= ts.tolerance && mismatch <= ts.tolerance) || tp.size() == 0) return;
    if (it == max_corrections) {
      fp.response.converged = false;
      fp.response.history.push_back(
          {it, std::max(rmax, mismatch), 0.0,
           pitt_base ? "the trim correction did not converge (max |trim residual| " + std::to_string(rmax) +
                           ", steady Pitt-Peters inflow mismatch " + std::to_string(mismatch) + ")"
                     : "the trim correction did not converge"});
      return;
    }
    fp.trim_variables -= fp.trim.reduced_jacobian.partialPivLu().solve(res);
    fp.flight = tp.flight_state(fp.trim_variables);
    start = fp.response;
  }
}

// What builds the blade equations of a point: with other aerodynamic options, the blade with the
// inflow or airfoil states.
struct PointBlade {
  const model::RotorModel& rotor;
  const fem::ModalSolution& modes;
  const std::vector<int>& basis;
  int n_elements;
  const model::StructuralOptions& structure;
  const AeroOptions& aero;
  const aero::IndicialCoefficients& indicial;
};

// The Floquet stability of a converged point (doc/theory/floquet.md) into fp.stability (and fp.inflow,
// fp.rotor_inflow), its rows continued from the previous point's. DYNINF: the blade with the Pitt-Peters
// inflow states, linearized about the same response (doc/theory/dynamic-inflow.md, "Trim, response and
// stability"); AIRSTAT: with the airfoil states (doc/theory/unsteady-airfoil.md, "Coupling to the blade"),
// which `response_eq` already carries when they are in the response (states_in_response).
void point_stability(FlightPoint& fp, const model::ForwardFlightCase& ff, const PointBlade& blade,
                     const BladeEquations& response_eq, bool states_in_response, const ParallelEquations& par,
                     std::vector<ModeExponent>& previous) {
  StabilityOptions so;
  so.relative_tolerance = ff.stability.tolerance;
  so.route = ff.stability.route;
  so.magnus = ff.stability.magnus;
  so.parallel = &par;
  const Stopwatch stability_clock;
  std::unique_ptr<BladeEquations> with_states;
  FlightState stability_flight = fp.flight;
  // The inflow states of the DYNINF model (their labels: the model's about this point's flow).
  const std::vector<std::string> inflow_labels =
      ff.dynamic_inflow.active() ? dynamic_inflow_model(ff.dynamic_inflow, disk_flow(fp.flight)).labels()
                                 : std::vector<std::string>{};
  // The response's airfoil states (AIRSTAT RESPONSE YES) after the inflow states' place, at rest.
  const PeriodicResponse stability_response =
      ff.dynamic_inflow.active() && states_in_response
          ? with_leading_zero_states(fp.response, static_cast<int>(inflow_labels.size()))
          : fp.response;
  if (ff.dynamic_inflow.active() || (ff.aero.airfoil_states > 0 && !states_in_response)) {
    AeroOptions ai = blade.aero;
    ai.inflow_states = inflow_labels;
    ai.airfoil_states = ff.aero.airfoil_states;
    ai.indicial = blade.indicial;
    with_states = std::make_unique<BladeEquations>(blade.rotor, blade.modes, blade.basis, blade.n_elements,
                                                   blade.structure, ai);
  }
  if (ff.dynamic_inflow.active()) {
    fp.inflow = dynamic_inflow_point(*with_states, fp.flight, stability_response, ff.dynamic_inflow);
    stability_flight.inflow_states = fp.inflow->equations;
  }
  StabilityResult s = floquet_stability(with_states ? *with_states : response_eq, stability_flight, stability_response, so);
  // DYNINF ROTOR YES: all N blades coupled through the states, beside the single-blade closure.
  if (with_states && ff.dynamic_inflow.rotor)
    fp.rotor_inflow = rotor_inflow_stability(*with_states, stability_flight, stability_response, so);
  fp.timing.stability_cpu = stability_clock.cpu();
  fp.timing.stability_wall = stability_clock.wall();
  if (!previous.empty()) s.modes = mode_exponents(s.all, s.labels, &previous);
  previous = s.modes;
  fp.stability = std::move(s);
}

}  // namespace

PointBlock block_of(int points, int rank, int ranks) {
  const int base = points / ranks, extra = points % ranks;
  const int first = rank * base + std::min(rank, extra);
  return {first, first + base + (rank < extra ? 1 : 0)};
}

void continue_exponent_rows(ForwardFlightResults& results) {
  std::vector<ModeExponent> previous;
  for (FlightPoint& p : results.points) {
    if (!p.stability) continue;
    if (!previous.empty()) p.stability->modes = mode_exponents(p.stability->all, p.stability->labels, &previous);
    previous = p.stability->modes;
  }
}

ForwardFlightResults solve_forward_flight(const model::AnalysisCase& ac, const model::RotorModel& rotor,
                                          const fem::ModalSolution& modes, const std::vector<int>& basis,
                                          const std::function<void(const std::string&)>& progress, PointBlock block) {
  const model::ForwardFlightCase& ff = ac.forward;
  ForwardFlightResults out;
  AeroOptions ao;
  ao.table = ff.aero.table.get();  // parsed by the deck builder
  ao.tip_loss = ff.aero.tip_loss;
  ao.tip_mach = ff.aero.tip_mach;
  ao.noncirculatory = ff.aero.noncirculatory;
  ao.quarter_chord = ff.aero.quarter_chord;
  ao.reverse_flow = ff.aero.reverse_flow;
  ao.radial_drag = ff.aero.radial_drag;
  // AIRSTAT: the airfoil states of the stability equations only (below); the trim and response are quasi-steady.
  aero::IndicialCoefficients indicial;
  indicial.b1 *= ff.aero.airfoil_rate_scale, indicial.b2 *= ff.aero.airfoil_rate_scale;

  // The points.
  std::vector<PointSetup> points;
  std::vector<std::string> labels;
  std::vector<double> values;
  PointSetup base{ac.structure, ff.trim, ff.advance_ratio};
  if (!ff.sweep) {
    points.push_back(base);
    values.push_back(ff.advance_ratio);
    labels.push_back("mu = " + fmt::format("{:.3f}", ff.advance_ratio));
  } else {
    out.sweep = true;
    const model::SweepSpec& sw = *ff.sweep;
    // One point per sweep value: the base point with one parameter set.
    const auto sweep_values = [&](const char* name, const char* label, auto set) {
      out.sweep_parameter = name;
      for (double v : sw.values) {
        PointSetup p = base;
        set(p, v);
        points.push_back(p), values.push_back(v), labels.push_back(fmt::format(fmt::runtime(label), v));
      }
    };
    switch (sw.parameter) {
      case model::SweepParameter::AdvanceRatio:
        sweep_values("MU", "mu = {:.3f}", [](PointSetup& p, double v) { p.mu = v; });
        break;
      case model::SweepParameter::Weight:
        sweep_values("CT", "CT = {:.5f}", [](PointSetup& p, double v) { p.trim.weight_coefficient = v; });
        break;
      case model::SweepParameter::PlyAngle:
        sweep_values("PLY", "ply = {:.1f} deg",
                     [](PointSetup& p, double v) { p.structure.section.ply_angle = v * M_PI / 180.0; });
        break;
      case model::SweepParameter::Density:
        sweep_values("RHO", "rho/rho0 = {:.3f}", [](PointSetup& p, double v) { p.density_ratio = v; });
        break;
      case model::SweepParameter::Path:
        out.sweep_parameter = "PATH";
        for (int k = 0; k < 3; ++k) {
          PointSetup p = base;
          p.structure.path = k == 0   ? model::StructuralPath::Explicit
                             : k == 1 ? model::StructuralPath::SemiImplicit
                                      : model::StructuralPath::FullyImplicit;
          if (p.structure.path != model::StructuralPath::Explicit &&
              p.structure.jacobian == model::JacobianMethod::Analytic)
            p.structure.jacobian = model::JacobianMethod::Automatic;
          points.push_back(p), values.push_back(k), labels.push_back(std::string("path ") + model::path_name(p.structure.path));
        }
        break;
    }
  }

  Eigen::MatrixXd warm_c;
  Eigen::VectorXd warm_t;
  Eigen::Vector2d warm_moments = Eigen::Vector2d::Zero();
  std::vector<ModeExponent> previous;
  const size_t first = static_cast<size_t>(std::max(0, block.first));
  const size_t last = block.last < 0 ? points.size() : std::min(points.size(), static_cast<size_t>(block.last));
  for (size_t k = first; k < last; ++k) {
    const PointSetup& ps = points[k];
    if (progress) progress("point " + std::to_string(k + 1) + "/" + std::to_string(points.size()) + " (" + labels[k] + ")");
    FlightPoint fp;
    const Stopwatch point_clock;
    // Every exit of this point's iteration pushes it through `finish` (the timing filled in).
    auto finish = [&](FlightPoint&& q) {
      q.timing.point_cpu = point_clock.cpu();
      q.timing.point_wall = point_clock.wall();
      out.points.push_back(std::move(q));
    };
    fp.value = values[k];
    fp.label = labels[k];
    fp.advance_ratio = ps.mu;
    model::RotorModel point_rotor = rotor;
    point_rotor.air_density *= ps.density_ratio;
    const BladeEquations eq(point_rotor, modes, basis, ac.n_elements, ps.structure, ao);
    // AIRSTAT RESPONSE YES: the response and the trim corrections on the blade with its airfoil states
    // (doc/theory/unsteady-airfoil.md, "The states in the response and the trim"); the harmonic-balance
    // trim stays quasi-steady and is their start.
    std::unique_ptr<BladeEquations> with_airfoil;
    if (ff.aero.airfoil_states > 0 && ff.aero.airfoil_states_in_response) {
      AeroOptions aa = ao;
      aa.airfoil_states = ff.aero.airfoil_states;
      aa.indicial = indicial;
      with_airfoil = std::make_unique<BladeEquations>(point_rotor, modes, basis, ac.n_elements, ps.structure, aa);
    }
    const BladeEquations& response_eq = with_airfoil ? *with_airfoil : eq;
    const ParallelEquations par(ac.threads > 0 ? ac.threads : hardware_threads());
    if (out.mode_labels.empty()) {
      out.mode_labels = eq.mode_labels();
      out.mode_frequencies = eq.mode_frequencies();
    }
    const model::TrimSpec& ts = ps.trim;
    TrimProblem tp(eq, ts, ps.mu);
    // DYNINF BASE PITT: the trim flies on the steady Pitt-Peters inflow, its moments held from the last
    // converged point (zero at the first) and iterated with the response below.
    const bool pitt_base = ff.dynamic_inflow.active() && ff.dynamic_inflow.steady_base && tp.size() > 0;
    if (pitt_base) tp.set_steady_pitt_peters(warm_moments);
    if (out.trim_variable_names.empty()) {
      out.trim_variable_names = tp.variable_names();
      out.trim_residual_names = tp.residual_names();
    }
    HarmonicBalanceOptions ho;
    ho.harmonics = ff.response.harmonics;
    ho.tolerance = ts.tolerance;
    ho.max_iterations = ts.max_iterations;
    ho.parallel = &par;
    try {
      fp.trim = trim_harmonic_balance(eq, tp, ho, warm_c.size() ? &warm_c : nullptr, warm_t.size() ? &warm_t : nullptr);
    } catch (const std::exception& e) {
      fp.status = "trim failed";
      fp.failure = e.what();
      finish(std::move(fp));
      continue;
    }
    if (!fp.trim.converged) {
      fp.status = "trim failed";
      fp.failure = "the trim did not converge:\n" + trim_history(fp.trim);
      finish(std::move(fp));
      continue;
    }
    warm_c = fp.trim.coefficients;
    warm_t = fp.trim.variables;
    fp.trim_variables = fp.trim.variables;
    fp.flight = fp.trim.flight;
    fp.shaft_angles = tp.shaft_angles(fp.trim_variables);

    // The deck's response method at the trim, and the trim corrected on its response.
    try {
      const model::ResponseSpec& rs = ff.response;
      correct_trim_on_response(fp, tp, ts, rs, eq, response_eq, pitt_base, par);
      fp.shaft_angles = tp.shaft_angles(fp.trim_variables);
      if (pitt_base && fp.response.converged) warm_moments = tp.steady_pitt_peters_moments();
      if (!fp.response.converged) {
        fp.status = "response failed";
        fp.failure = "the periodic response did not converge:\n" + response_history(fp.response);
        finish(std::move(fp));
        continue;
      }
      if (ff.response.cross_check) {
        for (auto m : {model::ResponseMethod::Quasilinearization, model::ResponseMethod::HarmonicBalance,
                       model::ResponseMethod::TimeIntegration}) {
          if (m == rs.method) continue;
          CrossCheck c;
          c.method = model::response_method_name(m);
          const PeriodicResponse other = run_method(m, eq, fp.flight, resample(fp.trim.response, rs.azimuths), rs,
                                                    fp.trim.coefficients, par);
          c.converged = other.converged;
          c.reference = fp.response.y.cwiseAbs().maxCoeff();
          if (other.converged) c.max_difference = (other.y - fp.response.y).cwiseAbs().maxCoeff();
          c.note = other.history.empty() ? "" : std::to_string(other.history.size()) + " iterations";
          fp.checks.push_back(c);
        }
      }
    } catch (const std::exception& e) {
      fp.status = "response failed";
      fp.failure = e.what();
      finish(std::move(fp));
      continue;
    }

    if (ff.hub_loads.requested) fp.hub = vibratory_hub_loads(response_eq, fp.response, fp.flight, ff.hub_loads.multiples);
    fp.tip.resize(3, fp.response.points());
    for (int j = 0; j < fp.response.points(); ++j) fp.tip.col(j) = eq.tip_deflection(fp.response.y.col(j));

    if (ff.stability.requested) {
      try {
        point_stability(fp, ff, PointBlade{point_rotor, modes, basis, ac.n_elements, ps.structure, ao, indicial},
                        response_eq, with_airfoil != nullptr, par, previous);
      } catch (const std::exception& e) {
        fp.status = "stability failed";
        fp.failure = e.what();
      }
    }
    finish(std::move(fp));
  }
  return out;
}

}  // namespace imra::solve
