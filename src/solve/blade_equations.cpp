#include "solve/blade_equations.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <type_traits>

#include "fem/displacement_field.hpp"
#include "ad/gradient.hpp"
#include "ad/time_jet.hpp"
#include "fem/gauss_quadrature.hpp"
#include "inertia/deformed_section.hpp"
#include "inertia/section_tangent.hpp"

namespace imra::solve {

namespace {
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

class BladeEquations::StructuralOperators {
 public:
  StructuralOperators(const model::RotorModel& rotor, int n_elements, const model::StructuralOptions& options)
      : rotor_(rotor), n_elements_(n_elements), options_(options) {
    free_.push_back(make());
  }
  // An operator for the caller alone, returned to the pool when the lease ends.
  class Lease {
   public:
    Lease(StructuralOperators& pool, std::unique_ptr<structure::BladeStructuralOperator> op)
        : pool_(pool), op_(std::move(op)) {}
    ~Lease() { pool_.give_back(std::move(op_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    structure::BladeStructuralOperator* operator->() const { return op_.get(); }

   private:
    StructuralOperators& pool_;
    std::unique_ptr<structure::BladeStructuralOperator> op_;
  };
  Lease lease() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        auto op = std::move(free_.back());
        free_.pop_back();
        return Lease(*this, std::move(op));
      }
    }
    return Lease(*this, make());
  }
  int size() {
    const Lease op = lease();
    return op->size();
  }

 private:
  std::unique_ptr<structure::BladeStructuralOperator> make() const {
    return std::make_unique<structure::BladeStructuralOperator>(rotor_, n_elements_, options_, 0.0);
  }
  void give_back(std::unique_ptr<structure::BladeStructuralOperator> op) {
    const std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(op));
  }
  model::RotorModel rotor_;
  int n_elements_;
  model::StructuralOptions options_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<structure::BladeStructuralOperator>> free_;
};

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
  inflow_labels_ = aero.inflow_states;
  reference_pass_ = aero.reference_local_pass;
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
  const fem::QuadratureRule& q = fem::gauss_legendre(aero.load_gauss_points);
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

  // Airfoil-state stations (doc/theory/unsteady-airfoil.md, "Coupling to the blade"): N equal strips of
  // the blade from root to tip, a station at the middle of each, every aerodynamic load point of a strip
  // governed by its station's states.
  if (aero.airfoil_states < 0) throw std::invalid_argument("the number of airfoil-state stations is negative");
  indicial_ = aero.indicial;
  if (aero.airfoil_states > 0) {
    const int N = aero.airfoil_states;
    const double x0 = mesh_.nodes().front(), x1 = mesh_.nodes().back(), h = (x1 - x0) / N;
    for (int k = 0; k < N; ++k) {
      AirfoilStation st;
      st.from = x0 + k * h, st.to = k + 1 == N ? x1 : x0 + (k + 1) * h;
      LoadPoint& p = st.point;
      p.x = 0.5 * (st.from + st.to);
      p.weight = 0.0;
      const model::SectionProperties sp = rotor.blade.at(p.x);
      if (!(sp.chord > 0.0))
        throw std::invalid_argument("airfoil-state station " + std::to_string(k + 1) + " at x = " +
                                    std::to_string(p.x) + " has no chord");
      p.twist = sp.twist;
      p.fields = fields_at(p.x);
      Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n_, n_);
      for (size_t c = 1; c < cuts.size() && cuts[c - 1] < p.x; ++c)
        G += slope_products(cuts[c - 1], std::min(cuts[c], p.x));
      p.foreshortening = G;
      p.aero = {sp.chord, sp.xa, true};
      stations_.push_back(std::move(st));
    }
    for (LoadPoint& p : points_)
      if (p.aerodynamic) p.station = std::clamp(static_cast<int>(std::floor((p.x - x0) / h)), 0, N - 1);
  }

  structure_ = std::make_unique<StructuralOperators>(rotor, n_elements, structure);
  if (structure_->size() != phi_free_.rows())
    throw std::logic_error("structural operator and modal solution have different free dofs");
}

// ---- the inertia and aerodynamic loads (doc/theory/blade-equations.md, "Linearization by local derivatives") ----

// The local variables z = (v, v', w, w', phi, u) at a load point with their rates and
// accelerations, from the modal coordinates: z_k = F_k y (k < 5) and the foreshortening
// u = -1/2 y^T G y, u' = -y'^T G y, u'' = -(y'^T G y' + y''^T G y). Also G y, G y', G y''.
void BladeEquations::local_state(const LoadPoint& p, const double* y, const double* yd, const double* ydd,
                                 LocalState& s) const {
  for (int k = 0; k < 5; ++k) {
    double a = 0.0, b = 0.0, c = 0.0;
    for (int m = 0; m < n_; ++m) {
      const double f = p.fields(k, m);
      if (f == 0.0) continue;
      a += f * y[m];
      b += f * yd[m];
      c += f * ydd[m];
    }
    s.z[k] = a, s.zd[k] = b, s.zdd[k] = c;
  }
  s.Gy.resize(n_), s.Gyd.resize(n_), s.Gydd.resize(n_);
  double u = 0.0, ud = 0.0, udd = 0.0;
  for (int m = 0; m < n_; ++m) {
    double g = 0.0, gd = 0.0, gdd = 0.0;
    for (int l = 0; l < n_; ++l) {
      const double G = p.foreshortening(m, l);
      g += G * y[l];
      gd += G * yd[l];
      gdd += G * ydd[l];
    }
    s.Gy[m] = g, s.Gyd[m] = gd, s.Gydd[m] = gdd;
    u += y[m] * g;
    ud += yd[m] * g;
    udd += yd[m] * gd + ydd[m] * g;
  }
  s.z[inertia::kU] = -0.5 * u, s.zd[inertia::kU] = -ud, s.zdd[inertia::kU] = -udd;
}

// The section loads of one load point per unit length: the generalized forces of the six local
// variables, then the hub force and moment (out[0..5], out[6..8], out[9..11]), for z given as
// time jets of the scalar S (double, or ad::Gradient over the local directions). With `accel`,
// also their derivatives with respect to the six local accelerations z'' in closed form
// (accel(r, l) = d out[r] / dz''_l; the loads are linear in z'').
// (flatten: the small vector and AD helpers inlined into the pass, doc/benchmarks.md, "Session 6";
// left out of AddressSanitizer builds, where inlining everything into the instrumented pass only
// multiplies the compile time: the same code, the same numbers)
#if defined(__SANITIZE_ADDRESS__)
#define IMRA_FLATTEN
#else
#define IMRA_FLATTEN __attribute__((flatten))
#endif
template <typename S>
IMRA_FLATTEN void BladeEquations::point_loads(const LoadPoint& p, const std::array<ad::TimeJet<S>, inertia::kLocalVariables>& z,
                                 double psi, const FlightState& f, S* out, AccelerationJacobian* accel) const {
  using J = ad::TimeJet<S>;
  const J psi_j = ad::time_jet<S>(S(psi), S(1.0), S(0.0));
  const PitchControls& c = f.controls;
  // theta(psi) = theta0 + theta1c cos psi + theta1s sin psi with its rates, in doubles.
  const double cp = std::cos(psi), sp = std::sin(psi);
  const double th = c.theta0 + c.theta1c * cp + c.theta1s * sp, thd = -c.theta1c * sp + c.theta1s * cp,
               thdd = -c.theta1c * cp - c.theta1s * sp;
  const J thetaG = ad::time_jet<S>(S(th + p.twist), S(thd), S(thdd));
  const inertia::DeformedSection<S> d = inertia::deformed_section(frame_, p.x, z, thetaG);
  inertia::SectionLoads<S> L =
      f.inertia_loads ? inertia::section_inertia_loads(p.inertia, d) : inertia::SectionLoads<S>{};
  const bool aero = aerodynamics_ && p.aerodynamic;
  if (aero) {
    // The airfoil states' upwash deficit of the point's strip (none: the quasi-steady loads).
    const double deficit = p.station >= 0 && f.airfoil_deficits.size() ? f.airfoil_deficits[p.station] : 0.0;
    const inertia::SectionLoads<S> A =
        aero::section_aerodynamic_loads(p.aero, airfoil_, rotor_.air_density, d, f.stream, psi_j, deficit);
    for (int k = 0; k < inertia::kLocalVariables; ++k) L.generalized[k] += A.generalized[k];
    for (int i = 0; i < 3; ++i) L.force[i] += A.force[i], L.moment[i] += A.moment[i];
  }
  for (int k = 0; k < inertia::kLocalVariables; ++k) out[k] = L.generalized[k];
  for (int i = 0; i < 3; ++i) out[6 + i] = L.force[i], out[9 + i] = L.moment[i];
  if (accel) {
    const inertia::SectionGeometry g = inertia::section_geometry(d);
    inertia::AccelerationJacobian a;
    if (f.inertia_loads) inertia::add_inertia_acceleration_jacobian(p.inertia, g, a);
    if (aero) aero::add_apparent_mass_acceleration_jacobian(p.aero, airfoil_, rotor_.air_density, g, a);
    for (int l = 0; l < inertia::kLocalVariables; ++l) {
      for (int k = 0; k < inertia::kLocalVariables; ++k) (*accel)(k, l) = a.generalized[k][l];
      for (int i = 0; i < 3; ++i) (*accel)(6 + i, l) = a.force[l][i], (*accel)(9 + i, l) = a.moment[l][i];
    }
  }
}

// The section loads of one load point (as point_loads) with their derivatives in the twelve local
// directions (z, z') by the hand-derived chain rule in doubles (inertia/section_tangent.hpp,
// aero::add_aerodynamic_loads_and_tangents; doc/theory/blade-equations.md, "The local pass by
// tangents"), and the z'' columns in closed form: D = d out / d(z, z', z'') (12 x 18).
IMRA_FLATTEN void BladeEquations::point_jacobian(const LoadPoint& p, const LocalState& s, double psi,
                                                 const FlightState& f, double* out,
                                                 Eigen::Matrix<double, kPointOutputs, 18>& D) const {
  const PitchControls& c = f.controls;
  const double cp = std::cos(psi), sp = std::sin(psi);
  const double thetaG[3] = {c.theta0 + c.theta1c * cp + c.theta1s * sp + p.twist, -c.theta1c * sp + c.theta1s * cp,
                            -c.theta1c * cp - c.theta1s * sp};
  const inertia::SectionKinematics k = inertia::section_kinematics(frame_, p.x, s.z, s.zd, s.zdd, thetaG);
  inertia::KinematicsTangent tangents[inertia::kTangentDirections];
  for (int j = 0; j < inertia::kTangentDirections; ++j) inertia::kinematics_tangent(k, j, tangents[j]);
  double L[kPointOutputs] = {};
  double J[kPointOutputs][inertia::kTangentDirections] = {};
  if (f.inertia_loads) inertia::add_inertia_loads_and_tangents(p.inertia, k, tangents, L, J);
  const bool aero = aerodynamics_ && p.aerodynamic;
  if (aero) {
    const double deficit = p.station >= 0 && f.airfoil_deficits.size() ? f.airfoil_deficits[p.station] : 0.0;
    aero::add_aerodynamic_loads_and_tangents(p.aero, airfoil_, rotor_.air_density, k, tangents, f.stream, psi, deficit, L,
                                             J);
  }
  const inertia::SectionGeometry g = inertia::section_geometry(k);
  inertia::AccelerationJacobian a;
  if (f.inertia_loads) inertia::add_inertia_acceleration_jacobian(p.inertia, g, a);
  if (aero) aero::add_apparent_mass_acceleration_jacobian(p.aero, airfoil_, rotor_.air_density, g, a);
  for (int r = 0; r < kPointOutputs; ++r) {
    out[r] = L[r];
    for (int j = 0; j < inertia::kTangentDirections; ++j) D(r, j) = J[r][j];
  }
  for (int l = 0; l < inertia::kLocalVariables; ++l) {
    for (int q = 0; q < inertia::kLocalVariables; ++q) D(q, 12 + l) = a.generalized[q][l];
    for (int i = 0; i < 3; ++i) D(6 + i, 12 + l) = a.force[l][i], D(9 + i, 12 + l) = a.moment[l][i];
  }
}

// Q = sum_p w_p P_p^T g_p with P_p = [F_p; -(G_p y)^T] (Eq. 47's projection on the modes), and the hub
// loads sum_p w_p (f_p, m_p).
void BladeEquations::generalized_loads(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                       const Eigen::VectorXd& ydd, double psi, const FlightState& f,
                                       Eigen::VectorXd& Q, double* hub, Eigen::VectorXd* drive) const {
  Q = Eigen::VectorXd::Zero(n_);
  for (int i = 0; i < 6; ++i) hub[i] = 0.0;
  const bool strip = drive && !inflow_model(f).hub_loads_drive;
  const int K = drive ? f.inflow_states.size() : 0;
  if (drive) *drive = Eigen::VectorXd::Zero(K);
  Eigen::VectorXd c(K);
  Eigen::MatrixXd dc(K, 3);
  LocalState s;
  std::array<ad::TimeJet<double>, inertia::kLocalVariables> z;
  double out[kPointOutputs];
  for (const LoadPoint& p : points_) {
    local_state(p, y.data(), yd.data(), ydd.data(), s);
    for (int k = 0; k < inertia::kLocalVariables; ++k) z[k] = ad::time_jet<double>(s.z[k], s.zd[k], s.zdd[k]);
    point_loads<double>(p, z, psi, f, out, nullptr);
    for (int m = 0; m < n_; ++m) {
      double q = -out[inertia::kU] * s.Gy[m];
      for (int k = 0; k < 5; ++k)
        if (p.fields(k, m) != 0.0) q += p.fields(k, m) * out[k];
      Q[m] += p.weight * q;
    }
    for (int i = 0; i < 6; ++i) hub[i] += p.weight * out[6 + i];
    if (strip) {
      strip_drive(p, s.z, psi, f, c, dc);
      *drive += (p.weight * out[8]) * c;
    }
  }
  if (drive && !strip) *drive = hub_loads_drive(hub, psi, f);
}

const aero::FiniteStateInflow& BladeEquations::inflow_model(const FlightState& f) const {
  if (!f.inflow_states.set())
    throw std::invalid_argument("BladeEquations: the blade carries inflow states but the flight state has no "
                                "inflow-state equations (FlightState::inflow_states)");
  return f.inflow_states.model;
}

// doc/theory/dynamic-inflow.md, "The strip drive", (10d): the point at (X, Y) in the hub plane (rotating),
// r = |(X, Y)|, at the azimuth psi + atan2(Y, X); c_j = k_j w_j(r) t_j(psi_p) / (pi rho) (the thrust per unit
// span f = F_z / (pi rho) in the code's units), and dc_j / d(v, w, u) from X = e + (x - e + u) ex_0 + w ez_0,
// Y = v.
void BladeEquations::strip_drive(const LoadPoint& p, const double* z, double psi, const FlightState& f,
                                 Eigen::VectorXd& c, Eigen::MatrixXd& dc) const {
  const aero::FiniteStateInflow& m = inflow_model(f);
  const auto& q = f.inflow_states;
  const double e = frame_.root_offset;
  const double X = e + (p.x - e + z[inertia::kU]) * frame_.ex[0] + z[inertia::kW] * frame_.ez[0], Y = z[inertia::kV];
  const double r = std::hypot(X, Y), psi_p = psi + std::atan2(Y, X);
  const double drdX = X / r, drdY = Y / r, dpdX = -Y / (r * r), dpdY = X / (r * r);
  const double k = 1.0 / (M_PI * rotor_.air_density);
  for (int j = 0; j < m.size(); ++j) {
    const aero::InflowStateShape& s = m.states[static_cast<size_t>(j)];
    const double h = s.harmonic, a = h * psi_p;
    const double t = s.sine ? std::sin(a) : std::cos(a), dt = s.sine ? h * std::cos(a) : -h * std::sin(a);
    double w = 0.0, dw = 0.0;  // w_j(r) and its slope by Horner's rule
    for (auto i = s.drive.size(); i-- > 0;) dw = dw * r + w, w = w * r + s.drive[i];
    const double kj = k * q.harmonic_weight(s.harmonic);
    c[j] = kj * w * t;
    const double dX = kj * (dw * drdX * t + w * dt * dpdX), dY = kj * (dw * drdY * t + w * dt * dpdY);
    dc(j, 0) = dY, dc(j, 1) = dX * frame_.ez[0], dc(j, 2) = dX * frame_.ex[0];  // d/dv, d/dw, d/du
  }
}

// The Pitt–Peters drive from the hub loads: C = P(psi) (force, moment) (inflow_load_map).
Eigen::VectorXd BladeEquations::hub_loads_drive(const double* hub, double psi, const FlightState& f) const {
  Eigen::Matrix<double, 6, 1> h;
  for (int i = 0; i < 6; ++i) h[i] = hub[i];
  if (inflow_model(f).size() != 3)
    throw std::invalid_argument("BladeEquations: the hub-loads drive is the three Pitt-Peters states'");
  return inflow_load_map(psi, f) * h;
}

Eigen::VectorXd BladeEquations::inflow_drive(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                             const Eigen::VectorXd& ydd, double psi, const FlightState& f) const {
  FlightState fa = f;
  fa.inertia_loads = false;
  Eigen::VectorXd Q, tau;
  double hub[6];
  generalized_loads(y, yd, ydd, psi, fa, Q, hub, &tau);
  return tau;
}

// The loads and their derivatives with respect to the last `Blocks` of the blocks (y, y', y'')
// (3: all, 1: y'' only), by the chain rule through the local variables: at each point the
// section loads are differentiated in the local directions, z and z' by the hand-derived chain rule
// in doubles (point_jacobian; Reference: by one ad::Gradient pass over their 12 directions, the check's
// route), z'' in closed form (the loads are linear in z'':
// section_inertia.hpp and section_aerodynamics.hpp, "acceleration Jacobian"), then
// dL/dY = dL/dzeta dzeta/dY with dzeta/dY from the modal fields and the foreshortening
// (doc/theory/blade-equations.md, "Linearization by local derivatives"). dQ and dH have Blocks n
// columns.
template <int Blocks, bool Reference>
void BladeEquations::local_derivatives(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                       const Eigen::VectorXd& ydd, double psi, const FlightState& f,
                                       Eigen::VectorXd& Q, double* hub, Eigen::MatrixXd& dQ,
                                       Eigen::MatrixXd* dH, Eigen::VectorXd* drive,
                                       Eigen::MatrixXd* drive_jacobian) const {
  static_assert(Blocks == 1 || Blocks == 3, "y'' alone or all three blocks");
  constexpr int first = 3 - Blocks, kAD = 6 * (Blocks - 1), kDirs = 6 * Blocks;
  using Grad = std::conditional_t<(kAD > 0), ad::Gradient<(kAD > 0 ? kAD : 1)>, double>;
  const int n = n_;
  Q = Eigen::VectorXd::Zero(n);
  dQ = Eigen::MatrixXd::Zero(n, Blocks * n);
  if (dH) *dH = Eigen::MatrixXd::Zero(6, Blocks * n);
  for (int i = 0; i < 6; ++i) hub[i] = 0.0;
  const bool strip = drive && !inflow_model(f).hub_loads_drive;
  const int K = drive ? f.inflow_states.size() : 0;
  if (drive) *drive = Eigen::VectorXd::Zero(K);
  if (drive_jacobian) *drive_jacobian = Eigen::MatrixXd::Zero(K, Blocks * n);
  // The hub-loads drive needs the hub loads' Jacobian.
  Eigen::MatrixXd dH_own;
  if (drive_jacobian && !strip && !dH) dH_own = Eigen::MatrixXd::Zero(6, Blocks * n), dH = &dH_own;
  Eigen::VectorXd c(K);
  Eigen::MatrixXd dc(K, 3);
  LocalState s;
  std::array<ad::TimeJet<Grad>, inertia::kLocalVariables> z;
  Grad out[kPointOutputs];
  Eigen::Matrix<double, kPointOutputs, kDirs> D;  // d(section loads) / d(local directions)
  AccelerationJacobian Dacc;                      // its z'' columns
  Eigen::MatrixXd dL(kPointOutputs, Blocks * n);  // d(section loads) / d(modal blocks)
  Eigen::Matrix<double, kPointOutputs, 1> L;
  for (const LoadPoint& p : points_) {
    local_state(p, y.data(), yd.data(), ydd.data(), s);
    if constexpr (Blocks == 3 && !Reference) {
      double out_d[kPointOutputs];
      point_jacobian(p, s, psi, f, out_d, D);
      for (int r = 0; r < kPointOutputs; ++r) L[r] = out_d[r];
    } else {
    for (int k = 0; k < inertia::kLocalVariables; ++k) {
      if constexpr (kAD > 0) {
        z[k] = ad::time_jet<Grad>(Grad::variable(s.z[k], k), Grad::variable(s.zd[k], 6 + k), Grad(s.zdd[k]));
      } else {
        z[k] = ad::time_jet<double>(s.z[k], s.zd[k], s.zdd[k]);
      }
    }
    point_loads<Grad>(p, z, psi, f, out, &Dacc);
    for (int r = 0; r < kPointOutputs; ++r) {
      if constexpr (kAD > 0) {
        L[r] = out[r].a;
        for (int c = 0; c < kAD; ++c) D(r, c) = out[r].v[c];
      } else {
        L[r] = out[r];
      }
    }
    D.template rightCols<6>() = Dacc;
    }
    // dzeta/dY. z_k = F_k Y_B in its own block B (k < 5); the foreshortening rows:
    //   du = -Gy.dy,  du' = -Gy'.dy - Gy.dy',  du'' = -Gy''.dy - 2 Gy'.dy' - Gy.dy''.
    for (int B = first; B < 3; ++B) {
      auto col = dL.middleCols((B - first) * n, n);
      col.noalias() = D.template middleCols<5>(6 * (B - first)).lazyProduct(p.fields);
      for (int b = B; b < 3; ++b) {
        const Eigen::VectorXd& g = b == B ? s.Gy : b - B == 2 ? s.Gydd : s.Gyd;
        const double c = (b == 2 && B == 1) ? -2.0 : -1.0;
        col.noalias() += (c * D.col(6 * (b - first) + inertia::kU)) * g.transpose();
      }
    }
    // Projection on the modes: Q += w (F^T g_(0..4) - g_u G y), and its derivative, which has the
    // extra term -g_u G in the y block.
    const double w = p.weight;
    Q.noalias() += w * (p.fields.transpose() * L.head<5>() - L[inertia::kU] * s.Gy);
    dQ.noalias() += w * (p.fields.transpose().lazyProduct(dL.topRows(5)) - s.Gy * dL.row(inertia::kU));
    if (first == 0) dQ.leftCols(n).noalias() -= (w * L[inertia::kU]) * p.foreshortening;
    for (int i = 0; i < 6; ++i) hub[i] += w * L[6 + i];
    if (dH) dH->noalias() += w * dL.bottomRows(6);
    if (strip) {
      strip_drive(p, s.z, psi, f, c, dc);
      drive->noalias() += (w * L[8]) * c;
      if (drive_jacobian) {
        drive_jacobian->noalias() += (w * c) * dL.row(8);
        // The position's share, in the displacement block (v, w from the fields, u = -1/2 y^T G y).
        if (first == 0)
          drive_jacobian->leftCols(n).noalias() +=
              (w * L[8]) * (dc.col(0) * p.fields.row(inertia::kV) + dc.col(1) * p.fields.row(inertia::kW) -
                            dc.col(2) * s.Gy.transpose());
      }
    }
  }
  if (drive && !strip) {
    *drive = hub_loads_drive(hub, psi, f);
    if (drive_jacobian) *drive_jacobian = inflow_load_map(psi, f) * (*dH);
  }
}

void BladeEquations::structural(const Eigen::VectorXd& y, double psi, const FlightState& f, Eigen::VectorXd& F,
                                Eigen::MatrixXd* K) const {
  const PitchControls& c = f.controls;
  const StructuralOperators::Lease op = structure_->lease();
  op->set_pitch(c.theta0 + c.theta1c * std::cos(psi) + c.theta1s * std::sin(psi));
  const Eigen::VectorXd q = phi_free_ * y;
  if (K) {
    Eigen::VectorXd Ff;
    const Eigen::MatrixXd Kf = op->jacobian(q, &Ff);
    F = phi_free_.transpose() * Ff;
    *K = phi_free_.transpose() * Kf * phi_free_;
  } else {
    F = phi_free_.transpose() * op->loads(q);
  }
}

BladeEvaluation BladeEquations::evaluate(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                         const Eigen::VectorXd& ydd, double psi, const FlightState& f) const {
  BladeEvaluation e;
  Eigen::VectorXd Q(n_), FS;
  double hub[6];
  generalized_loads(y, yd, ydd, psi, f, Q, hub);
  structural(y, psi, f, FS, nullptr);
  e.residual = FS + damping_ * yd - Q;
  e.hub.force = {hub[0], hub[1], hub[2]};
  e.hub.moment = {hub[3], hub[4], hub[5]};
  return e;
}

BladeLinearization BladeEquations::linearize(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                             const Eigen::VectorXd& ydd, double psi, const FlightState& f) const {
  const int n = n_, dirs = 3 * n_;
  Eigen::VectorXd Q(n);
  Eigen::MatrixXd dQ(n, dirs), dH(6, dirs);
  double hub[6];
  if (!fd_) {
    if (reference_pass_) local_derivatives<3, true>(y, yd, ydd, psi, f, Q, hub, dQ, &dH);
    else local_derivatives<3, false>(y, yd, ydd, psi, f, Q, hub, dQ, &dH);
  } else {
    generalized_loads(y, yd, ydd, psi, f, Q, hub);
    Eigen::VectorXd x(dirs);
    x << y, yd, ydd;
    for (int d = 0; d < dirs; ++d) {
      const double h = fd_step_ > 0 ? fd_step_ : std::cbrt(1.1e-16) * (1.0 + std::abs(x[d]));
      Eigen::VectorXd Qp(n), Qm(n);
      double hp[6], hm[6];
      Eigen::VectorXd xp = x, xm = x;
      xp[d] += h;
      xm[d] -= h;
      generalized_loads(xp.head(n), xp.segment(n, n), xp.tail(n), psi, f, Qp, hp);
      generalized_loads(xm.head(n), xm.segment(n, n), xm.tail(n), psi, f, Qm, hm);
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
  local_derivatives<1, false>(y, yd, Eigen::VectorXd::Zero(n), psi, f, Q, hub, dQ, nullptr);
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
  if (w.size() != extra_states() && w.size() != 0)
    throw std::invalid_argument("BladeEquations::state: wrong number of extra states");
  Eigen::VectorXd x = Eigen::VectorXd::Zero(state_size());
  x.head(2 * n_) << y, yd;
  if (w.size()) x.tail(w.size()) = w;
  return x;
}

Eigen::VectorXd BladeEquations::state_rate(const Eigen::VectorXd& x, double psi, const FlightState& f) const {
  const int n = n_, e = extra_states();
  const Eigen::VectorXd y = x.head(n), yd = x.segment(n, n);
  const FlightState fw = e ? with_extra_states(f, x) : FlightState();
  Eigen::VectorXd R0;
  const Eigen::MatrixXd M = mass_matrix(y, yd, psi, e ? fw : f, &R0);
  Eigen::VectorXd dx(state_size());
  dx.head(n) = yd;
  dx.segment(n, n) = -M.partialPivLu().solve(R0);
  if (inflow_count()) {
    // M_a a' = tau(psi, y, y', y'') - tau_ref - L^-1 a (doc/theory/dynamic-inflow.md, "The state equations").
    const auto& q = f.inflow_states;
    const int ic = inflow_count();
    const Eigen::VectorXd w = x.segment(2 * n, ic);
    const Eigen::VectorXd C = inflow_drive(y, yd, dx.segment(n, n), psi, fw);
    dx.segment(2 * n, ic) = q.model.apparent_mass.partialPivLu().solve(C - q.drive_reference() - q.model.gain_inverse * w);
  }
  if (airfoil_count())
    dx.segment(airfoil_offset(), airfoil_count()) =
        airfoil_state_rates(y, yd, dx.segment(n, n), x.segment(airfoil_offset(), airfoil_count()), psi, fw);
  return dx;
}

Eigen::MatrixXd BladeEquations::state_jacobian(const Eigen::VectorXd& x, double psi, const FlightState& f) const {
  return linearize_state(x, state_rate(x, psi, f), psi, f).A;
}

BladeEvaluation BladeEquations::evaluate_state(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double psi,
                                               const FlightState& f) const {
  const int n = n_, e = extra_states();
  if (!e) return evaluate(x.head(n), x.segment(n, n), xdot.segment(n, n), psi, f);
  // With extra states (x of size 2n: the response without them, all zero): R with the states in the
  // loads, then the inflow equations' residual M_a w' + L^-1 w - (C - C_ref) and the airfoil states'
  // d' - g(y, y', y'', d).
  const Eigen::VectorXd xe = x.size() > 2 * n ? x : state(x.head(n), x.segment(n, n));
  const Eigen::VectorXd xde = xdot.size() > 2 * n ? xdot : state(xdot.head(n), xdot.segment(n, n));
  const FlightState fw = with_extra_states(f, xe);
  const Eigen::VectorXd y = xe.head(n), yd = xe.segment(n, n), ydd = xde.segment(n, n);
  BladeEvaluation ev = evaluate(y, yd, ydd, psi, fw);
  ev.residual.conservativeResize(n + e);
  if (inflow_count()) {
    const auto& q = f.inflow_states;
    const int ic = inflow_count();
    const Eigen::VectorXd w = xe.segment(2 * n, ic), wd = xde.segment(2 * n, ic);
    const Eigen::VectorXd C = inflow_drive(y, yd, ydd, psi, fw);
    ev.residual.segment(n, ic) = q.model.apparent_mass * wd + q.model.gain_inverse * w - (C - q.drive_reference());
  }
  if (airfoil_count()) {
    const int a = airfoil_offset(), m = airfoil_count();
    ev.residual.segment(n + inflow_count(), m) =
        xde.segment(a, m) - airfoil_state_rates(y, yd, ydd, xe.segment(a, m), psi, fw);
  }
  return ev;
}

StateLinearization BladeEquations::linearize_state(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double psi,
                                                   const FlightState& f) const {
  const int n = n_, e = extra_states();
  StateLinearization s;
  s.x = x;
  s.xdot = xdot;
  if (e && x.size() == 2 * n) s.x = state(x.head(n), x.segment(n, n));  // the response without the states: zero
  if (e && xdot.size() == 2 * n) s.xdot = state(xdot.head(n), xdot.segment(n, n));
  const Eigen::VectorXd y = s.x.head(n), yd = s.x.segment(n, n), ydd = s.xdot.segment(n, n);
  const FlightState fw = e ? with_extra_states(f, s.x) : FlightState();
  s.blade = linearize(y, yd, ydd, psi, e ? fw : f);
  const BladeLinearization& L = s.blade;
  s.A = Eigen::MatrixXd::Zero(state_size(), state_size());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(L.M);
  s.A.block(0, n, n, n).setIdentity();
  s.A.block(n, 0, n, n) = -lu.solve(L.K);
  s.A.block(n, n, n, n) = -lu.solve(L.C);
  // Linear equation for the new iterate: M y'' + C y' + K y = K y_k + C y_k' + M y_k'' - R_k.
  Eigen::VectorXd rhs = L.K * y + L.C * yd + L.M * ydd - L.residual;
  s.b = Eigen::VectorXd::Zero(state_size());
  if (!e) {
    s.b.segment(n, n) = L.M.partialPivLu().solve(rhs);
    return s;
  }
  const int ic = inflow_count(), ns = static_cast<int>(stations_.size()), ao = airfoil_offset();
  const Eigen::VectorXd xw = s.x.tail(e);  // the extra states at the point
  // The loads' parameters, the inflow states w (doc/theory/dynamic-inflow.md, "Linearization") and the
  // stations' upwash deficits d_s = d_s1 + d_s2 (doc/theory/unsteady-airfoil.md, "Linearization"): R_p = dR/dp
  // and the hub loads' dH/dp by central differences (the loads are smooth in both; inertia depends on
  // neither, so dH/dp is the aerodynamic loads' own), then spread over the extra states (each of a
  // station's two states moves its deficit one for one).
  // With inflow states, also the drive's d tau / dp (in the aerodynamic loads alone).
  Eigen::MatrixXd Rx = Eigen::MatrixXd::Zero(n, e), Cx = Eigen::MatrixXd::Zero(ic, e);
  for (int k = 0; k < ic + ns; ++k) {
    FlightState fp = fw, fm = fw;
    double h;
    if (k < ic) {
      const Eigen::VectorXd w = xw.head(ic);
      h = std::cbrt(1.1e-16) * std::max(0.01, std::abs(w[k]));
      Eigen::VectorXd wp = w, wm = w;
      wp[k] += h, wm[k] -= h;
      fp = with_inflow_states(fw, wp), fm = with_inflow_states(fw, wm);
    } else {
      const double d = fw.airfoil_deficits[k - ic];
      h = std::cbrt(1.1e-16) * std::max(0.01, std::abs(d));
      fp.airfoil_deficits[k - ic] += h, fm.airfoil_deficits[k - ic] -= h;
    }
    // (The inertia loads depend on neither parameter: the drive's difference is the aerodynamic loads' own.)
    Eigen::VectorXd Qp(n), Qm(n), tp, tm;
    double hp[6], hm[6];
    generalized_loads(y, yd, ydd, psi, fp, Qp, hp, ic ? &tp : nullptr);
    generalized_loads(y, yd, ydd, psi, fm, Qm, hm, ic ? &tm : nullptr);
    const Eigen::VectorXd Rk = -(Qp - Qm) / (2 * h);
    const Eigen::VectorXd Ck = ic ? Eigen::VectorXd((tp - tm) / (2 * h)) : Eigen::VectorXd();
    const int c = k < ic ? k : ic + 2 * (k - ic);
    for (int j = 0; j < (k < ic ? 1 : 2); ++j) {
      Rx.col(c + j) = Rk;
      if (ic) Cx.col(c + j) = Ck;
    }
  }
  // Blade rows with R_x: y'' = -M^-1 (K y + C y' + R_x x_e) + b.
  s.A.block(n, 2 * n, n, e) = -lu.solve(Rx);
  rhs += Rx * xw;
  s.b.segment(n, n) = L.M.partialPivLu().solve(rhs);
  const Eigen::MatrixXd Ab = s.A.middleRows(n, n);  // y1'' = Ab x1 + b_b
  const Eigen::VectorXd bb = s.b.segment(n, n);
  if (ic) {
    FlightState fa = fw;
    fa.inertia_loads = false;
    Eigen::VectorXd Ck;
    Eigen::MatrixXd CY;  // ic x 3n: d tau / d(y, y', y'')
    if (!fd_) {
      // The local pass alone (no structural operator: the aerodynamic loads do not need it).
      Eigen::VectorXd Qa;
      Eigen::MatrixXd dQa;
      double hub[6];
      if (reference_pass_) local_derivatives<3, true>(y, yd, ydd, psi, fa, Qa, hub, dQa, nullptr, &Ck, &CY);
      else local_derivatives<3, false>(y, yd, ydd, psi, fa, Qa, hub, dQa, nullptr, &Ck, &CY);
    } else {
      // STRUCT JACOBIAN FD: central differences in (y, y', y'').
      Ck = inflow_drive(y, yd, ydd, psi, fw);
      CY.resize(ic, 3 * n);
      Eigen::VectorXd X(3 * n);
      X << y, yd, ydd;
      for (int d = 0; d < 3 * n; ++d) {
        const double h = fd_step_ > 0 ? fd_step_ : std::cbrt(1.1e-16) * (1.0 + std::abs(X[d]));
        Eigen::VectorXd Xp = X, Xm = X;
        Xp[d] += h, Xm[d] -= h;
        CY.col(d) = (inflow_drive(Xp.head(n), Xp.segment(n, n), Xp.tail(n), psi, fw) -
                     inflow_drive(Xm.head(n), Xm.segment(n, n), Xm.tail(n), psi, fw)) /
                    (2 * h);
      }
    }
    const auto& q = f.inflow_states;
    const Eigen::PartialPivLU<Eigen::MatrixXd> ma(q.model.apparent_mass);
    // Inflow rows: M_a a1' = tau_k + tau_Y (Y1 - Y_k) + tau_x (x1 - x_k) - tau_ref - L^-1 a1, with y1'' from
    // the blade rows.
    const Eigen::MatrixXd Cydd = CY.rightCols(n);
    Eigen::MatrixXd G = Cydd * Ab;  // ic x (2n + e)
    G.leftCols(n) += CY.leftCols(n);
    G.middleCols(n, n) += CY.middleCols(n, n);
    Eigen::MatrixXd Cxl = Cx;  // with -L^-1 on the inflow states' own columns
    Cxl.leftCols(ic) -= q.model.gain_inverse;
    G.rightCols(e) += Cxl;
    s.A.middleRows(2 * n, ic) = ma.solve(G);
    const Eigen::VectorXd c0 = Ck - q.drive_reference() - CY.leftCols(n) * y - CY.middleCols(n, n) * yd - Cydd * ydd -
                               Cx * xw + Cydd * bb;
    s.b.segment(2 * n, ic) = ma.solve(c0);
  }
  if (ns) {
    // Airfoil rows (doc/theory/unsteady-airfoil.md, "Linearization"): d1' = g_k + g_Y (Y1 - Y_k) +
    // g_w (w1 - w_k) + g_d (d1 - d_k), g = -sigma b_i d - A_i W3', with y1'' from the blade rows;
    // W3' and sigma by AD in (y, y', y''), in the inflow states by central differences.
    Eigen::VectorXd ar, sg;
    Eigen::MatrixXd J;  // 2 ns x 3n: rows (W3', sigma) of each station
    station_drives(y, yd, ydd, psi, fw, ar, sg, &J);
    Eigen::MatrixXd Jw = Eigen::MatrixXd::Zero(2 * ns, ic);
    for (int k = 0; k < ic; ++k) {
      const Eigen::VectorXd w = xw.head(ic);
      const double h = std::cbrt(1.1e-16) * std::max(0.01, std::abs(w[k]));
      Eigen::VectorXd wp = w, wm = w;
      wp[k] += h, wm[k] -= h;
      Eigen::VectorXd arp, sgp, arm, sgm;
      station_drives(y, yd, ydd, psi, with_inflow_states(fw, wp), arp, sgp, nullptr);
      station_drives(y, yd, ydd, psi, with_inflow_states(fw, wm), arm, sgm, nullptr);
      for (int st = 0; st < ns; ++st)
        Jw(2 * st, k) = (arp[st] - arm[st]) / (2 * h), Jw(2 * st + 1, k) = (sgp[st] - sgm[st]) / (2 * h);
    }
    const Eigen::VectorXd d = s.x.segment(ao, 2 * ns);
    const double A[2] = {indicial_.A1, indicial_.A2}, B[2] = {indicial_.b1, indicial_.b2};
    for (int st = 0; st < ns; ++st)
      for (int i = 0; i < 2; ++i) {
        const int r = 2 * st + i;
        const Eigen::RowVectorXd gY = -B[i] * d[r] * J.row(2 * st + 1) - A[i] * J.row(2 * st);  // 1 x 3n
        Eigen::RowVectorXd G = gY.tail(n) * Ab;  // 1 x (2n + e)
        G.head(2 * n) += gY.head(2 * n);
        if (ic) G.segment(2 * n, ic) += -B[i] * d[r] * Jw.row(2 * st + 1) - A[i] * Jw.row(2 * st);
        G[ao + r] += -sg[st] * B[i];
        s.A.row(ao + r) = G;
        const double g = -sg[st] * B[i] * d[r] - A[i] * ar[st];
        s.b[ao + r] = g - G.dot(s.x) + gY.tail(n).dot(Ab * s.x + bb) - gY.tail(n).dot(ydd);
      }
  }
  return s;
}

Eigen::VectorXd StateLinearization::rate(const Eigen::VectorXd& x1) const {
  const BladeLinearization& L = blade;
  const int n = static_cast<int>(L.K.rows());
  if (x1.size() > 2 * n) return A * x1 + b;  // with extra states: the linear equations themselves
  const Eigen::VectorXd y1 = x1.head(n), yd1 = x1.segment(n, n);
  Eigen::VectorXd r(x1.size());
  r.head(n) = yd1;
  const Eigen::VectorXd rhs = L.K * (x.head(n) - y1) + L.C * (x.segment(n, n) - yd1) + L.M * xdot.segment(n, n) - L.residual;
  r.segment(n, n) = L.M.partialPivLu().solve(rhs);
  return r;
}

// ---- the inflow states (doc/theory/dynamic-inflow.md) ----

std::vector<std::string> BladeEquations::exponent_labels() const {
  std::vector<std::string> l = labels_;
  l.insert(l.end(), inflow_labels_.begin(), inflow_labels_.end());
  for (int k = 1; k <= airfoil_count(); ++k) l.push_back("AIRF" + std::to_string(k));
  return l;
}

// ---- the airfoil states (doc/theory/unsteady-airfoil.md, "Coupling to the blade") ----

std::vector<BladeEquations::AirfoilStationInfo> BladeEquations::airfoil_stations() const {
  std::vector<AirfoilStationInfo> out;
  for (const AirfoilStation& s : stations_) out.push_back({s.point.x, s.from, s.to, s.point.aero.chord});
  return out;
}

FlightState BladeEquations::with_extra_states(const FlightState& f, const Eigen::VectorXd& x) const {
  const int n = n_;
  if (x.size() <= 2 * n) return f;
  if (x.size() != state_size()) throw std::invalid_argument("BladeEquations: wrong number of extra states");
  // Inflow states at rest add nothing (and need no inflow-state equations in f).
  const int ic = inflow_count();
  FlightState g = ic && !x.segment(2 * n, ic).isZero(0.0) ? with_inflow_states(f, x.segment(2 * n, ic)) : f;
  const int ns = static_cast<int>(stations_.size());
  if (ns) {
    const Eigen::VectorXd d = x.segment(airfoil_offset(), 2 * ns);
    g.airfoil_deficits.resize(ns);
    for (int s = 0; s < ns; ++s) g.airfoil_deficits[s] = d[2 * s] + d[2 * s + 1];
  }
  return g;
}

// W3' and sigma at each station from its deformed section (aero::airfoil_state_drive); the
// derivatives by one ad::Gradient<18> pass over the local (z, z', z'') and the chain rule through the
// modal fields and the foreshortening u = -1/2 y^T G y (as local_derivatives).
void BladeEquations::station_drives(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                                    double psi, const FlightState& f, Eigen::VectorXd& upwash_rate,
                                    Eigen::VectorXd& sigma, Eigen::MatrixXd* jacobian) const {
  const int ns = static_cast<int>(stations_.size()), n = n_;
  upwash_rate.resize(ns), sigma.resize(ns);
  if (jacobian && fd_) {
    // STRUCT JACOBIAN FD: central differences in (y, y', y'') like the blade's (an independent check of
    // the AD chain rule below).
    station_drives(y, yd, ydd, psi, f, upwash_rate, sigma, nullptr);
    jacobian->resize(2 * ns, 3 * n);
    Eigen::VectorXd X(3 * n);
    X << y, yd, ydd;
    for (int k = 0; k < 3 * n; ++k) {
      const double h = fd_step_ > 0 ? fd_step_ : std::cbrt(1.1e-16) * (1.0 + std::abs(X[k]));
      Eigen::VectorXd Xp = X, Xm = X, ap, sp, am, sm;
      Xp[k] += h, Xm[k] -= h;
      station_drives(Xp.head(n), Xp.segment(n, n), Xp.tail(n), psi, f, ap, sp, nullptr);
      station_drives(Xm.head(n), Xm.segment(n, n), Xm.tail(n), psi, f, am, sm, nullptr);
      for (int st = 0; st < ns; ++st)
        (*jacobian)(2 * st, k) = (ap[st] - am[st]) / (2 * h), (*jacobian)(2 * st + 1, k) = (sp[st] - sm[st]) / (2 * h);
    }
    return;
  }
  if (jacobian) jacobian->setZero(2 * ns, 3 * n);
  const PitchControls& c = f.controls;
  const double cp = std::cos(psi), sp = std::sin(psi);
  const double th = c.theta0 + c.theta1c * cp + c.theta1s * sp, thd = -c.theta1c * sp + c.theta1s * cp,
               thdd = -c.theta1c * cp - c.theta1s * sp;
  LocalState ls;
  for (int st = 0; st < ns; ++st) {
    const LoadPoint& p = stations_[static_cast<size_t>(st)].point;
    local_state(p, y.data(), yd.data(), ydd.data(), ls);
    if (!jacobian) {
      std::array<ad::TimeJet<double>, inertia::kLocalVariables> z;
      for (int k = 0; k < inertia::kLocalVariables; ++k) z[k] = ad::time_jet<double>(ls.z[k], ls.zd[k], ls.zdd[k]);
      const auto d = inertia::deformed_section(frame_, p.x, z, ad::time_jet<double>(th + p.twist, thd, thdd));
      const auto a = aero::airfoil_state_drive(p.aero, airfoil_, d, f.stream, ad::time_jet<double>(psi, 1.0, 0.0));
      upwash_rate[st] = a.upwash_rate, sigma[st] = a.rate_scale;
      continue;
    }
    using G = ad::Gradient<18>;
    std::array<ad::TimeJet<G>, inertia::kLocalVariables> z;
    for (int k = 0; k < inertia::kLocalVariables; ++k)
      z[k] = ad::time_jet<G>(G::variable(ls.z[k], k), G::variable(ls.zd[k], 6 + k), G::variable(ls.zdd[k], 12 + k));
    const auto d = inertia::deformed_section(frame_, p.x, z, ad::time_jet<G>(G(th + p.twist), G(thd), G(thdd)));
    const auto a = aero::airfoil_state_drive(p.aero, airfoil_, d, f.stream, ad::time_jet<G>(G(psi), G(1.0), G(0.0)));
    upwash_rate[st] = a.upwash_rate.a, sigma[st] = a.rate_scale.a;
    const G* out[2] = {&a.upwash_rate, &a.rate_scale};
    for (int o = 0; o < 2; ++o) {
      const double* D = out[o]->v;  // d/dz (0..5), d/dz' (6..11), d/dz'' (12..17)
      auto row = jacobian->row(2 * st + o);
      for (int B = 0; B < 3; ++B)
        for (int m = 0; m < n; ++m) {
          double v = 0.0;
          for (int k = 0; k < 5; ++k) v += D[6 * B + k] * p.fields(k, m);
          row[B * n + m] = v;
        }
      // The foreshortening: du = -Gy.dy, du' = -Gy'.dy - Gy.dy', du'' = -Gy''.dy - 2 Gy'.dy' - Gy.dy''.
      const int u = inertia::kU;
      row.segment(0, n) -= D[u] * ls.Gy.transpose() + D[6 + u] * ls.Gyd.transpose() + D[12 + u] * ls.Gydd.transpose();
      row.segment(n, n) -= D[6 + u] * ls.Gy.transpose() + 2.0 * D[12 + u] * ls.Gyd.transpose();
      row.segment(2 * n, n) -= D[12 + u] * ls.Gy.transpose();
    }
  }
}

Eigen::VectorXd BladeEquations::airfoil_state_rates(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                                    const Eigen::VectorXd& ydd, const Eigen::VectorXd& d, double psi,
                                                    const FlightState& f) const {
  const int ns = static_cast<int>(stations_.size());
  if (d.size() != 2 * ns) throw std::invalid_argument("BladeEquations: wrong number of airfoil states");
  Eigen::VectorXd ar, sg;
  station_drives(y, yd, ydd, psi, f, ar, sg, nullptr);
  const double A[2] = {indicial_.A1, indicial_.A2}, B[2] = {indicial_.b1, indicial_.b2};
  Eigen::VectorXd r(2 * ns);
  for (int st = 0; st < ns; ++st)
    for (int i = 0; i < 2; ++i) r[2 * st + i] = -sg[st] * B[i] * d[2 * st + i] - A[i] * ar[st];
  return r;
}

FlightState BladeEquations::with_inflow_states(const FlightState& f, const Eigen::VectorXd& w) const {
  FlightState g = f;
  if (w.size() == 0) return g;
  if (!f.inflow_states.set())
    throw std::invalid_argument("BladeEquations: the blade carries inflow states but the flight state has no "
                                "inflow-state equations (FlightState::inflow_states)");
  if (w.size() != f.inflow_states.size())
    throw std::invalid_argument("BladeEquations: " + std::to_string(w.size()) + " inflow states for a model of " +
                                std::to_string(f.inflow_states.size()));
  g.stream.inflow.set_state_inflow(f.inflow_states.model.states, w.data());
  return g;
}

// The rotating hub frame (x outward along the blade at psi, y in the direction of rotation, z up)
// to the shaft frame: (X, Y) = R(psi) (x, y). C_T = k_T F_z / (pi rho); C_c = -k_M M_Y / (pi rho) and
// C_s = k_M M_X / (pi rho) with (M_X, M_Y) = R(psi) (M_x, M_y): the single blade's flap moment m = -M_y
// gives (m cos psi, m sin psi) (doc/theory/dynamic-inflow.md, "Closing the single-blade problem").
Eigen::Matrix<double, 3, 6> BladeEquations::inflow_load_map(double psi, const FlightState& f) const {
  const double c = std::cos(psi), s = std::sin(psi), k = 1.0 / (M_PI * rotor_.air_density);
  const auto& q = f.inflow_states;
  Eigen::Matrix<double, 3, 6> P = Eigen::Matrix<double, 3, 6>::Zero();
  // The closure's weights of harmonics 0 and 1 (zero outside its interblade group).
  const double kT = q.harmonic_weight(0), kM = q.harmonic_weight(1);
  P(0, 2) = k * kT;
  // M_X = c M_x - s M_y,  M_Y = s M_x + c M_y.
  P(1, 3) = -k * kM * s, P(1, 4) = -k * kM * c;
  P(2, 3) = k * kM * c, P(2, 4) = -k * kM * s;
  return P;
}

Eigen::Vector3d BladeEquations::inflow_loads(const HubLoads& a, double psi, const FlightState& f) const {
  Eigen::Matrix<double, 6, 1> h;
  h << a.force, a.moment;
  return inflow_load_map(psi, f) * h;
}

HubLoads BladeEquations::aerodynamic_hub_loads(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                               const Eigen::VectorXd& ydd, double psi, const FlightState& f) const {
  FlightState fa = f;
  fa.inertia_loads = false;
  Eigen::VectorXd Q;
  double hub[6];
  generalized_loads(y, yd, ydd, psi, fa, Q, hub);
  HubLoads h;
  h.force = {hub[0], hub[1], hub[2]};
  h.moment = {hub[3], hub[4], hub[5]};
  return h;
}

fem::FieldValues BladeEquations::deflection_at(const Eigen::VectorXd& y, double x) const {
  return fem::displacement_field(mesh_, phi_global_ * y, x);
}

Eigen::Vector3d BladeEquations::tip_deflection(const Eigen::VectorXd& y) const {
  const fem::FieldValues f = deflection_at(y, mesh_.nodes().back());
  return {f[fem::kFieldV], f[fem::kFieldW], f[fem::kFieldPhi]};
}

}  // namespace imra::solve
