"""Real roots of sextics (the polynomial of Part I, eq. (14)): eqaudit's C kernel eq_real_roots
(derivative cascade, safeguarded Halley steps, compensated Horner where a sign or a root needs
it; one call from Python per polynomial, and the batch entry point eq_real_roots_batch) and
the generated NumPy real_roots (batched companion eigenvalues) against numpy.roots (one call
per polynomial) and mpmath.polyroots (the reference, 50 digits).

    python bench/sextic_roots.py [-n 2000]

Sextics with 0, 2, 4 or 6 real roots in [-3, 3] (the others complex pairs), and sextics with
two real roots δ apart (δ = 1e-2 .. 1e-6, a near-double root).  The truth is the real
roots of the float64 coefficients taken as exact (mpmath.polyroots at 50 digits; a root is
real when its imaginary part is below 1e-40).  Per polynomial: every true real root must be
matched by a returned root to 1e-8 relative (else it is lost), a returned root matching no
true one is spurious; errors are relative, |x - x*| / max(1, |x*|).
Writes bench/results/sextic_roots.json.
"""
from __future__ import annotations

import argparse

import mpmath
import numpy as np

from common import c_ns, distribution, per_item_ns, table, write
from eqaudit.codegen.bindings import library, numpy_solvers

DELTAS = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6]
MATCH = 1e-8


def sextics(count: int, seed: int = 14, delta: float | None = None) -> np.ndarray:
    """(count, 7) coefficients, coef[i] of x^i, with unit leading coefficient times a random scale."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(count):
        nreal = 2 if delta is not None else 2 * (i % 4)
        r = list(rng.uniform(-3, 3, nreal))
        if delta is not None:
            r[1] = r[0] + delta
        roots = np.array(r + [complex(a, b) for a, b in rng.uniform(-3, 3, ((6 - nreal) // 2, 2))
                              for _ in (0,)], dtype=complex)
        roots = np.r_[roots, np.conj(roots[nreal:])]
        out.append(np.real(np.polynomial.polynomial.polyfromroots(roots)) * rng.uniform(0.1, 10))
    return np.array(out)


def truth(coef: np.ndarray) -> list[np.ndarray]:
    res = []
    with mpmath.workdps(50):
        for c in coef:
            z = mpmath.polyroots([mpmath.mpf(float(v)) for v in c[::-1]], maxsteps=200, extraprec=200)
            res.append(np.sort([float(mpmath.re(v)) for v in z if abs(mpmath.im(v)) < mpmath.mpf(10) ** -40]))
    return res


def compare(found: list[np.ndarray], true: list[np.ndarray]) -> dict:
    err, lost, spurious = [], 0, 0
    for f, t in zip(found, true):
        f = np.asarray(f, dtype=float)
        f = f[np.isfinite(f)]
        for x in t:
            e = np.abs(f - x).min() / max(1.0, abs(x)) if len(f) else np.inf
            if e > MATCH:
                lost += 1
            else:
                err.append(e)
        for x in f:
            if not len(t) or np.abs(t - x).min() / max(1.0, abs(x)) > MATCH:
                spurious += 1
    return {**distribution(np.array(err) if err else np.array([np.nan])), "lost": lost, "spurious": spurious}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    lib, npm = library(), numpy_solvers()
    sets = {"random": sextics(a.n)} | {f"δ={d:.0e}": sextics(max(a.n // 10, 100), seed=15, delta=d) for d in DELTAS}
    truths = {k: truth(v) for k, v in sets.items()}
    fns = {"eqaudit C eq_real_roots_batch": lambda c: list(lib.real_roots(c)[0]),
           "eqaudit C eq_real_roots (single call)": lambda c: [lib.real_roots(r)[0] for r in c],
           "eqaudit NumPy real_roots (batch)": lambda c: list(npm.real_roots(c)[0]),
           "numpy.roots (per call)": lambda c: [np.real(z[np.abs(z.imag) <= 1e-7 * (1 + np.abs(z))])
                                                for z in (np.roots(r[::-1]) for r in c)]}
    coef = sets["random"]
    rows = []
    for name, f in fns.items():
        r = {"solver": name, "ns": per_item_ns(lambda: f(coef), len(coef), a.repeat)}
        for k, c in sets.items():
            s = compare(f(c), truths[k])
            if k == "random":
                r.update(s)
            else:
                r[f"{k} max"], r[f"{k} lost"] = s["max"], s["lost"]
        rows.append(r)
    in_c = c_ns("roots", coef, 6, repeat=a.repeat)
    if in_c is not None:
        rows.append({"solver": "eqaudit C eq_real_roots (timed in C, no Python)", "ns": in_c})
    few = coef[:50]
    rows.append({"solver": "mpmath.polyroots (50 digits, reference)",
                 "ns": per_item_ns(lambda: truth(few), len(few), 1)})
    ref = next(r["ns"] for r in rows if r["solver"].startswith("numpy.roots"))
    for r in rows:
        r["x_numpy_roots"] = ref / r["ns"]
    cols = [("solver", "solver", ""), ("x_numpy_roots", "× numpy.roots", ".1f"), ("ns", "ns/poly", ".0f"),
            ("median", "rel err median", ".1e"), ("max", "rel err max", ".1e"), ("lost", "lost", ""),
            ("spurious", "spurious", "")]
    cols += [(f"δ={d:.0e} {q}", f"δ={d:.0e} {q}", ".1e" if q == "max" else "") for d in DELTAS for q in ("max", "lost")]
    print(table(rows, cols, title=f"real roots of sextics, {a.n} random + near-double-root sets (× > 1: faster than numpy.roots)"))
    print("written to", write("sextic_roots", {"n": a.n, "rows": rows}))


if __name__ == "__main__":
    main()
