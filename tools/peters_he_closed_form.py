#!/usr/bin/env python3
"""Exact numbers of doc/theory/peters-he-inflow.md (sympy): the shapes (4) solve Legendre's equation
and are orthonormal (6); the hover Gram matrix (9) is the closed form (12) at X = 0; K_n^m = (2/pi) H_n^m
from Q_n^m(i eta) (7); the terms of the elliptic-loading mean inflow (16); the three-state ratios of 8.2.
Run: python3 tools/peters_he_closed_form.py  (prints each check; exits non-zero on a mismatch)."""
import sys

from sympy import (I, Integer, Rational, diff, factorial, factorial2, integrate, legendre, log, N, pi,
                   rf, simplify, sqrt, symbols, nsimplify)

r, x, eta = symbols("r x eta", positive=True)
failures = 0


def check(name, ok):
    global failures
    print(("ok   " if ok else "FAIL ") + name)
    failures += 0 if ok else 1


def df(k):
    return Integer(1) if k <= 0 else factorial2(k)


def H(m, n):
    return Rational(df(n + m - 1) * df(n - m - 1), df(n + m) * df(n - m))


def shape(m, n):
    """(4): c_0 r^m 2F1(b, a; c; r^2), terminating."""
    a, b, c = Rational(n + m + 2, 2), -Rational(n - m - 1, 2), m + 1
    c0 = sqrt((2 * n + 1) * H(m, n)) * df(n + m) / (df(2 * m) * df(n - m - 1))
    return c0 * r**m * sum(rf(a, l) * rf(b, l) / (rf(c, l) * factorial(l)) * r**(2 * l) for l in range(-b + 1))


def gamma(rr, j, m, n):
    """(12)."""
    if (rr + m) % 2 == 0:
        return (-1)**((n + j - 2 * rr) // 2) * 2 * sqrt((2 * n + 1) * (2 * j + 1)) / (
            sqrt(H(m, n) * H(rr, j)) * (n + j) * (n + j + 2) * ((n - j)**2 - 1))
    if abs(j - n) == 1:
        return (1 if rr > m else -1) * pi / (2 * sqrt(H(m, n) * H(rr, j)) * sqrt((2 * n + 1) * (2 * j + 1)))
    return Integer(0)


nu = sqrt(1 - r**2)
# (4) solves the associated Legendre equation in x = nu (y = nu phi).
ok = True
for m, n in [(0, 1), (0, 5), (1, 4), (2, 7), (3, 6)]:
    y = shape(m, n).subs(r, sqrt(1 - x**2)) * x
    ode = (1 - x**2) * diff(y, x, 2) - 2 * x * diff(y, x) + (n * (n + 1) - Rational(m * m) / (1 - x**2)) * y
    ok = ok and simplify(ode) == 0
check("(4) solves Legendre's associated equation", ok)

# (6) and (9)-(12) at X = 0, exactly.
ok6 = ok9 = True
for m in range(3):
    for n in range(m + 1, 8, 2):
        for j in range(m + 1, 8, 2):
            p = (shape(m, n) * shape(m, j)).expand()
            ok6 = ok6 and simplify(integrate(p * nu * r, (r, 0, 1)) - (1 if n == j else 0)) == 0
            ok9 = ok9 and simplify(integrate(p * (1 - r**2) * r, (r, 0, 1)) - gamma(m, j, m, n)) == 0
check("(6) orthonormal, m <= 2, n, j <= 7", ok6)
check("(9) Gram = (12) at X = 0, m <= 2, n, j <= 7", ok9)
print("     Gamma^00: 11 =", gamma(0, 1, 0, 1), " 13 =", gamma(0, 1, 0, 3), " 33 =", gamma(0, 3, 0, 3),
      " 15 =", gamma(0, 1, 0, 5), "; Gamma^11: 22 =", gamma(1, 2, 1, 2), " 24 =", nsimplify(gamma(1, 2, 1, 4)))

# (7): K = -Q_n^m(i0) / dQ_n^m(i eta)/d eta (0), Q of the branch decaying at infinity.
z = symbols("z")
worst = 0
for m in range(3):
    for n in range(m + 1, 8, 2):
        W = sum(Rational(2 * n - 4 * k - 1, (2 * k + 1) * (n - k)) * legendre(n - 2 * k - 1, z)
                for k in range((n - 1) // 2 + 1))
        Q = legendre(n, z) * log((z + 1) / (z - 1)) / 2 - W
        f = (diff(Q, z, m) * (z**2 - 1)**Rational(m, 2)).subs(z, I * eta)
        e = Rational(1, 10**12)
        K = -N(f.subs(eta, e), 40) / N((f.subs(eta, 2 * e) - f.subs(eta, e)) / e, 40)
        worst = max(worst, abs(complex(K) - float(2 / pi * H(m, n))))
check("(7) K_n^m = (2/pi) H_n^m from Q_n^m(i eta), m <= 2, n <= 7 (worst %.1e)" % worst, worst < 1e-9)

# (16): the mean inflow of the elliptic loading, term by term.
terms, total, ident = [], Integer(0), True
for n in range(1, 24, 2):
    c = integrate(legendre(n, x), (x, 0, 1))
    d = integrate(legendre(n, x) * x**2, (x, 0, 1))
    ident = ident and c == (-1)**((n - 1) // 2) * df(n) / (n * (n + 1) * df(n - 1)) and d == -2 * c / ((n + 3) * (n - 2))
    t = Rational(3, 2) * (2 * n + 1) * c * d
    total += t
    terms.append((n, t, total))
check("int P_n = (-1)^((n-1)/2) n!!/(n(n+1)(n-1)!!), int x^2 P_n = -2 int P_n/((n+3)(n-2)), odd n <= 23", ident)
for n, t, s in terms:
    print("     n = %2d  t_n = %-28s partial = %-40s %.9f" % (n, t, s, float(s)))
check("partial sums 9/16, 65/128, 1029/2048", [s for _, _, s in terms[:3]] == [Rational(9, 16), Rational(65, 128),
                                                                             Rational(1029, 2048)])

# 8.2: the three states in Pitt-Peters' variables. hover: (0,1) 9/8, (1,2) 75/64; the coupling 8/5.
T0, T1 = sqrt(3), sqrt(Rational(15, 2))
L00 = T0 * gamma(0, 1, 0, 1) * Rational(1, 4) * T0         # times 1/V
L11 = T1 * gamma(1, 2, 1, 2) * Rational(1, 2) * T1
L10 = T1 * 2 * gamma(1, 2, 0, 1) * Rational(1, 4) * T0     # times X / V
L01 = T0 * gamma(0, 1, 1, 2) * Rational(1, 2) * T1
check("(0,1): %s = 9/8 of 1/2" % simplify(L00), simplify(L00 / Rational(1, 2)) == Rational(9, 8))
check("(1,2): %s = 75/64 of 2" % simplify(L11), simplify(L11 / 2) == Rational(75, 64))
check("couplings %s, %s = +-8/5 of 15 pi/64" % (simplify(L10), simplify(L01)),
      simplify(L10 / (15 * pi / 64)) == Rational(8, 5) and simplify(L01 / (15 * pi / 64)) == -Rational(8, 5))
sys.exit(1 if failures else 0)
