#pragma once
// Gauss-Legendre quadrature on [0, 1]: n points integrate polynomials of
// degree 2n - 1 exactly.
#include <vector>

namespace imra::fem {

struct QuadratureRule {
  std::vector<double> points;   // in [0, 1]
  std::vector<double> weights;  // sum to 1
};

const QuadratureRule& gauss_legendre(int n);  // 1 <= n <= 16, cached

}  // namespace imra::fem
