#include "structure/element_operator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace imra::structure {

double default_fd_step() { return std::cbrt(std::numeric_limits<double>::epsilon()); }

void explicit_force_jacobian(const OperatorPoint& p, const LocalKinematics<double>& e, double J[49]) {
  double c[9];
  explicit_coefficients(p, c);
  const double ee[7] = {e[kVx], e[kVxx], e[kWx], e[kWxx], e[kPhi], e[kPhix], e[kUx]};
  generated::explicit_point_jacobian(ee, c, J);
}

void ElementStructuralOperator::analytic_jacobian(const ElementGeometry&, const double*, double*, double*) const {
  throw std::logic_error("analytic Jacobian is available for the explicit path only");
}

void ElementStructuralOperator::jet_jacobian(const ElementGeometry& g, const double* q, double* F, double* K) const {
  ElementJet qj[kElementDofs], Fj[kElementDofs];
  for (int i = 0; i < kElementDofs; ++i) qj[i] = ElementJet(q[i], i);
  loads(g, qj, Fj);
  for (int i = 0; i < kElementDofs; ++i) {
    F[i] = Fj[i].a;
    for (int j = 0; j < kElementDofs; ++j) K[i * kElementDofs + j] = Fj[i].v[j];
  }
}

namespace {
// The local variables in which the exact strains are nonlinear (doc/theory/structural-operator.md,
// "Structured exact Jacobian"): v', v'', w', w'', phi (and, for the extensible blade, u', u'').
// The strains are linear in each of the others (the third derivatives, phi', phi'') and contain
// no product of two of them, so the second derivatives among those vanish and the inner dual
// carries only the nonlinear ones. Index into the inner dual, -1 for the linear ones.
constexpr int kNonlinearIndex[kLocalVars] = {0, 1, -1, 2, 3, -1, 4, -1, -1, 5, 6, -1};
template <int W>
constexpr int nonlinear_count() {
  int c = 0;
  for (int k = 0; k < W; ++k) c += kNonlinearIndex[k] >= 0;
  return c;
}

// W: the width of the outer duals (9 inextensional, 12 extensible); the other local
// variables are constants with zero derivatives.
template <int W>
void structured_points(const ElementGeometry& g, const double* q, double* F, double* K) {
  constexpr int NL = nonlinear_count<W>();
  using D1 = ad::Dual<double, NL>;
  using D2 = ad::Dual<D1, W>;
  using J5 = ceres::Jet<double, 5>;
  constexpr int n = kElementDofs, m = W;
  for (const OperatorPoint& p : g.points) {
    LocalKinematics<D2> ed;
    LocalKinematics<double> e{};
    for (int k = 0; k < kLocalVars; ++k) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += p.B[k][i] * q[i];
      e[k] = s;
      if (k < W) {
        D2 d(kNonlinearIndex[k] >= 0 ? D1::variable(s, kNonlinearIndex[k]) : D1(s));
        d.v[static_cast<size_t>(k)] = D1(1.0);
        ed[k] = d;
      } else {
        ed[k] = D2(s);
      }
    }
    const GeneralizedStrains<D2> g2 = exact_generalized_strains(ed, p.pitch, p.extensible);
    const D2* gs[5] = {&g2.kappa_y, &g2.kappa_z, &g2.tau, &g2.tau_x, &g2.stretch};
    double dg[5][m], d2g[5][m][m];
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < m; ++k) {
        dg[j][k] = gs[j]->v[static_cast<size_t>(k)].a;
        for (int l = 0; l < m; ++l) {
          // d2g/de_k de_l from the inner dual of whichever index is nonlinear (symmetry), else 0.
          const int il = kNonlinearIndex[l], ik = kNonlinearIndex[k];
          d2g[j][k][l] = il >= 0   ? gs[j]->v[static_cast<size_t>(k)].v[static_cast<size_t>(il)]
                         : ik >= 0 ? gs[j]->v[static_cast<size_t>(l)].v[static_cast<size_t>(ik)]
                                   : 0.0;
        }
      }
    const GeneralizedStrains<J5> gj{J5(gs[0]->a.a, 0), J5(gs[1]->a.a, 1), J5(gs[2]->a.a, 2), J5(gs[3]->a.a, 3),
                                    J5(gs[4]->a.a, 4)};
    const std::array<J5, 5> S = section_resultants(*p.section, gj, p.pitch);
    const double T = p.extensible ? 0.0 : p.tension;
    double f[m], H[m][m];
    for (int k = 0; k < m; ++k) {
      f[k] = 0.0;
      for (int j = 0; j < 5; ++j) f[k] += S[j].a * dg[j][k];
    }
    f[kVx] += T * e[kVx];
    f[kWx] += T * e[kWx];
    double Cdg[5][m];  // C dg: sum_l C_jl dg_l
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < m; ++k) {
        Cdg[j][k] = 0.0;
        for (int l = 0; l < 5; ++l) Cdg[j][k] += S[j].v[l] * dg[l][k];
      }
    for (int k = 0; k < m; ++k)
      for (int l = 0; l < m; ++l) {
        double h = 0.0;
        for (int j = 0; j < 5; ++j) h += dg[j][k] * Cdg[j][l] + S[j].a * d2g[j][k][l];
        H[k][l] = h;
      }
    H[kVx][kVx] += T;
    H[kWx][kWx] += T;
    // F += w B^T f,  K += w B^T H B
    double HB[m][n];
    for (int k = 0; k < m; ++k)
      for (int j = 0; j < n; ++j) {
        double s = 0.0;
        for (int l = 0; l < m; ++l) s += H[k][l] * p.B[l][j];
        HB[k][j] = s;
      }
    for (int k = 0; k < m; ++k)
      for (int i = 0; i < n; ++i) {
        const double b = p.weight * p.B[k][i];
        if (b == 0.0) continue;
        F[i] += b * f[k];
        for (int j = 0; j < n; ++j) K[i * n + j] += b * HB[k][j];
      }
  }
}
}  // namespace

void fully_implicit_structured_jacobian(const ElementGeometry& g, const double* q, double* F, double* K) {
  for (int i = 0; i < kElementDofs; ++i) F[i] = 0.0;
  for (int i = 0; i < kElementDofs * kElementDofs; ++i) K[i] = 0.0;
  const bool extensible = !g.points.empty() && g.points.front().extensible;
  if (extensible) structured_points<kLocalVars>(g, q, F, K);
  else structured_points<kBendingVars>(g, q, F, K);
}

void ElementStructuralOperator::loads_and_jacobian(const ElementGeometry& g, const double* q, double* F, double* K,
                                                   JacobianMethod m, double fd_step) const {
  switch (m) {
    case JacobianMethod::Analytic:
      analytic_jacobian(g, q, F, K);
      return;
    case JacobianMethod::Automatic:
      automatic_jacobian(g, q, F, K);
      return;
    case JacobianMethod::FiniteDifference: {
      const double s = fd_step > 0 ? fd_step : default_fd_step();
      loads(g, q, F);
      double qp[kElementDofs], Fp[kElementDofs], Fm[kElementDofs];
      const bool extensible = !g.points.empty() && g.points.front().extensible;
      const int active = extensible ? kElementDofs : kAxialDof0;  // the axial dofs of an inextensional blade are absent
      for (int i = 0; i < kElementDofs * kElementDofs; ++i) K[i] = 0.0;
      for (int j = 0; j < active; ++j) {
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
  void automatic_jacobian(const ElementGeometry& g, const double* q, double* F, double* K) const override {
    if constexpr (P == StructuralPath::FullyImplicit) fully_implicit_structured_jacobian(g, q, F, K);
    else jet_jacobian(g, q, F, K);
  }
  void analytic_jacobian(const ElementGeometry& g, const double* q, double* F, double* K) const override {
    if constexpr (P != StructuralPath::Explicit) {
      ElementStructuralOperator::analytic_jacobian(g, q, F, K);
    } else {
      // K = int B^T (df/de) B dx with the generated df/de.
      element_loads(g, q, F, PathForces<P>{});
      for (int i = 0; i < kElementDofs * kElementDofs; ++i) K[i] = 0.0;
      static constexpr int map[7] = {kVx, kVxx, kWx, kWxx, kPhi, kPhix, kUx};
      for (const OperatorPoint& p : g.points) {
        LocalKinematics<double> e{};
        for (int k = 0; k < kLocalVars; ++k) {
          double s = 0.0;
          for (int i = 0; i < kElementDofs; ++i) s += p.B[k][i] * q[i];
          e[k] = s;
        }
        double J[49];
        explicit_force_jacobian(p, e, J);
        for (int a = 0; a < 7; ++a)
          for (int b = 0; b < 7; ++b) {
            const double jab = J[a * 7 + b];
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
