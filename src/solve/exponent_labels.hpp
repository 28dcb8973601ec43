#pragma once
// Every characteristic exponent of a stability point, with what it is
// (doc/theory/floquet.md, "Every exponent and its label"):
//   - both members of each complex pair (the conjugate with the negative frequency)
//     and every real multiplier;
//   - the resolved frequency: a complex exponent's against the averaged system
//     A0 = mean A(psi); a real exponent's is locked at k/2 per rev (Lambda > 0:
//     an integer, Lambda < 0: a half-integer), the k/2 nearest the A0 frequency of
//     the mode that dominates it;
//   - the modal participation (velocities weighted by 1/|eta| at that frequency);
//   - a label only where the participation supports it (share of its mode >= 1/2),
//     otherwise "mixed" with the two largest shares.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "solve/floquet.hpp"

namespace imra::solve {

// The share of the largest mode above which an exponent is labelled by it.
inline constexpr double kLabelShare = 0.5;

// A real multiplier (Im Lambda negligible against |Lambda|).
bool is_real_multiplier(const CharacteristicExponent& c);

// All exponents, identified: frequency resolved (with its sign: the conjugate
// member of a pair has the negative one), participation, dominant mode.
// `A0`: the averaged system (2n + e square: e extra first-order states, e.g. the inflow states,
// which get participations of their own after the n modes); `vacuum`: the basis' n rotating
// frequencies (the estimate of a mode that no eigenvalue of A0 is dominated by; 0 for an extra state).
std::vector<IdentifiedExponent> identify_all_exponents(const std::vector<CharacteristicExponent>& exps,
                                                       const Eigen::MatrixXd& A0, const std::vector<double>& vacuum);

// The locked frequency of a real exponent: Im(eta) + k (k >= 0, so 0, 1, 2, ... for
// Lambda > 0 and 1/2, 3/2, ... for Lambda < 0) nearest `estimate`.
double locked_frequency(const CharacteristicExponent& c, double estimate);

struct ExponentLabel {
  std::string text;      // "LAG1", or "mixed FLAP2 95% / TORS1 5%"
  bool supported = false;
  std::string first, second;         // the two largest modes
  double first_share = 0.0, second_share = 0.0;
};
// `row`: the mode the exponent is listed under (-1: none). Supported: the row's mode (or, without
// a row, the largest) has the largest share and at least kLabelShare; otherwise "mixed" with the
// largest share and the row's mode (or the second largest).
ExponentLabel label_exponent(const std::vector<double>& participation, const std::vector<std::string>& labels,
                             int row = -1);

}  // namespace imra::solve
