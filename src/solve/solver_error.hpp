#pragma once
// The one error type of the solvers: thrown when a solver fails (CVODE, a
// singular periodicity condition, an eigenvalue failure, a tuning or static
// solution that did not converge). Its message carries the failing solver's
// report with its residual history; `imra` prints it and exits 3
// (doc/user-guide.md, exit codes).
#include <stdexcept>

namespace imra::solve {

class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace imra::solve
