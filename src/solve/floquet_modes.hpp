#pragma once
// The harmonic content of a Floquet mode (doc/theory/floquet.md, "The harmonic content of a Floquet
// mode"). A characteristic exponent eta with eigenvector v of Phi(T) has the solution
//   x(psi) = Phi(psi) v = exp(eta psi) p(psi),   p periodic (eta the principal value of ln Lambda / T),
// and p(psi) = sum_h P_h exp(i h psi): the solution moves at the frequencies Im eta + h, each
// state with its own harmonic amplitudes. With the mass-normalised modes of the basis (generalised
// mass 1, stiffness omega_j^2) the energy of mode j in harmonic h is
//   E_jh = omega_j^2 |Y_jh|^2 + |V_jh|^2       (Y, V: the harmonics of y_j and ydot_j),
// an extra first-order state (inflow, airfoil state: a normal velocity) counts as a velocity,
// E_kh = |W_kh|^2. The participation of a state is its share of sum_h E, the exponent's mode the
// largest share, and its frequency Im eta + h* at the harmonic h* where that mode moves most.
// A snapshot of v alone (psi = 0) cannot tell a mode's content at its own frequency from a
// neighbour's content at a shifted harmonic: in forward flight the torsion exponent's v is mostly
// the flap mode driven at Im eta - 2, near the flap frequency.
#include <Eigen/Dense>
#include <vector>

#include "solve/floquet.hpp"

namespace imra::solve {

struct FloquetModeContent {
  std::vector<double> participation;  // n modes, then the extra states; sums to 1
  int mode = -1;                      // the largest share
  double frequency = 0.0;             // Im eta + h* (per rev; a real multiplier's: >= 0)
  int harmonic = 0;                   // h*
};

// How the states of a system weigh: state i belongs to group[i] (a mode, an extra state) with the
// energy weight weight[i] (omega_j^2 for a modal displacement, 1 for a modal rate or a first-order
// state), E_gh = sum_{i in g} weight_i |P_ih|^2.
struct StateWeights {
  std::vector<int> group;
  std::vector<double> weight;
  int groups = 0;
};
// One blade's state (y, ydot, w): n modes of frequencies omega (per rev), then `extra` states.
StateWeights blade_state_weights(const std::vector<double>& omega, int extra);

// `samples`: Phi(2 pi k / K), k = 0 .. K - 1 (Phi(0) = I), K >= 1; K = 1 (or a constant system's
// eigenvector, Phi = I): the content of v itself at frequency Im eta, or at the constant system's
// exact frequency (CharacteristicExponent::exact_frequency).
FloquetModeContent floquet_mode_content(const CharacteristicExponent& c, const std::vector<Eigen::MatrixXd>& samples,
                                        const StateWeights& weights);
// The same for one blade's state (blade_state_weights(omega, extra)).
FloquetModeContent floquet_mode_content(const CharacteristicExponent& c, const std::vector<Eigen::MatrixXd>& samples,
                                        const std::vector<double>& omega, int extra);

}  // namespace imra::solve
