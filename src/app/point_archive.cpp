#include "app/point_archive.hpp"

#include <complex>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <type_traits>

namespace imra::app {

namespace {

using namespace solve;

// One field list per structure (fields() below), walked by a writer or by a reader.
class Writer {
 public:
  std::string bytes;
  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T> || std::is_enum_v<T>> operator()(T& v) {
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void operator()(std::complex<double>& v) { raw(&v, sizeof v); }
  void operator()(std::string& s) {
    size_t n = s.size();
    (*this)(n);
    bytes.append(s);
  }
  template <typename Scalar, int R, int C, int O, int MR, int MC>
  void operator()(Eigen::Matrix<Scalar, R, C, O, MR, MC>& m) {
    Eigen::Index r = m.rows(), c = m.cols();
    (*this)(r), (*this)(c);
    raw(m.data(), sizeof(Scalar) * static_cast<size_t>(r * c));
  }
  template <typename T>
  void operator()(std::vector<T>& v) {
    size_t n = v.size();
    (*this)(n);
    for (auto& x : v) item(x);
  }
  void operator()(std::vector<bool>& v) {
    size_t n = v.size();
    (*this)(n);
    for (size_t i = 0; i < n; ++i) {
      bool b = v[i];
      (*this)(b);
    }
  }
  template <typename T>
  void operator()(std::optional<T>& o) {
    bool has = o.has_value();
    (*this)(has);
    if (has) item(*o);
  }
  template <typename T>
  void item(T& x);

 private:
  void raw(const void* p, size_t n) { bytes.append(static_cast<const char*>(p), n); }
};

class Reader {
 public:
  explicit Reader(const std::string& b) : b_(b) {}
  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T> || std::is_enum_v<T>> operator()(T& v) {
    raw(&v, sizeof v);
  }
  void operator()(std::complex<double>& v) { raw(&v, sizeof v); }
  void operator()(std::string& s) {
    size_t n = 0;
    (*this)(n);
    need(n);
    s.assign(b_, at_, n);
    at_ += n;
  }
  template <typename Scalar, int R, int C, int O, int MR, int MC>
  void operator()(Eigen::Matrix<Scalar, R, C, O, MR, MC>& m) {
    Eigen::Index r = 0, c = 0;
    (*this)(r), (*this)(c);
    if (r < 0 || c < 0) throw std::runtime_error("point archive: a negative matrix size");
    need(sizeof(Scalar) * static_cast<size_t>(r * c));
    m.resize(r, c);
    raw(m.data(), sizeof(Scalar) * static_cast<size_t>(r * c));
  }
  template <typename T>
  void operator()(std::vector<T>& v) {
    size_t n = 0;
    (*this)(n);
    need(n);  // every item takes at least one byte
    v.resize(n);
    for (auto& x : v) item(x);
  }
  void operator()(std::vector<bool>& v) {
    size_t n = 0;
    (*this)(n);
    need(n);
    v.assign(n, false);
    for (size_t i = 0; i < n; ++i) {
      bool x = false;
      (*this)(x);
      v[i] = x;
    }
  }
  template <typename T>
  void operator()(std::optional<T>& o) {
    bool has = false;
    (*this)(has);
    o.reset();
    if (has) item(o.emplace());
  }
  template <typename T>
  void item(T& x);
  bool done() const { return at_ == b_.size(); }

 private:
  void need(size_t n) const {
    if (n > b_.size() - at_) throw std::runtime_error("point archive: truncated");
  }
  void raw(void* p, size_t n) {
    need(n);
    if (n == 0) return;  // an empty matrix has no storage: memcpy must not see its null pointer
    std::memcpy(p, b_.data() + at_, n);
    at_ += n;
  }
  const std::string& b_;
  size_t at_ = 0;
};

// ---- the field lists --------------------------------------------------------

template <typename A> void fields(A& a, PitchControls& c) { a(c.theta0), a(c.theta1c), a(c.theta1s); }
template <typename A> void fields(A& a, aero::Inflow& i) { a(i.lambda_free), a(i.lambda_induced), a(i.kx), a(i.ky); }
template <typename A> void fields(A& a, FlightState& f) {
  fields(a, f.controls);
  a(f.stream.mu_x), a(f.stream.mu_y);
  fields(a, f.stream.inflow);
}
template <typename A> void fields(A& a, RotorLoads& l) { a(l.force), a(l.moment); }
template <typename A> void fields(A& a, IterationRecord& r) { a(r.iteration), a(r.residual), a(r.correction), a(r.note); }
template <typename A> void fields(A& a, PeriodicResponse& r) {
  a(r.method), a(r.converged), a(r.tolerance), a(r.history), a(r.psi), a(r.y), a(r.yd), a(r.ydd), a(r.w), a(r.wd);
}
template <typename A> void fields(A& a, TrimIteration& t) { a(t.iteration), a(t.cost), a(t.gradient), a(t.step); }
template <typename A> void fields(A& a, TrimResult& t) {
  a(t.converged), a(t.message), a(t.history), a(t.variables), a(t.residuals);
  fields(a, t.flight);
  fields(a, t.response);
  a(t.coefficients);
  fields(a, t.loads);
  a(t.response_residual), a(t.trim_residual), a(t.reduced_jacobian);
}
template <typename A> void fields(A& a, TrimCorrection& c) {
  a(c.iteration), a(c.trim_residual), a(c.response_residual), a(c.inflow_mismatch);
}
template <typename A> void fields(A& a, CrossCheck& c) {
  a(c.method), a(c.converged), a(c.max_difference), a(c.reference), a(c.note);
}
template <typename A> void fields(A& a, CharacteristicExponent& c) { a(c.multiplier), a(c.exponent), a(c.eigenvector); }
template <typename A> void fields(A& a, IdentifiedExponent& e) {
  fields(a, e.exponent);
  a(e.mode), a(e.participation), a(e.frequency), a(e.damping);
}
template <typename A> void fields(A& a, ModeExponent& m) {
  a(m.mode), a(m.real), a(m.imag), a(m.frequency), a(m.damping_ratio), a(m.participation), a(m.found), a(m.index);
  a(m.real_pair), a(m.lower_real), a(m.lower_index), a(m.label), a(m.continued);
}
template <typename A> void fields(A& a, StabilityResult& s) {
  a(s.modes), a(s.all), a(s.labels), a(s.steps), a(s.route), a(s.route_note), a(s.magnus);
}
template <typename A> void fields(A& a, HubHarmonic& h) { a(h.order), a(h.cos), a(h.sin); }
template <typename A> void fields(A& a, VibratoryHubLoads& h) {
  a(h.blades), a(h.psi), a(h.root), a(h.hub), a(h.steady), a(h.harmonics), a(h.highest_harmonic), a(h.other_harmonics),
      a(h.scale);
}
template <typename A> void fields(A& a, model::DynamicInflowSpec& s) {
  a(s.model), a(s.closure), a(s.mass_scale), a(s.harmonics), a(s.highest_power), a(s.steady_base), a(s.rotor);
}
template <typename A> void fields(A& a, aero::PittPeters& m) {
  a(m.flow.mu), a(m.flow.lambda), a(m.flow.lambda_i), a(m.chi), a(m.VT), a(m.V), a(m.M), a(m.L), a(m.L_inverse);
}
template <typename A> void fields(A& a, aero::InflowStateShape& s) {
  a(s.harmonic), a(s.sine), a(s.shape), a(s.drive), a(s.label);
}
template <typename A> void fields(A& a, aero::FiniteStateInflow& m) {
  a(m.states), a(m.apparent_mass), a(m.gain_inverse), a(m.hub_loads_drive);
}
template <typename A> void fields(A& a, aero::InflowStateEquations& e) {
  fields(a, e.model);
  a(e.reference), a(e.thrust_weight), a(e.moment_weight);
}
template <typename A> void fields(A& a, DynamicInflowPoint::Harmonic& h) { a(h.order), a(h.loads), a(h.states); }
template <typename A> void fields(A& a, DynamicInflowPoint& d) {
  fields(a, d.spec);
  fields(a, d.model);
  fields(a, d.equations);
  a(d.mean_loads), a(d.trim_states), a(d.steady_states), a(d.harmonics);
}
template <typename A> void fields(A& a, RotorExponent& e) {
  fields(a, e.exponent);
  a(e.frequency), a(e.mode), a(e.participation), a(e.group), a(e.group_share), a(e.label);
}
template <typename A> void fields(A& a, RotorInflowStability& r) {
  a(r.blades), a(r.modes), a(r.states), a(r.state_labels), a(r.exponents), a(r.steps);
}
template <typename A> void fields(A& a, FlightPoint::Timing& t) {
  a(t.response_cpu), a(t.response_wall), a(t.response_iterations), a(t.stability_cpu), a(t.stability_wall),
      a(t.point_cpu), a(t.point_wall);
}
template <typename A> void fields(A& a, FlightPoint& p) {
  a(p.value), a(p.label), a(p.status), a(p.failure), a(p.advance_ratio);
  fields(a, p.trim);
  a(p.corrections), a(p.trim_variables);
  fields(a, p.flight);
  a(p.shaft_angles);
  fields(a, p.response);
  a(p.tip);
  fields(a, p.loads);
  a(p.checks), a(p.stability);
  a(p.hub), a(p.inflow), a(p.rotor_inflow);
  fields(a, p.timing);
}

template <typename T>
void Writer::item(T& x) {
  if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) (*this)(x);
  else fields(*this, x);
}
template <typename T>
void Reader::item(T& x) {
  if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) (*this)(x);
  else fields(*this, x);
}

constexpr unsigned kMagic = 0x494d5241u;  // "IMRA"

}  // namespace

std::string pack_points(const std::vector<FlightPoint>& points) {
  Writer w;
  unsigned magic = kMagic;
  w(magic);
  std::vector<FlightPoint> copy = points;
  w(copy);
  return w.bytes;
}

std::vector<FlightPoint> unpack_points(const std::string& bytes) {
  Reader r(bytes);
  unsigned magic = 0;
  r(magic);
  if (magic != kMagic) throw std::runtime_error("point archive: not an archive of sweep points");
  std::vector<FlightPoint> points;
  r(points);
  if (!r.done()) throw std::runtime_error("point archive: trailing bytes");
  return points;
}

}  // namespace imra::app
