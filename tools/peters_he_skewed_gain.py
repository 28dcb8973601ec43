#!/usr/bin/env python3
"""The skewed-wake gain of Peters-He by a second method (doc/theory/peters-he-inflow.md, section 5a):
the convective pressure of each pressure mode integrated along the inclined stream line from far upstream
to each point of the disk, then projected on the pressure modes (the Galerkin of section 4). Writes
reference/peters_he_skewed_gain.csv: for each skew, entry and a tolerance (4 times the change between two
quadrature resolutions, at least 2e-6).

Run: nice -n 19 python3 tools/peters_he_skewed_gain.py  (about 10-20 minutes; sympy and mpmath only);
with --moments it prints instead the Pitt-Peters moments of the same inflow (section 8.2 of the doc)."""
import math
import os
import sys

import mpmath
from sympy import Rational, diff, factorial, lambdify, legendre, log, sqrt, symbols

mpmath.mp.dps = 40  # Q_n^m(i eta) for large eta is a difference of large terms
z, x = symbols("z x")
_modes = {}


def mode(m, n):
    """Pbar_n^m(nu) (float) and Q_n^m(i eta) / Q_n^m(i0) (mpmath), the branch decaying at infinity."""
    if (m, n) not in _modes:
        W = sum(Rational(2 * n - 4 * k - 1, (2 * k + 1) * (n - k)) * legendre(n - 2 * k - 1, z)
                for k in range((n - 1) // 2 + 1))
        Q = diff(legendre(n, z) * log((z + 1) / (z - 1)) / 2 - W, z, m) * (z**2 - 1)**Rational(m, 2)
        P = diff(legendre(n, x), x, m) * (1 - x**2)**Rational(m, 2) * sqrt((2 * n + 1) * factorial(n - m) / factorial(n + m))
        q = lambdify(z, Q, modules=["mpmath"])
        q0 = complex(q(mpmath.mpc(0, mpmath.mpf("1e-30"))))
        _modes[(m, n)] = (lambdify(x, P, modules=["math"]), q, q0)
    return _modes[(m, n)]


def trig(m, sine, psi):
    return math.sin(m * psi) if sine else math.cos(m * psi)


def pressure(m, n, sine, X, Y, Z):
    """Upper half space (Z >= 0) pressure of the mode whose jump is Delta p = Pbar_n^m(nu) t_m(psi)."""
    P, q, q0 = mode(m, n)
    rho, psi = math.hypot(X, Y), math.atan2(Y, X)
    # oblate spheroidal coordinates: eta^2 the positive root of A^2 + a A - Z^2 = 0, a = 1 - rho^2 - Z^2,
    # in the form without cancellation (just above the disk a > 0 and Z^2 << a^2)
    a = 1 - rho * rho - Z * Z
    w = math.sqrt(a * a + 4 * Z * Z)
    eta = math.sqrt(2 * Z * Z / (a + w) if a > 0 else 0.5 * (w - a))
    nu = min(Z / eta, 1.0) if eta > 1e-14 else math.sqrt(max(1 - rho * rho, 0.0))
    Qb = (complex(q(mpmath.mpc(0, eta))) / q0).real if eta > 1e-14 else 1.0
    return -0.5 * P(nu) * Qb * trig(m, sine, psi)


def gauss(nq):
    """Gauss-Legendre nodes and weights on [0, 1]."""
    xs, ws = [], []
    for i in range(1, nq + 1):
        t = math.cos(math.pi * (i - 0.25) / (nq + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, t
            for k in range(2, nq + 1):
                p0, p1 = p1, ((2 * k - 1) * t * p1 - (k - 1) * p0) / k
            dp = nq * (t * p1 - p0) / (t * t - 1)
            dt = p1 / dp
            t -= dt
            if abs(dt) < 1e-15:
                break
        xs.append(0.5 * (1 - t))
        ws.append(1.0 / ((1 - t * t) * dp * dp))
    return xs, ws


def inflow(m, n, sine, chi, X, Y, line):
    """lambda (positive down, V = 1) at the disk point: with d = (-sin chi, 0, cos chi) the upstream
    direction and e = (cos chi, 0, sin chi), d/dz = cos chi d.grad + sin chi e.grad, so
    lambda = int_0^inf dp/dz dt = cos chi Delta p / 2 + sin chi int_0^inf e.grad p dt."""
    s, c = math.sin(chi), math.cos(chi)
    nu0 = math.sqrt(max(1 - X * X - Y * Y, 0.0))
    P, _, _ = mode(m, n)
    value = c * P(nu0) * trig(m, sine, math.atan2(Y, X)) / 2
    # The line passes over the disk's front edge at t_e ((X - s t)^2 + Y^2 = 1), where the edge's
    # pressure gradient peaks (the closer, the larger the skew): Gauss on [0, t_e], whose points crowd at
    # both ends, and t = t_e + (u / (1 - u))^2 beyond.
    t_e = (X + math.sqrt(max(1 - Y * Y, 0.0))) / s if s > 0 else 0.0
    nodes = [(t_e * u, t_e * w) for u, w in zip(*line)] if t_e > 0 else []
    nodes += [(t_e + (u / (1 - u))**2, w * 2 * u / (1 - u)**3) for u, w in zip(*line)]
    h, acc = 1e-6, 0.0
    for t, dt in nodes:
        px, pz = X - s * t, c * t
        gx = (pressure(m, n, sine, px + h, Y, pz) - pressure(m, n, sine, px - h, Y, pz)) / (2 * h)
        gz = (pressure(m, n, sine, px, Y, pz + h) - pressure(m, n, sine, px, Y, max(pz - h, 0.0))) / (h + min(h, pz))
        acc += dt * (c * gx + s * gz)
    return value + s * acc


def gain_column(m, n, sine, chi, rows, nr, npsi, nt):
    """Lhat_(row),(m,n) = 2 alpha_row for the unit pressure mode (alpha = Lhat tau_P / (2V), V = 1)."""
    nus, wn = gauss(nr)
    line = gauss(nt)
    out = {row: 0.0 for row in rows}
    for nu, w in zip(nus, wn):
        rr = math.sqrt(1 - nu * nu)   # dA = r dr dpsi = nu dnu dpsi
        for k in range(npsi):
            psi = 2 * math.pi * (k + 0.5) / npsi
            lam = inflow(m, n, sine, chi, rr * math.cos(psi), rr * math.sin(psi), line)
            for (r, j) in rows:
                out[(r, j)] += w * nu * (2 * math.pi / npsi) * lam * mode(r, j)[0](nu) * trig(r, sine, psi)
    return {row: 2 * v / (2 * math.pi if row[0] == 0 else math.pi) for row, v in out.items()}


COS = [(0, 1), (0, 3), (1, 2), (1, 4), (2, 3), (3, 4)]
SIN = [(1, 2), (1, 4), (2, 3), (3, 4)]
COLUMNS = [((0, 1), False), ((0, 3), False), ((1, 2), False), ((2, 3), False), ((3, 4), False),
           ((1, 2), True), ((2, 3), True), ((3, 4), True)]


def pitt_peters_moments(deg, nr=16, npsi=24, nt=28):
    """The same stream-line inflow of the elliptic (0,1) mode projected with Pitt-Peters' moment weights:
    lambda_0 = (1/pi) int lambda dA, lambda_1c = (4/pi) int lambda r cos psi dA, per C_T / V
    (tau_P = (sqrt 3 / 2) C_T), against Peters & HaQuang's 1/2 and (15 pi / 64) tan(chi / 2)."""
    chi = math.radians(deg)
    nus, wn = gauss(nr)
    line = gauss(nt)
    l0 = l1c = 0.0
    for nu, w in zip(nus, wn):
        rr = math.sqrt(1 - nu * nu)
        for k in range(npsi):
            psi = 2 * math.pi * (k + 0.5) / npsi
            lam = inflow(0, 1, False, chi, rr * math.cos(psi), rr * math.sin(psi), line) * math.sqrt(3) / 2
            dA = w * nu * 2 * math.pi / npsi
            l0 += lam * dA / math.pi
            l1c += lam * rr * math.cos(psi) * dA * 4 / math.pi
    X = math.tan(chi / 2)
    print("chi = %d deg: moment lambda_0 = %.6f (Pitt-Peters 0.5), lambda_1c / X = %.6f (Pitt-Peters 15 pi/64 = %.6f,"
          " 3 pi/8 = %.6f)" % (deg, l0, l1c / X, 15 * math.pi / 64, 3 * math.pi / 8))


def main():
    if "--moments" in sys.argv:
        for deg in (30, 60, 80):
            pitt_peters_moments(deg)
        return 0
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "reference", "peters_he_skewed_gain.csv")
    lines = [
        "# title: Peters-He gain Lhat(chi) of the skewed wake by a second method (no closed form used)",
        "# kind: second method",
        "# source: the convective pressure of the modes Pbar_n^m(nu) Qbar_n^m(i eta) t_m(psi) integrated along the stream line",
        "# source: at skew chi from far upstream to the disk, projected on the pressure modes (doc/theory/peters-he-inflow.md,",
        "# source: section 5a); Gauss-Legendre in nu, midpoint in psi, Gauss on the line split at the front edge; generated by",
        "# source: tools/peters_he_skewed_gain.py. id: deg_c|s_r_j_m_n (row: inflow state (r, j); column: pressure (m, n));",
        "# source: tol_<id>: 4 x the change from (12, 16, 2 x 20) to (16, 24, 2 x 28) points (nu, psi, line), at least 2e-6.",
        "id,value,note",
    ]
    for deg in (30, 60, 80):
        chi = math.radians(deg)
        for (m, n), sine in COLUMNS:
            rows = SIN if sine else COS
            coarse = gain_column(m, n, sine, chi, rows, 12, 16, 20)
            fine = gain_column(m, n, sine, chi, rows, 16, 24, 28)
            for (r, j) in rows:
                key = "%d_%s_%d_%d_%d_%d" % (deg, "s" if sine else "c", r, j, m, n)
                tol = max(4 * abs(fine[(r, j)] - coarse[(r, j)]), 2e-6)
                lines.append("%s,%.9f,chi = %d deg" % (key, fine[(r, j)], deg))
                lines.append("tol_%s,%.3g,quadrature" % (key, tol))
            print(deg, (m, n), "sin" if sine else "cos", {k: round(v, 6) for k, v in fine.items()}, flush=True)
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", out)


if __name__ == "__main__":
    sys.exit(main())
