#pragma once
// The one SUNDIALS CVODE wrapper of IMRA (RAII: the context, the state vector,
// the dense matrix and linear solver and the integrator memory are owned and
// freed together). An initial-value problem x' = f(t, x), BDF with a dense
// Newton solver and the caller's Jacobian (or difference quotients without
// one), or Adams for non-stiff problems (with the same Newton solver, or with
// functional iteration: no Jacobian and no linear algebra, for large non-stiff
// systems such as a whole transition matrix), with the solution at requested output
// times. Used by the time integration of the nonlinear blade equations and by
// the transition-matrix integrator (solve/transition_matrix.hpp) that the
// linear periodic solver and Floquet share.
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <vector>

#include "solve/solver_error.hpp"

namespace imra::solve {

struct OdeProblem {
  int size = 0;
  std::function<void(double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx)> rhs;
  // Optional: J = df/dx; without it CVODE uses difference quotients.
  std::function<void(double t, const Eigen::VectorXd& x, Eigen::MatrixXd& J)> jacobian;
};

struct OdeOptions {
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12;
  long max_steps = 500000;
  bool stiff = true;  // BDF + Newton; false: Adams + Newton
  // Adams only: functional (fixed-point) iteration instead of Newton; no Jacobian is used
  // and no matrix is stored (doc/theory/floquet.md, "Integrator").
  bool fixed_point = false;
};

struct OdeSolution {
  std::vector<Eigen::VectorXd> states;  // at the output times
  long steps = 0, rhs_evaluations = 0;
};

class CvodeIntegrator {
 public:
  // Throws SolverError if CVODE cannot be set up.
  CvodeIntegrator(const OdeProblem& p, const OdeOptions& o);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // From t0 with x(t0) = x0 to the increasing output times (> t0, the last one
  // is the stop time). Throws SolverError with CVODE's flag and the time reached.
  OdeSolution integrate(double t0, const Eigen::VectorXd& x0, const std::vector<double>& times);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One integration with a fresh integrator.
OdeSolution integrate_ode(const OdeProblem& p, double t0, const Eigen::VectorXd& x0, const std::vector<double>& times,
                          const OdeOptions& o = {});

}  // namespace imra::solve
