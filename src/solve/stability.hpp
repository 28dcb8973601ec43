#pragma once
// Floquet stability of the periodic response (doc/theory/floquet.md): the
// blade equations linearized about the converged response, x' = A(psi) x with
// A sampled at the response's azimuths and interpolated trigonometrically,
// the transition matrix over one revolution by CVODE at tight tolerances
// (columns in parallel), its characteristic exponents, and each exponent
// identified with a mode of the basis (participation + rotating frequency).
#include <string>
#include <vector>

#include "model/forward_flight.hpp"
#include "solve/blade_equations.hpp"
#include "solve/exponent_labels.hpp"
#include "solve/floquet.hpp"
#include "solve/parallel_equations.hpp"
#include "solve/periodic_response.hpp"

namespace imra::solve {

// One row of the exponents table: the exponent of a mode, per rev. Of a complex
// pair the row takes the upper member (frequency >= 0; the conjugate is in `all`);
// of a real pair (both multipliers real, frequency locked at k/2 per rev) the upper
// member (larger Re), with the lower one beside it.
struct ModeExponent {
  std::string mode;            // the basis mode of the row: LAG1, FLAP1, ...
  double real = 0.0;           // damping, 1/rev (negative: stable)
  double imag = 0.0;           // frequency modulo 1, as ln gives it
  double frequency = 0.0;      // resolved frequency, per rev
  double damping_ratio = 0.0;  // -Re / |eta|
  double participation = 0.0;  // of its mode in the eigenvector
  bool found = false;          // false: no exponent was identified with the mode
  int index = -1;              // into StabilityResult::all
  bool real_pair = false;      // the row's exponent is real (locked frequency)
  double lower_real = 0.0;     // real_pair: Re of the lower member
  int lower_index = -1;        // real_pair: into all (-1: no partner found)
  std::string label;           // the row's mode where the participation supports it, else "mixed ..."
  bool continued = false;      // taken by continuation from the previous sweep point
  const char* member() const {
    return !found ? "" : real_pair ? (lower_index >= 0 ? "real pair, upper" : "real") : "complex, upper";
  }
};

struct StabilityResult {
  std::vector<ModeExponent> modes;                // in basis order
  std::vector<IdentifiedExponent> all;            // every exponent (2n), both members of each pair
  std::vector<std::string> labels;                // the basis' mode labels (of the participations)
  long steps = 0;
  // How the exponents were found: "eigenvalues of the constant A" (an axisymmetric
  // condition, solve/constant_coefficient.hpp) or "Floquet transition matrix"; and why
  // the constant-coefficient route was not taken ("" when it was, or was not asked).
  std::string route = "Floquet transition matrix";
  std::string route_note;
  bool magnus = false;  // the transition matrix came from the Magnus integrator (steps: Magnus steps)
  bool eigen_route() const { return route != "Floquet transition matrix"; }
};

// AUTO: the eigenvalues of the constant state matrix where the condition is axisymmetric
// and A is constant to round-off, the transition matrix otherwise; FLOQUET: always the
// transition matrix (FLOQUET card, ROUTE).
using model::StabilityRoute;

struct StabilityOptions {
  double relative_tolerance = 1e-11;  // CVODE, transition matrix
  StabilityRoute route = StabilityRoute::Automatic;
  bool magnus = true;  // transition matrix by the Magnus integrator (solve/magnus_transition.hpp), else CVODE Adams
  // Threads of the linearizations and of the transition-matrix columns (null: one thread
  // for the linearizations, two for the columns).
  const ParallelEquations* parallel = nullptr;
};

StabilityResult floquet_stability(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                  const StabilityOptions& options);
// The same, route AUTO, 2 threads.
StabilityResult floquet_stability(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                  double relative_tolerance = 1e-11);

// Identification of the exponents with the modes; `previous` (a sweep's last
// point) keeps each mode on its own branch when participations are ambiguous, and puts a
// continued row's exponent (with its conjugate, in `all`) on the frequency branch Im eta + k nearest
// the previous point's frequency (the harmonic content may favour another k from point to point).
std::vector<ModeExponent> mode_exponents(std::vector<IdentifiedExponent>& all,
                                         const std::vector<std::string>& labels,
                                         const std::vector<ModeExponent>* previous = nullptr);

}  // namespace imra::solve
