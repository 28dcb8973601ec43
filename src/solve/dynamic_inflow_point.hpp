#pragma once
// The inflow states of one flight point (DYNINF card; doc/theory/dynamic-inflow.md): the Pitt–Peters
// diagnostics and the stability's states of the spec's model (Pitt–Peters or Peters–He):
// the perturbation model about the point's trimmed momentum inflow, the closure's loads, and the
// steady inflow the rotor's mean loads give (the check that the steady part is the trim's inflow).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "aero/dynamic_inflow.hpp"
#include "model/forward_flight.hpp"
#include "solve/blade_equations.hpp"
#include "solve/periodic_response.hpp"

namespace imra::solve {

struct DynamicInflowPoint {
  model::DynamicInflowSpec spec;
  aero::PittPeters model;                 // M (times MSCALE), L = Lbar / V about the trim's flow
  aero::InflowStateEquations equations;   // what the stability's flight state carries (the spec's model)
  // The mean over the response of the rotor's aerodynamic loads (C_T, C_c, C_s): N times the mean of
  // the blade's thrust and resolved flap moment (exact for N identical blades in periodic motion).
  Eigen::Vector3d mean_loads = Eigen::Vector3d::Zero();
  // The trim's induced inflow as states: lambda_i (1, kx, ky) (uniform or Drees).
  Eigen::Vector3d trim_states = Eigen::Vector3d::Zero();
  // The steady Pitt–Peters inflow of mean_loads (aero::steady_pitt_peters).
  Eigen::Vector3d steady_states = Eigen::Vector3d::Zero();
  // The pN/rev inflow the response does not carry (doc/theory/dynamic-inflow.md, "The pN/rev inflow"):
  // the rotor's pN/rev aerodynamic loads (N times the blade's pN/rev harmonic; the other harmonics cancel
  // between the blades) and the states' periodic answer to them, (i pN M + L^-1) w_pN = C_pN, for
  // p = 1, 2, ... while p N < points / 2 of the response grid: C(psi) = Re(C_pN e^{i p N psi}).
  struct Harmonic {
    int order = 0;                 // p N
    Eigen::Vector3cd loads = Eigen::Vector3cd::Zero();   // C_pN (complex amplitude)
    Eigen::Vector3cd states = Eigen::Vector3cd::Zero();  // w_pN
  };
  std::vector<Harmonic> harmonics;
};

// The finite-state model of the spec (Pitt–Peters or Peters–He, apparent mass times MSCALE) about the flow.
aero::FiniteStateInflow dynamic_inflow_model(const model::DynamicInflowSpec& spec, const aero::DiskFlow& flow);
// The flow through the disk of a flight state: mu, the total inflow and its induced part.
aero::DiskFlow disk_flow(const FlightState& f);

// `eq`: the blade equations with the spec's inflow states (AeroOptions::inflow_states); `f`: the trimmed
// flight state; `r`: the periodic response (without the states).
DynamicInflowPoint dynamic_inflow_point(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                        const model::DynamicInflowSpec& spec);

// The mean over the response r of the rotor's aerodynamic loads (C_T, C_c, C_s) that drive the inflow:
// N times the mean of the blade's aerodynamic thrust and resolved flap moment (the N identical blades
// at their own azimuths; exact for a periodic response).
Eigen::Vector3d mean_inflow_loads(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r);

// DYNINF BASE PITT: how far the trim's inflow lambda_i (1, kx, ky) is from the steady Pitt–Peters
// inflow of the mean loads C (aero::steady_pitt_peters), max over the three states, per lambda_ref.
double steady_inflow_mismatch(const FlightState& f, const Eigen::Vector3d& C, double lambda_ref);

// The interblade phase group of a closure for N blades (aero::InflowStateEquations::group): collective 0,
// cyclic 1, differential N / 2, coincident -1 (every harmonic).
int closure_group(model::InflowClosure c, int n_blades);

// The closure weights (k_T, k_M) of a closure for N blades.
Eigen::Vector2d closure_weights(model::InflowClosure c, int n_blades);

}  // namespace imra::solve
