#include "solve/blade_equations.hpp"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fem/displacement_field.hpp"
#include "fem/gauss_quadrature.hpp"
#include "inertia/deformed_section.hpp"

namespace imra::solve {

namespace {
constexpr int kChunk = 8;  // AD directions per pass
using ChunkJet = ceres::Jet<double, kChunk>;
constexpr int kLoadGaussPoints = 6;

// The stations where the integrands have kinks: element ends, property stations,
// the tip-loss radius.
std::vector<double> load_cuts(const model::RotorModel& r, const fem::BladeMesh& mesh, double tip_loss) {
  std::vector<double> cuts = mesh.nodes();
  for (double b : r.blade.breakpoints(mesh.nodes().front(), mesh.nodes().back())) cuts.push_back(b);
  if (tip_loss > mesh.nodes().front() && tip_loss < mesh.nodes().back()) cuts.push_back(tip_loss);
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> out;
  for (double c : cuts)
    if (out.empty() || c - out.back() > 1e-12) out.push_back(c);
  return out;
}
}  // namespace

BladeEquations::~BladeEquations() = default;

BladeEquations::BladeEquations(const model::RotorModel& rotor, const fem::ModalSolution& modes,
                               const std::vector<int>& basis, int n_elements,
                               const model::StructuralOptions& structure, const AeroOptions& aero)
    : rotor_(rotor),
      n_(static_cast<int>(basis.size())),
      mesh_(modes.matrices.mesh),
      frame_(rotor.root_offset, rotor.precone),
      aerodynamics_(aero.aerodynamics) {
  if (rotor.extensible)
    throw std::invalid_argument(
        "the forward-flight equations are built for the inextensional blade (STRUCT TENSION FORCE); "
        "TENSION AXIAL is available for modes and statics only");
  if (n_ == 0) throw std::invalid_argument("the modal basis is empty");
  airfoil_.linear = rotor.airfoil;
  airfoil_.table = aero.table;
  airfoil_.tip_mach = aero.tip_mach;
  airfoil_.noncirculatory = aero.noncirculatory;
  airfoil_.quarter_chord = aero.quarter_chord;
  airfoil_.reverse_flow = aero.reverse_flow;
  airfoil_.radial_drag = aero.radial_drag;
  fd_ = structure.jacobian == model::JacobianMethod::FiniteDifference;
  fd_step_ = structure.fd_step;

  const fem::BladeMatrices& bm = modes.matrices;
  phi_global_.resize(bm.mesh.n_dofs(), n_);
  phi_free_.resize(static_cast<Eigen::Index>(bm.free_dofs.size()), n_);
  damping_ = Eigen::MatrixXd::Zero(n_, n_);
  for (int k = 0; k < n_; ++k) {
    const fem::Mode& m = modes.modes[static_cast<size_t>(basis[static_cast<size_t>(k)])];
    labels_.push_back(m.label);
    frequencies_.push_back(m.frequency);
    phi_global_.col(k) = m.shape;
    for (size_t r = 0; r < bm.free_dofs.size(); ++r) phi_free_(static_cast<Eigen::Index>(r), k) = m.shape[bm.free_dofs[r]];
    damping_(k, k) = 2.0 * m.structural_damping_ratio * std::abs(m.frequency);
  }
  // Modal fields of the basis at x.
  auto fields_at = [&](double x) {
    Eigen::Matrix<double, 5, Eigen::Dynamic> F(5, n_);
    for (int k = 0; k < n_; ++k) {
      const fem::FieldValues f = fem::displacement_field(mesh_, phi_global_.col(k), x);
      for (int c = 0; c < 5; ++c) F(c, k) = f[static_cast<size_t>(c)];
    }
    return F;
  };
  // Root dampers of an articulated blade (moments c v', c w' at the hinges).
  if (rotor.root.type == model::RootType::Articulated) {
    const auto F = fields_at(mesh_.nodes().front());
    damping_ += rotor.root.c_lag * F.row(fem::kFieldVx).transpose() * F.row(fem::kFieldVx);
    damping_ += rotor.root.c_flap * F.row(fem::kFieldWx).transpose() * F.row(fem::kFieldWx);
  }

  // Load points: Gauss points between cuts; the foreshortening matrix
  // G(x) = int_root^x (Phi_v'^T Phi_v' + Phi_w'^T Phi_w') accumulated exactly (the
  // slopes are quadratic on an element, 3 Gauss points integrate their products).
  const std::vector<double> cuts = load_cuts(rotor, mesh_, aero.tip_loss);
  const fem::QuadratureRule& q = fem::gauss_legendre(kLoadGaussPoints);
  const fem::QuadratureRule& q3 = fem::gauss_legendre(3);
  auto slope_products = [&](double a, double b) {
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n_, n_);
    for (size_t g = 0; g < q3.points.size(); ++g) {
      const double x = a + (b - a) * q3.points[g], w = (b - a) * q3.weights[g];
      const auto F = fields_at(x);
      G += w * (F.row(fem::kFieldVx).transpose() * F.row(fem::kFieldVx) +
                F.row(fem::kFieldWx).transpose() * F.row(fem::kFieldWx));
    }
    return G;
  };
  Eigen::MatrixXd G0 = Eigen::MatrixXd::Zero(n_, n_);
  for (size_t c = 1; c < cuts.size(); ++c) {
    const double a = cuts[c - 1], b = cuts[c];
    for (size_t g = 0; g < q.points.size(); ++g) {
      LoadPoint p;
      p.x = a + (b - a) * q.points[g];
      p.weight = (b - a) * q.weights[g];
      const model::SectionProperties sp = rotor.blade.at(p.x);
      p.twist = sp.twist;
      p.fields = fields_at(p.x);
      p.foreshortening = G0 + slope_products(a, p.x);
      p.inertia = {sp.mass, sp.eg, sp.km1 * sp.km1, sp.km2 * sp.km2, p.x};
      p.aero = {sp.chord, sp.xa, p.x <= aero.tip_loss + 1e-12};
      points_.push_back(std::move(p));
    }
    G0 += slope_products(a, b);
  }
  // Concentrated masses: points of weight 1 on the elastic axis, rotary inertia
  // split equally between the two axes (no propeller moment, as in the foundation).
  for (const model::ConcentratedMass& cm : rotor.masses) {
    LoadPoint p;
    p.x = cm.x;
    p.weight = 1.0;
    p.twist = rotor.blade.at(cm.x).twist;
    p.fields = fields_at(cm.x);
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n_, n_);
    for (size_t c = 1; c < cuts.size() && cuts[c - 1] < cm.x; ++c) G += slope_products(cuts[c - 1], std::min(cuts[c], cm.x));
    p.foreshortening = G;
    const double k2 = cm.mass > 0 ? 0.5 * cm.ix / cm.mass : 0.0;
    p.inertia = {cm.mass, 0.0, k2, k2, cm.x};
    p.aerodynamic = false;
    points_.push_back(std::move(p));
  }

  structure_ = std::make_unique<structure::BladeStructuralOperator>(rotor, n_elements, structure, 0.0);
  if (structure_->size() != phi_free_.rows())
    throw std::logic_error("structural operator and modal solution have different free dofs");
}

template <typename T>
void BladeEquations::generalized_loads(const T* y, const T* yd, const T* ydd, double psi, const FlightState& f, T* Q,
                                       T* hub) const {
  using J = inertia::TimeJet<T>;
  using std::cos;
  using std::sin;
  const J psi_j = inertia::time_jet<T>(T(psi), T(1.0), T(0.0));
  const PitchControls& c = f.controls;
  const J theta = J(c.theta0) + c.theta1c * cos(psi_j) + c.theta1s * sin(psi_j);
  for (int m = 0; m < n_; ++m) Q[m] = T(0.0);
  for (int i = 0; i < 6; ++i) hub[i] = T(0.0);
  std::vector<T> Gy(static_cast<size_t>(n_)), Gyd(static_cast<size_t>(n_));
  std::array<J, inertia::kLocalVariables> z;
  for (const LoadPoint& p : points_) {
    for (int k = 0; k < 5; ++k) {
      T a(0.0), b(0.0), cc(0.0);
      for (int m = 0; m < n_; ++m) {
        const double s = p.fields(k, m);
        if (s == 0.0) continue;
        a += s * y[m];
        b += s * yd[m];
        cc += s * ydd[m];
      }
      z[static_cast<size_t>(k)] = inertia::time_jet<T>(a, b, cc);
    }
    // Foreshortening u = -1/2 y^T G y and its rates.
    T u(0.0), ud(0.0), udd(0.0);
    for (int m = 0; m < n_; ++m) {
      T s(0.0), sd(0.0);
      for (int l = 0; l < n_; ++l) {
        s += p.foreshortening(m, l) * y[l];
        sd += p.foreshortening(m, l) * yd[l];
      }
      Gy[static_cast<size_t>(m)] = s;
      Gyd[static_cast<size_t>(m)] = sd;
      u += y[m] * s;
      ud += yd[m] * s;
      udd += yd[m] * sd + ydd[m] * s;
    }
    z[inertia::kU] = inertia::time_jet<T>(-0.5 * u, -ud, -udd);
    const J thetaG = theta + p.twist;
    const inertia::DeformedSection<T> d = inertia::deformed_section(frame_, p.x, z, thetaG);
    inertia::SectionLoads<T> L = inertia::section_inertia_loads(p.inertia, d);
    if (aerodynamics_ && p.aerodynamic) {
      const inertia::SectionLoads<T> A =
          aero::section_aerodynamic_loads(p.aero, airfoil_, rotor_.air_density, d, f.stream, psi_j);
      for (int k = 0; k < inertia::kLocalVariables; ++k) L.generalized[k] += A.generalized[k];
      for (int i = 0; i < 3; ++i) L.force[i] += A.force[i], L.moment[i] += A.moment[i];
    }
    for (int m = 0; m < n_; ++m) {
      T s = -L.generalized[inertia::kU] * Gy[static_cast<size_t>(m)];
      for (int k = 0; k < 5; ++k)
        if (p.fields(k, m) != 0.0) s += p.fields(k, m) * L.generalized[k];
      Q[m] += p.weight * s;
    }
    for (int i = 0; i < 3; ++i) {
      hub[i] += p.weight * L.force[i];
      hub[3 + i] += p.weight * L.moment[i];
    }
  }
}

void BladeEquations::structural(const Eigen::VectorXd& y, double psi, const FlightState& f, Eigen::VectorXd& F,
                                Eigen::MatrixXd* K) const {
  const PitchControls& c = f.controls;
  structure_->set_pitch(c.theta0 + c.theta1c * std::cos(psi) + c.theta1s * std::sin(psi));
  const Eigen::VectorXd q = phi_free_ * y;
  if (K) {
    Eigen::VectorXd Ff;
    const Eigen::MatrixXd Kf = structure_->jacobian(q, &Ff);
    F = phi_free_.transpose() * Ff;
    *K = phi_free_.transpose() * Kf * phi_free_;
  } else {
    F = phi_free_.transpose() * structure_->loads(q);
  }
}

BladeEvaluation BladeEquations::evaluate(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                         const Eigen::VectorXd& ydd, double psi, const FlightState& f) const {
  BladeEvaluation e;
  Eigen::VectorXd Q(n_), FS;
  double hub[6];
  generalized_loads<double>(y.data(), yd.data(), ydd.data(), psi, f, Q.data(), hub);
  structural(y, psi, f, FS, nullptr);
  e.residual = FS + damping_ * yd - Q;
  e.hub.force = {hub[0], hub[1], hub[2]};
  e.hub.moment = {hub[3], hub[4], hub[5]};
  return e;
}

// AD of the inertia and aerodynamic loads in directions [d_begin, d_end) of the
// stacked (y, y', y''), kChunk directions per pass: dQ (and dH) column d - d_begin.
void BladeEquations::jet_derivatives(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                                     double psi, const FlightState& f, int d_begin, int d_end, Eigen::VectorXd& Q,
                                     double* hub, Eigen::MatrixXd& dQ, Eigen::MatrixXd* dH) const {
  const int n = n_;
  std::vector<ChunkJet> yj(static_cast<size_t>(n)), ydj(yj), yddj(yj), Qj(yj), hj(6);
  for (int d0 = d_begin; d0 < d_end; d0 += kChunk) {
    for (int m = 0; m < n; ++m) {
      yj[m] = ChunkJet(y[m]);
      ydj[m] = ChunkJet(yd[m]);
      yddj[m] = ChunkJet(ydd[m]);
    }
    const int d1 = std::min(d_end, d0 + kChunk);
    for (int d = d0; d < d1; ++d) {
      const int m = d % n, which = d / n;
      auto& v = which == 0 ? yj : which == 1 ? ydj : yddj;
      v[static_cast<size_t>(m)].v[d - d0] = 1.0;
    }
    generalized_loads<ChunkJet>(yj.data(), ydj.data(), yddj.data(), psi, f, Qj.data(), hj.data());
    for (int d = d0; d < d1; ++d) {
      for (int m = 0; m < n; ++m) dQ(m, d - d_begin) = Qj[static_cast<size_t>(m)].v[d - d0];
      if (dH)
        for (int i = 0; i < 6; ++i) (*dH)(i, d - d_begin) = hj[static_cast<size_t>(i)].v[d - d0];
    }
    if (d0 == d_begin) {
      for (int m = 0; m < n; ++m) Q[m] = Qj[static_cast<size_t>(m)].a;
      for (int i = 0; i < 6; ++i) hub[i] = hj[static_cast<size_t>(i)].a;
    }
  }
}

BladeLinearization BladeEquations::linearize(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                             const Eigen::VectorXd& ydd, double psi, const FlightState& f) const {
  const int n = n_, dirs = 3 * n_;
  Eigen::VectorXd Q(n);
  Eigen::MatrixXd dQ(n, dirs), dH(6, dirs);
  double hub[6];
  if (!fd_) {
    jet_derivatives(y, yd, ydd, psi, f, 0, dirs, Q, hub, dQ, &dH);
  } else {
    generalized_loads<double>(y.data(), yd.data(), ydd.data(), psi, f, Q.data(), hub);
    Eigen::VectorXd x(dirs);
    x << y, yd, ydd;
    for (int d = 0; d < dirs; ++d) {
      const double h = fd_step_ > 0 ? fd_step_ : std::cbrt(1.1e-16) * (1.0 + std::abs(x[d]));
      Eigen::VectorXd Qp(n), Qm(n);
      double hp[6], hm[6];
      Eigen::VectorXd xp = x, xm = x;
      xp[d] += h;
      xm[d] -= h;
      generalized_loads<double>(xp.data(), xp.data() + n, xp.data() + 2 * n, psi, f, Qp.data(), hp);
      generalized_loads<double>(xm.data(), xm.data() + n, xm.data() + 2 * n, psi, f, Qm.data(), hm);
      dQ.col(d) = (Qp - Qm) / (2 * h);
      for (int i = 0; i < 6; ++i) dH(i, d) = (hp[i] - hm[i]) / (2 * h);
    }
  }
  BladeLinearization L;
  Eigen::VectorXd FS;
  Eigen::MatrixXd KS;
  structural(y, psi, f, FS, &KS);
  L.residual = FS + damping_ * yd - Q;
  L.K = KS - dQ.leftCols(n);
  L.C = damping_ - dQ.middleCols(n, n);
  L.M = -dQ.rightCols(n);
  L.hub.force = {hub[0], hub[1], hub[2]};
  L.hub.moment = {hub[3], hub[4], hub[5]};
  L.hub_jacobian = dH;
  return L;
}

Eigen::MatrixXd BladeEquations::mass_matrix(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, double psi,
                                            const FlightState& f, Eigen::VectorXd* R0) const {
  const int n = n_;
  Eigen::VectorXd Q(n);
  Eigen::MatrixXd dQ(n, n);
  double hub[6];
  jet_derivatives(y, yd, Eigen::VectorXd::Zero(n), psi, f, 2 * n, 3 * n, Q, hub, dQ, nullptr);
  const Eigen::MatrixXd M = -dQ;
  if (R0) {
    Eigen::VectorXd FS;
    structural(y, psi, f, FS, nullptr);
    *R0 = FS + damping_ * yd - Q;
  }
  return M;
}

// ---- first-order state form (doc/theory/blade-equations.md, "First-order state form") ----

Eigen::VectorXd BladeEquations::state(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                      const Eigen::VectorXd& w) const {
  if (w.size() != extra_states()) throw std::invalid_argument("BladeEquations::state: wrong number of extra states");
  Eigen::VectorXd x(state_size());
  x << y, yd, w;
  return x;
}

Eigen::VectorXd BladeEquations::state_rate(const Eigen::VectorXd& x, double psi, const FlightState& f) const {
  const int n = n_;
  const Eigen::VectorXd y = x.head(n), yd = x.segment(n, n);
  Eigen::VectorXd R0;
  const Eigen::MatrixXd M = mass_matrix(y, yd, psi, f, &R0);
  Eigen::VectorXd dx(state_size());
  dx.head(n) = yd;
  dx.segment(n, n) = -M.partialPivLu().solve(R0);
  return dx;
}

Eigen::MatrixXd BladeEquations::state_jacobian(const Eigen::VectorXd& x, double psi, const FlightState& f) const {
  return linearize_state(x, state_rate(x, psi, f), psi, f).A;
}

BladeEvaluation BladeEquations::evaluate_state(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double psi,
                                               const FlightState& f) const {
  const int n = n_;
  return evaluate(x.head(n), x.segment(n, n), xdot.segment(n, n), psi, f);
}

StateLinearization BladeEquations::linearize_state(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double psi,
                                                   const FlightState& f) const {
  const int n = n_;
  StateLinearization s;
  s.x = x;
  s.xdot = xdot;
  const Eigen::VectorXd y = x.head(n), yd = x.segment(n, n), ydd = xdot.segment(n, n);
  s.blade = linearize(y, yd, ydd, psi, f);
  const BladeLinearization& L = s.blade;
  s.A = Eigen::MatrixXd::Zero(state_size(), state_size());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(L.M);
  s.A.block(0, n, n, n).setIdentity();
  s.A.block(n, 0, n, n) = -lu.solve(L.K);
  s.A.block(n, n, n, n) = -lu.solve(L.C);
  // Linear equation for the new iterate: M y'' + C y' + K y = K y_k + C y_k' + M y_k'' - R_k.
  const Eigen::VectorXd rhs = L.K * y + L.C * yd + L.M * ydd - L.residual;
  s.b = Eigen::VectorXd::Zero(state_size());
  s.b.segment(n, n) = L.M.partialPivLu().solve(rhs);
  return s;
}

Eigen::VectorXd StateLinearization::rate(const Eigen::VectorXd& x1) const {
  const BladeLinearization& L = blade;
  const int n = static_cast<int>(L.K.rows());
  const Eigen::VectorXd y1 = x1.head(n), yd1 = x1.segment(n, n);
  Eigen::VectorXd r(x1.size());
  r.head(n) = yd1;
  const Eigen::VectorXd rhs = L.K * (x.head(n) - y1) + L.C * (x.segment(n, n) - yd1) + L.M * xdot.segment(n, n) - L.residual;
  r.segment(n, n) = L.M.partialPivLu().solve(rhs);
  return r;
}

fem::FieldValues BladeEquations::deflection_at(const Eigen::VectorXd& y, double x) const {
  return fem::displacement_field(mesh_, phi_global_ * y, x);
}

Eigen::Vector3d BladeEquations::tip_deflection(const Eigen::VectorXd& y) const {
  const fem::FieldValues f = deflection_at(y, mesh_.nodes().back());
  return {f[fem::kFieldV], f[fem::kFieldW], f[fem::kFieldPhi]};
}

template void BladeEquations::generalized_loads<double>(const double*, const double*, const double*, double,
                                                         const FlightState&, double*, double*) const;
template void BladeEquations::generalized_loads<ChunkJet>(const ChunkJet*, const ChunkJet*, const ChunkJet*, double,
                                                           const FlightState&, ChunkJet*, ChunkJet*) const;

}  // namespace imra::solve
