#include "structure/element_operator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace imra::structure {

std::string path_name(StructuralPath p) {
  switch (p) {
    case StructuralPath::Explicit: return "explicit";
    case StructuralPath::SemiImplicit: return "semi-implicit";
    case StructuralPath::FullyImplicit: return "fully implicit";
  }
  return "?";
}

std::string jacobian_name(JacobianMethod j) {
  switch (j) {
    case JacobianMethod::Automatic: return "automatic differentiation";
    case JacobianMethod::FiniteDifference: return "finite differences";
    case JacobianMethod::Analytic: return "analytic";
  }
  return "?";
}

double default_fd_step() { return std::cbrt(std::numeric_limits<double>::epsilon()); }

void explicit_force_jacobian(const OperatorPoint& p, const LocalKinematics<double>& e, double J[36]) {
  double c[8];
  explicit_coefficients(p, c);
  const double ee[6] = {e[kVx], e[kVxx], e[kWx], e[kWxx], e[kPhi], e[kPhix]};
  generated::explicit_point_jacobian(ee, c, J);
}

void ElementStructuralOperator::analytic_jacobian(const ElementGeometry&, const double*, double*, double*) const {
  throw std::logic_error("analytic Jacobian is available for the explicit path only");
}

void ElementStructuralOperator::loads_and_jacobian(const ElementGeometry& g, const double* q, double* F, double* K,
                                                   JacobianMethod m, double fd_step) const {
  switch (m) {
    case JacobianMethod::Analytic:
      analytic_jacobian(g, q, F, K);
      return;
    case JacobianMethod::Automatic: {
      ElementJet qj[kElementDofs], Fj[kElementDofs];
      for (int i = 0; i < kElementDofs; ++i) qj[i] = ElementJet(q[i], i);
      loads(g, qj, Fj);
      for (int i = 0; i < kElementDofs; ++i) {
        F[i] = Fj[i].a;
        for (int j = 0; j < kElementDofs; ++j) K[i * kElementDofs + j] = Fj[i].v[j];
      }
      return;
    }
    case JacobianMethod::FiniteDifference: {
      const double s = fd_step > 0 ? fd_step : default_fd_step();
      loads(g, q, F);
      double qp[kElementDofs], Fp[kElementDofs], Fm[kElementDofs];
      for (int j = 0; j < kElementDofs; ++j) {
        for (int i = 0; i < kElementDofs; ++i) qp[i] = q[i];
        const double h = s * (1.0 + std::abs(q[j]));
        qp[j] = q[j] + h;
        loads(g, qp, Fp);
        qp[j] = q[j] - h;
        loads(g, qp, Fm);
        for (int i = 0; i < kElementDofs; ++i) K[i * kElementDofs + j] = (Fp[i] - Fm[i]) / (2.0 * h);
      }
      return;
    }
  }
}

namespace {

template <StructuralPath P>
struct PathForces {
  template <typename T>
  void operator()(const OperatorPoint& p, const LocalKinematics<T>& e, LocalKinematics<T>& f) const {
    if constexpr (P == StructuralPath::Explicit) explicit_forces(p, e, f);
    else if constexpr (P == StructuralPath::SemiImplicit) semi_implicit_forces(p, e, f);
    else fully_implicit_forces(p, e, f);
  }
};

template <StructuralPath P>
class PathOperator final : public ElementStructuralOperator {
 public:
  StructuralPath path() const override { return P; }
  void loads(const ElementGeometry& g, const double* q, double* F) const override {
    element_loads(g, q, F, PathForces<P>{});
  }
  void loads(const ElementGeometry& g, const ElementJet* q, ElementJet* F) const override {
    element_loads(g, q, F, PathForces<P>{});
  }
  bool supports(JacobianMethod m) const override {
    return m != JacobianMethod::Analytic || P == StructuralPath::Explicit;
  }

 protected:
  void analytic_jacobian(const ElementGeometry& g, const double* q, double* F, double* K) const override {
    if constexpr (P != StructuralPath::Explicit) {
      ElementStructuralOperator::analytic_jacobian(g, q, F, K);
    } else {
      // K = int B^T (df/de) B dx with the generated df/de.
      element_loads(g, q, F, PathForces<P>{});
      for (int i = 0; i < kElementDofs * kElementDofs; ++i) K[i] = 0.0;
      static constexpr int map[6] = {kVx, kVxx, kWx, kWxx, kPhi, kPhix};
      for (const OperatorPoint& p : g.points) {
        LocalKinematics<double> e{};
        for (int k = 0; k < kLocalVars; ++k) {
          double s = 0.0;
          for (int i = 0; i < kElementDofs; ++i) s += p.B[k][i] * q[i];
          e[k] = s;
        }
        double J[36];
        explicit_force_jacobian(p, e, J);
        for (int a = 0; a < 6; ++a)
          for (int b = 0; b < 6; ++b) {
            const double jab = J[a * 6 + b];
            if (jab == 0.0) continue;
            const auto& Ba = p.B[map[a]];
            const auto& Bb = p.B[map[b]];
            for (int i = 0; i < kElementDofs; ++i) {
              if (Ba[i] == 0.0) continue;
              const double c = p.weight * Ba[i] * jab;
              for (int j = 0; j < kElementDofs; ++j) K[i * kElementDofs + j] += c * Bb[j];
            }
          }
      }
    }
  }
};

}  // namespace

std::unique_ptr<ElementStructuralOperator> make_structural_operator(StructuralPath path) {
  switch (path) {
    case StructuralPath::Explicit: return std::make_unique<PathOperator<StructuralPath::Explicit>>();
    case StructuralPath::SemiImplicit: return std::make_unique<PathOperator<StructuralPath::SemiImplicit>>();
    case StructuralPath::FullyImplicit: return std::make_unique<PathOperator<StructuralPath::FullyImplicit>>();
  }
  throw std::invalid_argument("unknown structural path");
}

}  // namespace imra::structure
