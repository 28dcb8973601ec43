#pragma once
// The exact closure of the inflow states (doc/theory/dynamic-inflow.md, "All N blades"): the Floquet
// exponents of the whole N-bladed rotor, every blade the same periodic response shifted by 2 pi k / N,
// the blades coupled through the K fixed-frame inflow states (Pitt–Peters: 3; Peters–He) they all drive and all see,
//   x_k' = A_bb(psi_k) x_k + A_bw(psi_k) w,                     psi_k = psi + 2 pi k / N,
//   w'   = sum_k [A_wb(psi_k) x_k + D(psi_k) w] - M^-1 L^-1 w,   k = 0 .. N - 1,
// with the blocks of the single blade's state matrix (solve/blade_equations.hpp, the extra-state block)
// evaluated with the closure weights (k_T, k_M) = (1, 1): one blade's own share of the rotor loads
// (A_wb, and D, its loads' dependence on the inflow), and with (0, 0) for -M^-1 L^-1. The transition
// matrix over one revolution has 2 n N + K columns. Each exponent is identified by its mode (the
// modal participation summed over the blades), its interblade phase group p (the discrete Fourier
// component e^{2 pi i p k / N} of the blade amplitudes that dominates) and the inflow states' share.
// Of a conjugate pair the member with the frequency +omega (omega the mode's rotating frequency) is
// the row; with it p = 0 is the collective group, p = 1 the regressive mode (fixed-frame frequency
// |omega - 1|), p = N - 1 the progressive (omega + 1), p = N/2 the differential, the others
// reactionless. No single-blade closure (DYNINF CLOSURE) is exact for every group; this is the
// reference they are measured against.
#include <string>
#include <vector>

#include "solve/blade_equations.hpp"
#include "solve/floquet.hpp"
#include "solve/periodic_response.hpp"
#include "solve/stability.hpp"

namespace imra::solve {

struct RotorExponent {
  CharacteristicExponent exponent;  // eta per rev; Im as ln gives it
  double frequency = 0.0;           // resolved, signed: +omega or -omega of the dominant mode (inflow: 0)
  int mode = -1;                    // dominant degree of freedom, an index into state_labels
  std::vector<double> participation;  // per basis mode, the K inflow states, each blade's extra states; sums to 1
  int group = 0;                    // p: the dominant interblade phase group
  std::vector<double> group_share;  // per p = 0..N-1 of the blade part; sums to 1
  std::string label;                // "LAG1 p=0" (the dominant state and group)
};

struct RotorInflowStability {
  int blades = 0, modes = 0, states = 0;  // N, n, 2 n N + K
  std::vector<std::string> state_labels;  // the basis modes, the inflow states (INFL0 ... or A0_1 ...), then the blade's extra states (AIRF1, ...)
  std::vector<RotorExponent> exponents;   // least stable first
  long steps = 0;                         // transition-matrix integrator steps
  // The row of (mode, group): the exponent with frequency >= 0 and the largest share of both (nullptr: none).
  const RotorExponent* find(int mode, int group) const;
};

// `eq`: the blade equations with the inflow states (AeroOptions::inflow_states, the extra-state block's
// first three; any further extra states, rotating-frame ones such as airfoil states, are each blade's
// own); `f`: the flight state with the inflow-state equations (M, L^-1; the closure weights are
// replaced); `r`: the periodic response. Throws std::invalid_argument when eq has no inflow states or
// f no inflow-state equations.
RotorInflowStability rotor_inflow_stability(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                            const StabilityOptions& options);

// The name of an interblade phase group of N blades: "collective", "regressive" (p = 1), "progressive"
// (p = N - 1), "differential" (p = N/2), "reactionless p = k"; of a real exponent (p and N - p one group)
// "cyclic p = 1 / 3".
std::string interblade_group_name(int p, int blades, bool real = false);

}  // namespace imra::solve
