#!/usr/bin/env python3
"""Compare two IMRA results files (<case>.json) number by number (doc/parallel.md).

usage: compare_results.py A.json B.json [--rtol R] [--atol A]

Every number must agree within atol + rtol * |a|, every string and flag exactly, except
what depends on where a solver started rather than on the answer: the iteration
histories ("history"), the solvers' termination messages ("message", "note"), and
whether an exponent row was taken by continuation from the previous sweep point
("continued"; a distributed sweep starts each block cold). Prints each difference and
exits 1 if there is one, 0 otherwise.
"""
import argparse
import json
import sys

SKIPPED = {"history", "message", "note", "continued"}


def walk(a, b, path, rtol, atol, out):
    if isinstance(a, dict):
        if not isinstance(b, dict) or set(a) != set(b):
            out.append(f"{path}: keys differ")
            return
        for k in a:
            if k not in SKIPPED:
                walk(a[k], b[k], f"{path}/{k}", rtol, atol, out)
    elif isinstance(a, list):
        if not isinstance(b, list) or len(a) != len(b):
            out.append(f"{path}: lengths differ")
            return
        for i, (u, v) in enumerate(zip(a, b)):
            walk(u, v, f"{path}[{i}]", rtol, atol, out)
    elif isinstance(a, (int, float)) and not isinstance(a, bool):
        if isinstance(b, bool) or not isinstance(b, (int, float)) or abs(a - b) > atol + rtol * abs(a):
            out.append(f"{path}: {a!r} vs {b!r}")
    elif a != b:
        out.append(f"{path}: {a!r} vs {b!r}")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--rtol", type=float, default=1e-6)
    p.add_argument("--atol", type=float, default=1e-9)
    o = p.parse_args()
    with open(o.a) as f:
        a = json.load(f)
    with open(o.b) as f:
        b = json.load(f)
    out = []
    walk(a, b, "", o.rtol, o.atol, out)
    for line in out:
        print(line)
    print(f"{o.a} vs {o.b}: {len(out)} difference(s) beyond rtol {o.rtol}, atol {o.atol}")
    return 1 if out else 0


if __name__ == "__main__":
    sys.exit(main())
