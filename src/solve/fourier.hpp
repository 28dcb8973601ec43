#pragma once
// Fourier series in azimuth for the periodic response (doc/theory/periodic-response.md):
// a real periodic signal sampled at N uniform azimuths psi_j = 2 pi j / N, its
// harmonics, and the trigonometric interpolant of sampled periodic matrices
// (the coefficient matrices of the linearized system between samples).
#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace imra::solve {

inline constexpr double kTwoPi = 6.283185307179586476925286766559;

inline std::vector<double> uniform_azimuths(int n) {
  std::vector<double> psi(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) psi[static_cast<size_t>(j)] = kTwoPi * j / n;
  return psi;
}

// [1, cos psi, sin psi, ..., cos H psi, sin H psi] and its first two psi-derivatives.
struct HarmonicBasis {
  Eigen::RowVectorXd e, de, dde;
};
inline HarmonicBasis harmonic_basis(int harmonics, double psi) {
  const int m = 2 * harmonics + 1;
  HarmonicBasis b{Eigen::RowVectorXd::Zero(m), Eigen::RowVectorXd::Zero(m), Eigen::RowVectorXd::Zero(m)};
  b.e[0] = 1.0;
  for (int h = 1; h <= harmonics; ++h) {
    const double c = std::cos(h * psi), s = std::sin(h * psi);
    b.e[2 * h - 1] = c, b.e[2 * h] = s;
    b.de[2 * h - 1] = -h * s, b.de[2 * h] = h * c;
    b.dde[2 * h - 1] = -h * h * c, b.dde[2 * h] = -h * h * s;
  }
  return b;
}

// Harmonics 0..H of samples f_j at the uniform azimuths (DFT; the n/rev
// Nyquist term, for even N, is halved into the cosine): (c0, a1, b1, ..., aH, bH).
inline Eigen::VectorXd harmonics_of(const Eigen::VectorXd& samples, int harmonics) {
  const int n = static_cast<int>(samples.size());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(2 * harmonics + 1);
  for (int j = 0; j < n; ++j) {
    const double psi = kTwoPi * j / n;
    c[0] += samples[j] / n;
    for (int h = 1; h <= harmonics; ++h) {
      const double w = (2 * h == n) ? 1.0 / n : 2.0 / n;
      c[2 * h - 1] += w * samples[j] * std::cos(h * psi);
      c[2 * h] += w * samples[j] * std::sin(h * psi);
    }
  }
  return c;
}

// Trigonometric interpolant of N uniform samples of a periodic matrix: exact at
// the samples, spectrally accurate between them for smooth A(psi). Rows that are the
// same at every sample (the [0 I] rows of a state matrix, the zero row of an augmented
// system) are constant and kept as they are; only the other rows are interpolated
// (doc/theory/periodic-response.md, "Interpolating the state matrices").
class PeriodicInterpolant {
 public:
  PeriodicInterpolant() = default;
  explicit PeriodicInterpolant(const std::vector<Eigen::MatrixXd>& samples) {
    const int n = static_cast<int>(samples.size());
    harmonics_ = n / 2;
    rows_ = static_cast<int>(samples.front().rows());
    cols_ = static_cast<int>(samples.front().cols());
    constant_ = samples.front();
    for (int r = 0; r < rows_; ++r) {
      bool same = true;
      for (int j = 1; j < n && same; ++j) same = (samples[static_cast<size_t>(j)].row(r).array() == constant_.row(r).array()).all();
      if (!same) varying_.push_back(r);
    }
    const int rv = static_cast<int>(varying_.size());
    cos_.assign(static_cast<size_t>(harmonics_ + 1), Eigen::MatrixXd::Zero(rv, cols_));
    sin_ = cos_;
    Eigen::MatrixXd rows(rv, cols_);
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < rv; ++k) rows.row(k) = samples[static_cast<size_t>(j)].row(varying_[static_cast<size_t>(k)]);
      const double psi = kTwoPi * j / n;
      cos_[0] += rows / n;
      for (int h = 1; h <= harmonics_; ++h) {
        const double w = (2 * h == n) ? 1.0 / n : 2.0 / n;
        cos_[static_cast<size_t>(h)] += (w * std::cos(h * psi)) * rows;
        sin_[static_cast<size_t>(h)] += (w * std::sin(h * psi)) * rows;
      }
    }
  }
  void evaluate(double psi, Eigen::MatrixXd& out) const {
    thread_local Eigen::MatrixXd sum;
    sum = cos_[0];
    const double c1 = std::cos(psi), s1 = std::sin(psi);
    double c = 1.0, s = 0.0;
    for (int h = 1; h <= harmonics_; ++h) {
      const double cn = c * c1 - s * s1, sn = s * c1 + c * s1;
      c = cn, s = sn;
      sum += c * cos_[static_cast<size_t>(h)] + s * sin_[static_cast<size_t>(h)];
    }
    out = constant_;
    for (size_t k = 0; k < varying_.size(); ++k) out.row(varying_[k]) = sum.row(static_cast<Eigen::Index>(k));
  }
  int harmonics() const { return harmonics_; }
  // The rows that vary with psi (the others are constant_).
  const std::vector<int>& varying_rows() const { return varying_; }

 private:
  int harmonics_ = 0, rows_ = 0, cols_ = 0;
  Eigen::MatrixXd constant_;
  std::vector<int> varying_;
  std::vector<Eigen::MatrixXd> cos_, sin_;
};

}  // namespace imra::solve
