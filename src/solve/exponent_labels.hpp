#pragma once
// Every characteristic exponent of a stability point, with what it is
// (doc/theory/floquet.md, "Every exponent and its label"):
//   - both members of each complex pair (the conjugate with the negative frequency)
//     and every real multiplier;
//   - the modal participation: each mode's share of the energy of the Floquet mode over the
//     period, harmonic by harmonic (solve/floquet_modes.hpp);
//   - the resolved frequency: Im eta + h at the harmonic h where the dominant mode moves most
//     (a real exponent's is locked at k/2 per rev: Lambda > 0 an integer, Lambda < 0 a half-integer);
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

// All exponents, identified by the harmonic content of their Floquet modes (solve/floquet_modes.hpp):
// participation (the modes' energy shares over the period, then the extra first-order states', e.g.
// inflow or airfoil states), dominant mode, and the frequency at which that mode moves most (signed:
// the conjugate member of a pair has the negative one; a real multiplier's is locked at k/2 >= 0).
// `samples`: Phi(2 pi k / K), k = 0 .. K - 1, of the transition-matrix integration; empty for the
// exponents of a constant system (eigenvalues of A: Im eta is the frequency). `vacuum`: the basis'
// n rotating frequencies (the modes' stiffness in the energy weights).
std::vector<IdentifiedExponent> identify_all_exponents(const std::vector<CharacteristicExponent>& exps,
                                                       const std::vector<Eigen::MatrixXd>& samples,
                                                       const std::vector<double>& vacuum);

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
