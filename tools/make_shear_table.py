#!/usr/bin/env python3
"""Write the tau(gamma) table of the nonlinear shear law of Celi 1992 (Eqs. 54-55).

The material law (Hahn & Tsai 1973, in engineering shear strain gamma) is

    gamma = S1 tau + S2 tau^3,      S1 = 0.125e-5 1/psi,  S2 = 1.53e-14 1/psi^3.

For S1 > 0, S2 >= 0 the right-hand side is strictly increasing in tau, so each
gamma has exactly one real tau.  It is found by Cardano's formula written
without cancellation and polished by Newton's method (see
doc/theory/structure-shear-law.md).  The table is written as a card-format
include: comment lines start with '$', data lines are free-field cards

    SHEARTB, <strain>, <stress_psi>

one (gamma, tau) pair per line.  The header reports the maximum error of
linear interpolation in the table against the exact inverse.

Usage:
    python3 tools/make_shear_table.py                 # writes decks/shear_law_table.dat
    python3 tools/make_shear_table.py --s2 0 -o lin.dat   # the linear law
    python3 tools/make_shear_table.py --check         # exit 1 if the file is stale

Standard library only.
"""

import argparse
import math
import sys
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = REPO_ROOT / "decks" / "shear_law_table.dat"

DEFAULT_S1 = 0.125e-5  # 1/psi
DEFAULT_S2 = 1.53e-14  # 1/psi^3
DEFAULT_MAX_STRAIN = 0.02
DEFAULT_POINTS = 101
REQUIRED_MAX_RELATIVE_ERROR = 1.0e-3


def cbrt(x):
    """Real cube root."""
    return math.copysign(abs(x) ** (1.0 / 3.0), x)


def exact_stress(gamma, s1, s2):
    """The unique real root tau of s2 tau^3 + s1 tau - gamma = 0."""
    if gamma < 0.0:
        return -exact_stress(-gamma, s1, s2)
    if s2 == 0.0:
        return gamma / s1
    # Depressed cubic tau^3 + p tau + q = 0 with p = s1/s2 > 0, q = -gamma/s2.
    p = s1 / s2
    q = -gamma / s2
    disc = 0.25 * q * q + (p / 3.0) ** 3  # > 0: one real root
    a = cbrt(-0.5 * q + math.sqrt(disc))
    b = -p / (3.0 * a)  # a b = -p/3
    # tau = a + b = (a^3 + b^3)/(a^2 - a b + b^2) = -q/(a^2 + p/3 + b^2):
    # a sum of positive terms, no cancellation for small gamma.
    tau = -q / (a * a + p / 3.0 + b * b)
    for _ in range(3):  # Newton polish (f is increasing and convex for tau > 0)
        f = s1 * tau + s2 * tau ** 3 - gamma
        tau -= f / (s1 + 3.0 * s2 * tau * tau)
    return tau


def interpolate(strains, stresses, gamma):
    """Linear interpolation in the table (gamma inside the table range)."""
    lo, hi = 0, len(strains) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if strains[mid] <= gamma:
            lo = mid
        else:
            hi = mid
    slope = (stresses[hi] - stresses[lo]) / (strains[hi] - strains[lo])
    return stresses[lo] + slope * (gamma - strains[lo])


def segment_errors(g0, g1, t0, t1, s1, s2, samples=64):
    """Max absolute and relative interpolation error on one segment."""
    slope = (t1 - t0) / (g1 - g0)

    def abs_err(g):
        return abs(t0 + slope * (g - g0) - exact_stress(g, s1, s2))

    def rel_err(g):
        exact = exact_stress(g, s1, s2)
        return abs(t0 + slope * (g - g0) - exact) / abs(exact)

    grid = [g0 + (g1 - g0) * k / samples for k in range(1, samples)]
    max_abs = max(abs_err(g) for g in grid)
    if s2 > 0.0:
        # The exact curve is concave; |error| peaks where tau'(gamma) = slope,
        # i.e. 1/(s1 + 3 s2 tau^2) = slope.
        tau_star = math.sqrt(max(0.0, (1.0 / slope - s1) / (3.0 * s2)))
        g_star = s1 * tau_star + s2 * tau_star ** 3
        if g0 < g_star < g1:
            max_abs = max(max_abs, abs_err(g_star))
    # Relative error: best sample, then golden-section refinement around it.
    k_best = max(range(len(grid)), key=lambda k: rel_err(grid[k]))
    a = grid[k_best - 1] if k_best > 0 else g0 + 1e-6 * (g1 - g0)
    b = grid[k_best + 1] if k_best + 1 < len(grid) else g1
    phi = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(60):
        c = b - phi * (b - a)
        d = a + phi * (b - a)
        if rel_err(c) > rel_err(d):
            b = d
        else:
            a = c
    max_rel = max(rel_err(grid[k_best]), rel_err(0.5 * (a + b)))
    return max_abs, max_rel


def round_up(x, digits=3):
    """x rounded up to `digits` significant digits, as a string."""
    if x <= 0.0:
        return "0"
    exponent = math.floor(math.log10(x)) - digits + 1
    mantissa = math.ceil(x / 10.0 ** exponent)
    text = f"{mantissa * 10.0 ** exponent:.{digits - 1}e}"
    while float(text) < x:
        mantissa += 1
        text = f"{mantissa * 10.0 ** exponent:.{digits - 1}e}"
    return text


def make_table(s1, s2, max_strain, points):
    strains = [float(f"{i * max_strain / (points - 1):.12g}") for i in range(points)]
    stresses = [exact_stress(g, s1, s2) for g in strains]
    for g, t in zip(strains, stresses):
        residual = s1 * t + s2 * t ** 3 - g
        if abs(residual) > 1e-14 * max(g, 1e-300):
            raise RuntimeError(f"cubic inverse failed at gamma = {g}: residual {residual}")
    max_abs = 0.0
    max_rel = 0.0
    for i in range(points - 1):
        ea, er = segment_errors(strains[i], strains[i + 1], stresses[i], stresses[i + 1], s1, s2)
        max_abs = max(max_abs, ea)
        max_rel = max(max_rel, er)
    return strains, stresses, max_abs, max_rel


def render(s1, s2, max_strain, points, output_label):
    strains, stresses, max_abs, max_rel = make_table(s1, s2, max_strain, points)
    command = (f"python3 tools/make_shear_table.py --s1 {s1!r} --s2 {s2!r} "
               f"--max-strain {max_strain!r} --points {points}")
    if output_label is not None:
        command += f" --output {output_label}"
    lines = [
        "$ IMRA card include: nonlinear shear stress-strain law in table look-up form",
        "$ (Celi 1992, Eqs. 54-55; Hahn & Tsai 1973): gamma = S1 tau + S2 tau^3.",
        "$ Generated by tools/make_shear_table.py -- do not edit by hand.",
        f"$ command line: {command}",
        f"$ S1 = {s1!r} 1/psi",
        f"$ S2 = {s2!r} 1/psi^3",
        "$ strain: engineering shear strain gamma = 2 eps_xy (dimensionless),",
        f"$         uniform steps from 0 to {max_strain!r}",
        "$ stress: shear stress tau in psi, the unique real root of S2 tau^3 + S1 tau - gamma = 0",
        "$         (Cardano without cancellation, Newton-polished)",
        f"$ number of points: {points}",
        f"$ max absolute interpolation error: {round_up(max_abs)} psi",
        f"$ max relative interpolation error: {round_up(max_rel)}",
        "$ (linear interpolation vs the exact cubic inverse over the table range; bounds rounded up)",
        "$ Outside the table the law is extended oddly for gamma < 0 and extrapolated",
        "$ linearly with the last segment's slope past the last point.",
        "$ card: SHEARTB, <strain>, <stress_psi>",
    ]
    for g, t in zip(strains, stresses):
        lines.append(f"SHEARTB, {g!r}, {t!r}")
    return "\n".join(lines) + "\n", max_rel


def parse_cards(text):
    comments, data = [], []
    for line in text.splitlines():
        if line.startswith("$"):
            comments.append(line)
        elif line.strip():
            fields = [f.strip() for f in line.split(",")]
            data.append((fields[0], float(fields[1]), float(fields[2])))
    return comments, data


def same_table(expected, actual):
    ce, de = parse_cards(expected)
    ca, da = parse_cards(actual)
    if ce != ca or len(de) != len(da):
        return False
    for (ne, ge, te), (na, ga, ta) in zip(de, da):
        if ne != na or abs(ge - ga) > 1e-12 * max(abs(ge), 1e-300) or abs(te - ta) > 1e-12 * max(abs(te), 1e-300):
            return False
    return True


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--s1", type=float, default=DEFAULT_S1, help="linear compliance S1, 1/psi")
    parser.add_argument("--s2", type=float, default=DEFAULT_S2, help="cubic compliance S2, 1/psi^3 (0: linear law)")
    parser.add_argument("--max-strain", type=float, default=DEFAULT_MAX_STRAIN, help="last strain of the table")
    parser.add_argument("--points", type=int, default=DEFAULT_POINTS, help="number of table points, origin included")
    parser.add_argument("-o", "--output", default=None, help="output file (default decks/shear_law_table.dat)")
    parser.add_argument("--check", action="store_true", help="compare with the existing file instead of writing")
    args = parser.parse_args(argv)

    if not args.s1 > 0.0 or args.s2 < 0.0 or not args.max_strain > 0.0 or args.points < 2:
        parser.error("need S1 > 0, S2 >= 0, max strain > 0, points >= 2")

    output = Path(args.output) if args.output else DEFAULT_OUTPUT
    label = None if args.output is None else args.output
    text, max_rel = render(args.s1, args.s2, args.max_strain, args.points, label)
    if max_rel >= REQUIRED_MAX_RELATIVE_ERROR:
        print(f"make_shear_table: interpolation error {max_rel:.3e} >= {REQUIRED_MAX_RELATIVE_ERROR}: "
              "use more points", file=sys.stderr)
        return 2

    if args.check:
        if not output.exists():
            print(f"make_shear_table: {output} does not exist", file=sys.stderr)
            return 1
        if not same_table(text, output.read_text()):
            print(f"make_shear_table: {output} is stale; regenerate with tools/make_shear_table.py",
                  file=sys.stderr)
            return 1
        print(f"make_shear_table: {output} is current")
        return 0

    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text(text)
    print(f"make_shear_table: wrote {output} ({args.points} points, max relative error {max_rel:.3e})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
