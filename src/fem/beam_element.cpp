#include "fem/beam_element.hpp"

#include <cmath>

#include "fem/gauss_quadrature.hpp"
#include "fem/shape_functions.hpp"

namespace imra::fem {

namespace {
using Vec = Eigen::Matrix<double, kElementDofs, 1>;

// Symmetric rank-2 update: K += c (a b^T + b a^T).
void sym(ElementMatrix& K, double c, const Vec& a, const Vec& b) {
  K.noalias() += c * (a * b.transpose() + b * a.transpose());
}
void outer(ElementMatrix& K, double c, const Vec& a) {
  K.noalias() += c * a * a.transpose();
}
}  // namespace

ElementMatrices beam_element_matrices(const model::RotorModel& rotor, const TensionField& tension, double x0, double x1,
                                      double pitch) {
  ElementMatrices E;
  const double l = x1 - x0;
  for_each_quadrature_point(rotor.blade, x0, x1, [&](double x, double wq, double, double) {
    const double s = (x - x0) / l;
    const HermiteValues H = hermite_cubic(s, l);
    const QuadraticValues N = lagrange_quadratic(s, l);
    Vec v = Vec::Zero(), vx = Vec::Zero(), vxx = Vec::Zero();
    Vec w = Vec::Zero(), wx = Vec::Zero(), wxx = Vec::Zero();
    Vec p = Vec::Zero(), px = Vec::Zero();
    for (int i = 0; i < 4; ++i) {
      v[i] = H.h[i], vx[i] = H.dh[i], vxx[i] = H.d2h[i];
      w[4 + i] = H.h[i], wx[4 + i] = H.dh[i], wxx[4 + i] = H.d2h[i];
    }
    for (int i = 0; i < 3; ++i) p[8 + i] = N.n[i], px[8 + i] = N.dn[i];

    const model::SectionProperties sp = rotor.blade.at(x);
    const double th = pitch + sp.twist, c = std::cos(th), sn = std::sin(th);
    // Bending stiffness in the (lag, flap) axes of the pitched section.
    const double kvv = sp.ei_lag * c * c + sp.ei_flap * sn * sn;
    const double kww = sp.ei_flap * c * c + sp.ei_lag * sn * sn;
    const double kvw = (sp.ei_lag - sp.ei_flap) * sn * c;
    outer(E.elastic, wq * kvv, vxx);
    outer(E.elastic, wq * kww, wxx);
    sym(E.elastic, wq * kvw, vxx, wxx);
    outer(E.elastic, wq * sp.gj, px);

    const double m = sp.mass, T = tension(x);
    outer(E.tension, wq * T, vx);
    outer(E.tension, wq * T, wx);
    outer(E.inertial, -wq * m, v);
    sym(E.inertial, wq * m * sp.eg * sn, v, p);
    outer(E.inertial, wq * m * (sp.km2 * sp.km2 - sp.km1 * sp.km1) * std::cos(2 * th), p);
    sym(E.inertial, wq * m * sp.eg * x, p, Vec(c * wx - sn * vx));
    // Rotary inertia of the section in bending: the centrifugal part
    // -1/2 m (k_m2^2 sin^2 + k_m1^2 cos^2) w'^2 (a flap rotation tilts the section's
    // principal axes out of the plane of rotation; a lag rotation does not).
    const double k1 = sp.km1 * sp.km1, k2 = sp.km2 * sp.km2;
    outer(E.inertial, -wq * m * (k2 * sn * sn + k1 * c * c), wx);

    outer(E.mass, wq * m, v);
    outer(E.mass, wq * m, w);
    sym(E.mass, wq * m * sp.eg, p, Vec(c * w - sn * v));
    outer(E.mass, wq * m * sp.km_squared(), p);
    // and its kinetic part 1/2 m [k_m2^2 (a')^2 + k_m1^2 (b')^2], a = v' cos + w' sin the
    // rotation about the section's normal, b = -v' sin + w' cos about its chord.
    outer(E.mass, wq * m * k2, Vec(c * vx + sn * wx));
    outer(E.mass, wq * m * k1, Vec(c * wx - sn * vx));
  });
  return E;
}

AxialElementMatrices axial_element_matrices(const model::RotorModel& rotor, double x0, double x1) {
  AxialElementMatrices A;
  const double l = x1 - x0;
  for_each_quadrature_point(rotor.blade, x0, x1, [&](double x, double wq, double, double) {
    const HermiteValues H = hermite_cubic((x - x0) / l, l);
    const model::SectionProperties sp = rotor.blade.at(x);
    for (int i = 0; i < 4; ++i) {
      A.load[i] += wq * sp.mass * x * H.h[i];
      for (int j = 0; j < 4; ++j) {
        A.mass(i, j) += wq * sp.mass * H.h[i] * H.h[j];
        A.inertial(i, j) -= wq * sp.mass * H.h[i] * H.h[j];
        A.elastic(i, j) += wq * sp.ea * H.dh[i] * H.dh[j];
      }
    }
  });
  return A;
}

}  // namespace imra::fem
