#pragma once
// Convergence of the Floquet exponents with the modal basis (MODES CHECK YES;
// doc/theory/modal-basis-convergence.md): every stability point of the
// forward-flight analysis re-solved (trim, periodic response, Floquet) with two
// enlarged bases, CHKADD and 2 CHKADD more modes of each kind, and per mode of
// the deck's basis Re eta for each basis and its change. A mode whose Re eta
// moves by more than the tolerance between the deck's basis and the largest is
// warned about.
#include <string>
#include <vector>

#include "fem/rotating_modes.hpp"
#include "model/analysis_case.hpp"
#include "solve/forward_flight.hpp"

namespace imra::solve {

struct BasisLevel {
  int n_lag = 0, n_flap = 0, n_torsion = 0;
  int size() const { return n_lag + n_flap + n_torsion; }
  std::string failure;  // non-empty: this basis could not be solved (why)
};

struct BasisConvergenceRow {
  std::string point;               // the flight point's label
  std::string mode;                // a mode of the deck's basis
  std::vector<double> real;        // Re eta per basis (NaN: not available)
  std::vector<double> frequency;   // resolved frequency per basis
  double change = 0.0;             // Re eta (largest basis) - Re eta (deck's basis)
  double relative_change = 0.0;    // |change| / max(|Re eta (largest)|, 1e-4)
  bool exceeds = false;            // relative_change > tolerance
};

struct BasisConvergence {
  double tolerance = 0.02;
  std::vector<BasisLevel> levels;  // [0] the deck's basis, then the enlarged ones
  std::vector<BasisConvergenceRow> rows;
  std::vector<std::string> warnings;
};

// The floor of |Re eta| in the relative change (per rev): below it the change is absolute.
inline constexpr double kBasisCheckFloor = 1e-4;

// `main`: the deck's own results (basis `basis`). Points without stability are skipped.
BasisConvergence check_basis_convergence(const model::AnalysisCase& ac, const model::RotorModel& rotor,
                                         const fem::ModalSolution& modes, const ForwardFlightResults& main);

}  // namespace imra::solve
