#pragma once
// The transition matrix of x' = A(psi) x by the fourth-order Magnus integrator
// (doc/theory/floquet.md, "Magnus integrator"): on a step [t, t + h], with A1, A2 at the
// two Gauss points t + (1/2 -+ sqrt(3)/6) h,
//   Omega = h/2 (A1 + A2) + (sqrt(3)/12) h^2 [A2, A1],   Phi(t + h) = exp(Omega) Phi(t).
// Exact for constant A whatever the step (hover, any stiffness); for periodic A its error is
// O(h^4) globally. The step count is not guessed: every output interval gets S equal steps,
// S is doubled until the Richardson estimate |Phi_2S - Phi_S| / 15 at every output is within
// rtol |Phi| + atol, and Phi_2S is returned. The period is cut in two segments (at the output
// nearest its middle) marched concurrently from the identity and chained; the cut does not depend
// on the thread count, so neither do the numbers.
#include <Eigen/Dense>
#include <vector>

#include "solve/cvode_integrator.hpp"
#include "solve/transition_matrix.hpp"

namespace imra::solve {

struct MagnusOptions {
  int initial_steps = 64;   // steps per period of the first try
  int max_steps = 1 << 16;  // per period; past it a SolverError with the error history
  int order = 6;            // 6 (three Gauss points) or 4 (two Gauss points)
  int threads = 2;          // the two segments of the period marched concurrently (same numbers for any count)
  // The error estimate of the step doubling on the last output only (the others are samples, e.g.
  // of the Floquet modes' harmonic content, solve/floquet_modes.hpp); false: on every output.
  bool check_last_only = false;
};

// Phi(psi_k) at the increasing azimuths `times` (> 0). `o` gives the tolerances. `steps` of the
// result counts the Magnus steps of all the tries. Throws SolverError when the tolerance is not
// reached within `m.max_steps` steps per period (with the estimates of every try).
TransitionHistory magnus_transition_history(const PeriodicMatrix& A, int n, const std::vector<double>& times,
                                            const OdeOptions& o, const MagnusOptions& m = {});

}  // namespace imra::solve
