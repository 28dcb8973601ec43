#pragma once
// compose: the chain rule from a function's partial derivatives. For f evaluated in
// doubles at the scalar parts of M inputs x_j, with its value and partials in a
// Gradient<M> g (g.a = f, g.v[j] = df/dx_j), and the inputs as scalars X_j of a wider
// type that carry derivatives in their own directions,
//   F = f + sum_j (df/dx_j) (X_j - x_j)
// has F's value f and F's derivatives sum_j (df/dx_j) dX_j: exactly f composed with X to
// first order. Used where a few local numbers feed an expensive function (the deformed
// triad of inertia/deformed_section.hpp): the function is differentiated in the few numbers,
// not in every direction of the wide scalar. x points to (at least) M inputs.
#include "ad/gradient.hpp"

namespace imra::ad {

template <int M>
inline double compose(const Gradient<M>& g, const double*) {
  return g.a;
}

template <int M, int N>
inline Gradient<N> compose(const Gradient<M>& g, const Gradient<N>* x) {
  Gradient<N> r(g.a);
  for (int j = 0; j < M; ++j) {
    const double d = g.v[j];
    if (d == 0.0) continue;
    for (int i = 0; i < N; ++i) r.v[i] += d * x[j].v[i];
  }
  return r;
}

}  // namespace imra::ad
