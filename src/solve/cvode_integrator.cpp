#include "solve/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <string>

namespace imra::solve {

namespace {
// CVODE's name of a return flag; CVodeGetReturnFlagName allocates it, the caller frees it.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : "unknown flag " + std::to_string(flag);
  std::free(name);
  return s;
}
}  // namespace

struct CvodeIntegrator::Impl {
  const OdeProblem* p = nullptr;
  OdeOptions o;
  SUNContext ctx = nullptr;
  N_Vector x = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;  // functional iteration (OdeOptions::fixed_point)
  void* mem = nullptr;
  bool initialised = false;
  // Work space of the callbacks.
  Eigen::VectorXd xw, dxw;
  Eigen::MatrixXd Jw;
  long rhs_calls = 0;

  ~Impl() {
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    if (x) N_VDestroy(x);
    if (mem) CVodeFree(&mem);
    if (NLS) SUNNonlinSolFree(NLS);
    if (ctx) SUNContext_Free(&ctx);
  }

  static int rhs(sunrealtype t, N_Vector x, N_Vector dx, void* user) {
    auto* d = static_cast<Impl*>(user);
    const int n = d->p->size;
    d->xw = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(x), n);
    d->p->rhs(t, d->xw, d->dxw);
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(dx), n) = d->dxw;
    ++d->rhs_calls;
    return 0;
  }

  static int jac(sunrealtype t, N_Vector x, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
    auto* d = static_cast<Impl*>(user);
    const int n = d->p->size;
    d->xw = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(x), n);
    d->p->jacobian(t, d->xw, d->Jw);
    for (int j = 0; j < n; ++j) {
      sunrealtype* col = SUNDenseMatrix_Column(J, j);
      for (int i = 0; i < n; ++i) col[i] = d->Jw(i, j);
    }
    return 0;
  }
};

CvodeIntegrator::CvodeIntegrator(const OdeProblem& p, const OdeOptions& o) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.p = &p;
  d.o = o;
  const int n = p.size;
  if (SUNContext_Create(nullptr, &d.ctx) != 0) throw SolverError("SUNContext_Create failed");
  d.x = N_VNew_Serial(n, d.ctx);
  d.mem = CVodeCreate(o.stiff ? CV_BDF : CV_ADAMS, d.ctx);
  if (o.fixed_point && o.stiff) throw SolverError("CVODE setup: functional iteration is for Adams (non-stiff) only");
  if (o.fixed_point) {
    d.NLS = SUNNonlinSol_FixedPoint(d.x, 0, d.ctx);
    if (!d.x || !d.mem || !d.NLS) throw SolverError("CVODE setup failed: out of memory");
  } else {
    d.J = SUNDenseMatrix(n, n, d.ctx);
    d.LS = SUNLinSol_Dense(d.x, d.J, d.ctx);
    if (!d.x || !d.mem || !d.J || !d.LS) throw SolverError("CVODE setup failed: out of memory");
    d.Jw.resize(n, n);
  }
  d.xw.resize(n);
  d.dxw.resize(n);
}

CvodeIntegrator::~CvodeIntegrator() = default;

OdeSolution CvodeIntegrator::integrate(double t0, const Eigen::VectorXd& x0, const std::vector<double>& times) {
  Impl& d = *impl_;
  const int n = d.p->size;
  for (int i = 0; i < n; ++i) NV_Ith_S(d.x, i) = x0[i];
  int flag = CV_SUCCESS;
  if (!d.initialised) {
    flag = CVodeInit(d.mem, Impl::rhs, t0, d.x);
    if (flag == CV_SUCCESS) flag = CVodeSStolerances(d.mem, d.o.relative_tolerance, d.o.absolute_tolerance);
    if (flag == CV_SUCCESS) flag = CVodeSetUserData(d.mem, &d);
    if (d.NLS) {
      if (flag == CV_SUCCESS) flag = CVodeSetNonlinearSolver(d.mem, d.NLS);
    } else {
      if (flag == CV_SUCCESS) flag = CVodeSetLinearSolver(d.mem, d.LS, d.J);
      if (flag == CV_SUCCESS && d.p->jacobian) flag = CVodeSetJacFn(d.mem, Impl::jac);
    }
    if (flag == CV_SUCCESS) flag = CVodeSetMaxNumSteps(d.mem, d.o.max_steps);
    d.initialised = flag == CV_SUCCESS;
  } else {
    flag = CVodeReInit(d.mem, t0, d.x);
  }
  if (flag == CV_SUCCESS && !times.empty()) flag = CVodeSetStopTime(d.mem, times.back());
  if (flag != CV_SUCCESS) throw SolverError("CVODE setup failed: " + flag_name(flag));
  d.rhs_calls = 0;
  OdeSolution out;
  sunrealtype t = t0;
  for (double tout : times) {
    flag = CVode(d.mem, tout, d.x, &t, CV_NORMAL);
    if (flag < 0)
      throw SolverError("CVODE failed: " + flag_name(flag) + " at t = " + std::to_string(t));
    out.states.emplace_back(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(d.x), n));
  }
  CVodeGetNumSteps(d.mem, &out.steps);
  out.rhs_evaluations = d.rhs_calls;
  return out;
}

OdeSolution integrate_ode(const OdeProblem& p, double t0, const Eigen::VectorXd& x0, const std::vector<double>& times,
                          const OdeOptions& o) {
  CvodeIntegrator cvode(p, o);
  return cvode.integrate(t0, x0, times);
}

}  // namespace imra::solve
