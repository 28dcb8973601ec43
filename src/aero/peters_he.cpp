#include "aero/peters_he.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace imra::aero {

namespace {

constexpr int kMaxPower = 24;

// k!! in long double, (-1)!! = 0!! = 1.
long double double_factorial(int k) {
  long double v = 1.0L;
  for (int i = k; i > 1; i -= 2) v *= static_cast<long double>(i);
  return v;
}

void check_index(int m, int n, const char* what) {
  if (m < 0 || n <= m || (m + n) % 2 == 0 || n > kMaxPower + 1)
    throw std::invalid_argument(std::string(what) + ": no Peters-He state (m, n) = (" + std::to_string(m) + ", " +
                                std::to_string(n) + "): needs 0 <= m < n <= " + std::to_string(kMaxPower + 1) +
                                " with m + n odd");
}

long double h_long(int m, int n) {
  return double_factorial(n + m - 1) * double_factorial(n - m - 1) /
         (double_factorial(n + m) * double_factorial(n - m));
}

std::string label(const PetersHeIndex& s) {
  return std::string(s.sine ? "B" : "A") + std::to_string(s.harmonic) + "_" + std::to_string(s.radial);
}

}  // namespace

// doc/theory/peters-he-inflow.md, (5).
double peters_he_h(int m, int n) {
  check_index(m, n, "peters_he_h");
  return static_cast<double>(h_long(m, n));
}

// doc/theory/peters-he-inflow.md, (3)-(4): phi = c_0 r^m sum_l [(a)_l (b)_l / ((c)_l l!)] r^(2l),
// a = (n+m+2)/2, b = -(n-m-1)/2, c = m+1, c_0 = sqrt((2n+1) H_n^m) (n+m)!! / ((2m)!! (n-m-1)!!); each
// coefficient from the last by the ratio (l+a)(l+b)/((l+1)(l+c)), no sums, in long double.
std::vector<double> peters_he_shape(int m, int n) {
  check_index(m, n, "peters_he_shape");
  std::vector<double> c(static_cast<std::size_t>(n), 0.0);
  long double t = std::sqrt(static_cast<long double>(2 * n + 1) * h_long(m, n)) * double_factorial(n + m) /
                  (double_factorial(2 * m) * double_factorial(n - m - 1));
  const long double a = 0.5L * (n + m + 2), b = -0.5L * (n - m - 1), cc = m + 1;
  for (int l = 0; m + 2 * l <= n - 1; ++l) {
    c[static_cast<std::size_t>(m + 2 * l)] = static_cast<double>(t);
    t *= (l + a) * (l + b) / ((l + 1) * (l + cc));
  }
  return c;
}

// doc/theory/peters-he-inflow.md, (12) (Peters & He 1991, 1995).
double peters_he_gamma(int r, int j, int m, int n) {
  check_index(r, j, "peters_he_gamma");
  check_index(m, n, "peters_he_gamma");
  const long double hh = std::sqrt(h_long(m, n) * h_long(r, j));
  const long double p = static_cast<long double>(2 * n + 1) * (2 * j + 1);
  if ((r + m) % 2 == 0) {
    const int e = (n + j - 2 * r) / 2;
    const long double sign = e % 2 == 0 ? 1.0L : -1.0L;
    const long double d = static_cast<long double>(n - j);
    return static_cast<double>(sign * 2.0L * std::sqrt(p) /
                               (hh * (n + j) * (n + j + 2) * (d * d - 1.0L)));
  }
  if (std::abs(n - j) != 1) return 0.0;
  const long double sign = r > m ? 1.0L : -1.0L;
  return static_cast<double>(sign * std::numbers::pi_v<long double> / (2.0L * hh * std::sqrt(p)));
}

std::vector<PetersHeIndex> peters_he_states(int max_harmonic, int max_power) {
  if (max_harmonic < 0)
    throw std::invalid_argument("Peters-He inflow: max_harmonic must be >= 0, got " + std::to_string(max_harmonic));
  if (max_power < 0 || max_power > kMaxPower)
    throw std::invalid_argument("Peters-He inflow: max_power (the highest power of r) must be in 0 .. " +
                                std::to_string(kMaxPower) + ", got " + std::to_string(max_power));
  if (max_harmonic > max_power)
    throw std::invalid_argument("Peters-He inflow: max_harmonic " + std::to_string(max_harmonic) +
                                " exceeds max_power " + std::to_string(max_power) +
                                ": harmonic m has no radial shape below r^m");
  std::vector<PetersHeIndex> s;
  for (int sine = 0; sine < 2; ++sine)
    for (int m = sine; m <= max_harmonic; ++m)
      for (int n = m + 1; n - 1 <= max_power; n += 2) s.push_back({m, n, sine == 1});
  return s;
}

// doc/theory/peters-he-inflow.md, (13).
Eigen::MatrixXd peters_he_gain_shape(const std::vector<PetersHeIndex>& states, double chi) {
  const auto K = static_cast<Eigen::Index>(states.size());
  const double X = std::tan(0.5 * chi);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(K, K);
  for (Eigen::Index i = 0; i < K; ++i) {
    const auto& row = states[static_cast<std::size_t>(i)];
    for (Eigen::Index k = 0; k < K; ++k) {
      const auto& col = states[static_cast<std::size_t>(k)];
      if (row.sine != col.sine) continue;
      const int r = row.harmonic, m = col.harmonic;
      const double g = peters_he_gamma(r, row.radial, m, col.radial);
      if (g == 0.0) continue;
      double f;
      if (r == 0) {
        f = std::pow(X, m);
      } else {
        const double alt = std::min(r, m) % 2 == 0 ? 1.0 : -1.0;
        const double far = std::pow(X, m + r);
        f = std::pow(X, std::abs(m - r)) + (row.sine ? -alt : alt) * far;
      }
      L(i, k) = f * g;
    }
  }
  return L;
}

FiniteStateInflow peters_he(const DiskFlow& flow, int max_harmonic, int max_power, PetersHeFlow flow_parameter) {
  const auto index = peters_he_states(max_harmonic, max_power);
  const double VT = total_flow(flow);
  if (!(VT > 0.0))
    throw std::invalid_argument("Peters-He inflow: no flow through the disk (V_T = sqrt(mu^2 + lambda^2) = 0)");
  const double V = mass_flow(flow);
  if (!(V > 0.0))
    throw std::invalid_argument("Peters-He inflow: the mass-flow parameter V must be > 0, got " + std::to_string(V));
  const auto K = static_cast<Eigen::Index>(index.size());
  FiniteStateInflow model;
  Eigen::VectorXd s(K), k(K), vm(K);
  for (Eigen::Index i = 0; i < K; ++i) {
    const auto& st = index[static_cast<std::size_t>(i)];
    InflowStateShape shape;
    shape.harmonic = st.harmonic;
    shape.sine = st.sine;
    shape.shape = peters_he_shape(st.harmonic, st.radial);
    shape.drive = shape.shape;
    shape.label = label(st);
    model.states.push_back(std::move(shape));
    // (15): tau_P / 2 = s tau, s = 1/4 for m = 0 (tau_P^0 = (1/2) sum int f phi dr), 1/2 for m > 0.
    s[i] = st.harmonic == 0 ? 0.25 : 0.5;
    k[i] = 2.0 / std::numbers::pi * peters_he_h(st.harmonic, st.radial);
    const bool thrust_state = st.harmonic == 0 && st.radial == 1;
    vm[i] = thrust_state && flow_parameter == PetersHeFlow::steady ? VT : V;
  }
  const Eigen::MatrixXd Lhat = peters_he_gain_shape(index, wake_skew(flow));
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(Lhat);
  if (!lu.isInvertible())
    throw std::invalid_argument("Peters-He inflow: the gain matrix is singular at this wake skew");
  model.apparent_mass = k.cwiseQuotient(s).asDiagonal();
  model.gain_inverse = vm.cwiseQuotient(s).asDiagonal() * lu.inverse();
  return model;
}

Eigen::VectorXd steady_inflow_states(const FiniteStateInflow& model, const Eigen::VectorXd& tau) {
  if (tau.size() != model.size())
    throw std::invalid_argument("steady_inflow_states: tau has " + std::to_string(tau.size()) +
                                " entries, the model " + std::to_string(model.size()) + " states");
  return model.gain_inverse.fullPivLu().solve(tau);
}

std::vector<std::complex<double>> free_inflow_exponents(const FiniteStateInflow& model) {
  const Eigen::MatrixXd A = -model.apparent_mass.fullPivLu().solve(model.gain_inverse);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  std::vector<std::complex<double>> e(es.eigenvalues().begin(), es.eigenvalues().end());
  std::sort(e.begin(), e.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return e;
}

}  // namespace imra::aero
