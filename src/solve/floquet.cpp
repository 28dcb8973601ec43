#include "solve/floquet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solve/magnus_transition.hpp"

namespace imra::solve {

TransitionMatrix transition_matrix(const PeriodicMatrix& A, int n, const TransitionOptions& o) {
  OdeOptions ode;
  ode.relative_tolerance = o.relative_tolerance;
  ode.absolute_tolerance = o.absolute_tolerance;
  ode.max_steps = o.max_steps;
  // transition_history integrates by Adams, not BDF: Phi' = A Phi is oscillatory and not stiff
  // (doc/theory/floquet.md, "Integrator").
  std::vector<double> times;
  for (int k = 1; k < o.samples; ++k) times.push_back(o.period * k / o.samples);
  times.push_back(o.period);
  TransitionHistory h;
  try {
    MagnusOptions m;
    m.threads = o.threads;
    m.check_last_only = true;  // Phi(T) to the tolerance; the samples for the Floquet modes' harmonics
    h = o.magnus ? magnus_transition_history(A, n, times, ode, m) : transition_history(A, n, times, ode, o.threads);
  } catch (const SolverError& e) {
    throw SolverError(std::string("Floquet ") + e.what());
  }
  TransitionMatrix t{h.phi.back(), h.steps, {}};
  if (o.samples > 0) {
    t.samples.push_back(Eigen::MatrixXd::Identity(n, n));
    t.samples.insert(t.samples.end(), h.phi.begin(), h.phi.end() - 1);
  }
  return t;
}

void sort_least_stable_first(std::vector<CharacteristicExponent>& exponents) {
  std::stable_sort(exponents.begin(), exponents.end(), [](const auto& a, const auto& b) {
    if (a.exponent.real() != b.exponent.real()) return a.exponent.real() > b.exponent.real();
    return a.exponent.imag() > b.exponent.imag();
  });
}

std::vector<CharacteristicExponent> characteristic_exponents(const Eigen::MatrixXd& phi, double period) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(phi);
  if (es.info() != Eigen::Success) throw SolverError("Floquet: eigenvalues of the transition matrix failed");
  std::vector<CharacteristicExponent> out;
  // A multiplier below the round-off of Phi's eigenvalues (eps max |Phi|) is not resolved; its
  // exponent is taken at that floor (a lower bound of the damping: about -5.7/rev for |Phi| ~ 1),
  // not at -inf for an exact zero (doc/theory/floquet.md, "Numerics").
  const double floor = std::numeric_limits<double>::epsilon() * phi.cwiseAbs().maxCoeff();
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    CharacteristicExponent c;
    c.multiplier = es.eigenvalues()[k];
    c.exponent = std::complex<double>(std::log(std::max(std::abs(c.multiplier), floor)), std::arg(c.multiplier)) / period;
    c.eigenvector = es.eigenvectors().col(k);
    out.push_back(c);
  }
  sort_least_stable_first(out);
  return out;
}

std::vector<IdentifiedExponent> identify_modes(const std::vector<CharacteristicExponent>& exponents,
                                               const std::vector<double>& mode_frequencies, double period) {
  const int n = static_cast<int>(mode_frequencies.size());
  std::vector<IdentifiedExponent> out;
  for (const auto& c : exponents) {
    if (c.eigenvector.size() != 2 * n)
      throw std::invalid_argument("identify_modes: eigenvectors must have 2 x (number of modes) components");
    IdentifiedExponent id;
    id.exponent = c;
    // velocities scaled by 1/|eta| so displacement and velocity parts weigh alike
    id.participation = modal_participation(c.eigenvector, n, std::abs(c.exponent));
    id.mode = static_cast<int>(std::max_element(id.participation.begin(), id.participation.end()) -
                               id.participation.begin());
    const double w = mode_frequencies[static_cast<size_t>(id.mode)];
    const double im = c.exponent.imag();
    // the positive or the negative branch of the conjugate pair, whichever is nearer
    const double a = resolve_frequency(im, w, period), b = resolve_frequency(im, -w, period);
    id.frequency = std::abs(a - w) <= std::abs(b + w) ? a : b;
    id.damping = c.exponent.real();
    out.push_back(std::move(id));
  }
  return out;
}

std::vector<double> modal_participation(const Eigen::VectorXcd& x, int n, double scale, int extra) {
  scale = std::max(scale, 1e-12);
  std::vector<double> p(static_cast<size_t>(n + extra));
  double sum = 0.0;
  for (int j = 0; j < n; ++j) {
    p[static_cast<size_t>(j)] = std::norm(x[j]) + std::norm(x[n + j]) / (scale * scale);
    sum += p[static_cast<size_t>(j)];
  }
  for (int k = 0; k < extra; ++k) {
    // An inflow state acts like a velocity (the normal velocity U_P): weighted as the rates are.
    p[static_cast<size_t>(n + k)] = std::norm(x[2 * n + k]) / (scale * scale);
    sum += p[static_cast<size_t>(n + k)];
  }
  for (auto& v : p) v /= sum > 0 ? sum : 1.0;
  return p;
}

double resolve_frequency(double imaginary_part, double estimate, double period) {
  const double step = 2.0 * 3.14159265358979323846 / period;
  const double k = std::round((estimate - imaginary_part) / step);
  return imaginary_part + k * step;
}

}  // namespace imra::solve
