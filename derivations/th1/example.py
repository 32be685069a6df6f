"""Part I's numerical example (after eq. (17)): the printed a_i, Solution 1 and Solution 2.

Reproduced both ways: (1) solve the derived sextic with the printed (rounded) a_i and
back-substitute; (2) compute Solution 1's a_i forward with the first-order model (12)
and solve with those.  F is not printed; a3 = a6 = .059 = (cΔx/(1 + cΔz)) F fixes F = 1.
Every printed number is compared at its printed precision (half a unit of its last digit).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from eqaudit import Evidence
from eqaudit.derivations.th1 import elimination as p, roots
from eqaudit.models.planar import F, pa, pb, pc

FOCAL = 1.0
ASSUMPTIONS = ("first-order rigid model (12)", "F = 1 (not printed; a3 = a6 = .059 fix it)",
               "Δz = 1 fixes the scale of the translation")
PRINTED_A = (0.976, 0.058, 0.059, 0.027, 0.976, 0.059, 0.047, 0.047)
A_DECIMALS = 3
CORRECTED_A = (0.976, 0.058, 0.059, 0.026, 0.976, 0.059, 0.047, 0.047)  # Solution 1's a_i rounded to 3 decimals

# (name, printed value, decimals printed); angles in degrees; A is printed as 1/value
SOLUTION1 = (("Δx", 0.9, 1), ("Δy", 0.9, 1), ("Δz", 1, 0), ("θ", 1, 0), ("n1 = cos", 90, 0), ("n2 = cos", 90, 0),
             ("n3 = cos", 0, 0), ("a/A = cos", 60, 0), ("b/A = cos", 60, 0), ("c/A = cos", 45, 0), ("1/A", 10, 0))
SOLUTION2 = (("Δx", 0.707, 3), ("Δy", 0.707, 3), ("Δz", 1, 0), ("θ", 1.59, 2), ("n1 = cos", 58.4, 1),
             ("n2 = cos", 121.6, 1), ("n3 = cos", 47, 0), ("a/A = cos", 56.2, 1), ("b/A = cos", 56.2, 1),
             ("c/A = cos", 51.8, 1), ("1/A", 8.74, 2))


def solution1_motion(sign: int = -1) -> dict:
    """Solution 1 as printed: Δ = (.9, .9, 1), θ = 1° about n = (0, 0, 1), plane direction (cos 60°, cos 60°, cos 45°)
    with A = 1/10.  ``sign`` is the sign of φ relative to eq. (4): −1 is the convention of (17)."""
    th = np.radians(1.0)
    plane = 0.1 * np.array([np.cos(np.radians(60)), np.cos(np.radians(60)), np.cos(np.radians(45))])
    return {"phi": sign * th * np.array([0.0, 0.0, 1.0]), "delta": np.array([0.9, 0.9, 1.0]), "plane": plane,
            "F": FOCAL}


def quantities(sol: dict, sign: int = -1) -> dict[str, float]:
    """The printed quantities of a solution (Δz = 1 fixes the scale); φ reported with ``sign`` relative to (4)."""
    phi = sign * sol["phi"]
    th = float(np.linalg.norm(phi))
    plane = np.array([sol["a"], sol["b"], sol["cbar"]])
    A = float(np.linalg.norm(plane))
    out = {"Δx": sol["dx"], "Δy": sol["dy"], "Δz": 1.0, "θ": np.degrees(th)}
    out.update({f"n{i + 1} = cos": float(np.degrees(np.arccos(phi[i] / th))) for i in range(3)})
    out.update({f"{k}/A = cos": float(np.degrees(np.arccos(v / A))) for k, v in zip("abc", plane)})
    out["1/A"] = 1 / A
    return out


def matches(value: float, printed: float, decimals: int) -> bool:
    return abs(value - printed) <= 0.5 * 10.0 ** (-decimals) + 1e-12


@dataclass(frozen=True)
class Comparison:
    rows: tuple[tuple[str, float, float, int, bool], ...]  # (name, printed, reproduced, decimals, match)

    @property
    def mismatches(self) -> list[str]:
        return self.mismatches_except(())

    def mismatches_except(self, names) -> list[str]:
        """The mismatches, leaving out the quantities ``names`` (another finding's slips)."""
        return [f"{n}: printed {pr}, reproduced {v:.{d + 2}f}" for n, pr, v, d, ok in self.rows
                if not ok and n not in names]


def compare(printed, values: dict) -> Comparison:
    return Comparison(tuple((n, pr, values[n], d, matches(values[n], pr, d)) for n, pr, d in printed))


def solutions(a, focal: float = FOCAL) -> list[dict]:
    """The real solutions of (12) for pure parameters ``a``: real roots of the sextic, back-substituted."""
    return [roots.back_substitute(x, a, focal) for x in roots.real_roots(roots.sextic_roots(a, focal))]


def forward_pure_parameters(sign: int = -1) -> np.ndarray:
    """a1..a8 of Solution 1 by (12) (first-order model), with φ of sign ``sign`` relative to (4)."""
    return roots.pure_parameters(solution1_motion(sign))


def forward_pure_parameters_exact(sign: int = -1) -> np.ndarray:
    """a1..a8 of Solution 1 with the exact rotation (Rodrigues) instead of the first-order (12)."""
    m = solution1_motion(sign)
    th = float(np.linalg.norm(m["phi"]))
    f = sp.lambdify((*p.nvec, p.theta, p.dx, p.dy, p.dz, pa, pb, pc, F), p.pure_parameters_exact(), "numpy")
    return np.array(f(*(m["phi"] / th), th, *m["delta"], *m["plane"], m["F"]), dtype=float)


def _nearest(sols: list[dict], dx: float) -> dict:
    return min(sols, key=lambda s: abs(s["dx"] - dx))


@lru_cache(maxsize=None)
def reproduce() -> dict:
    """Both reproductions; every comparison under the sign convention of (17) (φ opposite to (4))."""
    printed_sols, corrected_sols = solutions(PRINTED_A), solutions(CORRECTED_A)
    fwd = forward_pure_parameters(-1)
    fwd_sols = solutions(fwd)
    return {
        "forward_a": fwd, "forward_a_eq4": forward_pure_parameters(+1),
        "corrected_roots": [s["dx"] for s in corrected_sols],
        "printed_roots": [s["dx"] for s in printed_sols], "forward_roots": [s["dx"] for s in fwd_sols],
        "from_printed": {1: compare(SOLUTION1, quantities(_nearest(printed_sols, 0.9))),
                         2: compare(SOLUTION2, quantities(_nearest(printed_sols, 0.707)))},
        "from_corrected": {1: compare(SOLUTION1, quantities(_nearest(corrected_sols, 0.9))),
                           2: compare(SOLUTION2, quantities(_nearest(corrected_sols, 0.707)))},
        "from_forward": {1: compare(SOLUTION1, quantities(_nearest(fwd_sols, 0.9))),
                         2: compare(SOLUTION2, quantities(_nearest(fwd_sols, 0.707)))},
        "from_forward_eq4": {1: compare(SOLUTION1, quantities(_nearest(fwd_sols, 0.9), +1)),
                             2: compare(SOLUTION2, quantities(_nearest(fwd_sols, 0.707), +1))},
    }


@lru_cache(maxsize=None)
def rounding_cloud(n: int = 400, seed: int = 17, centre: tuple = PRINTED_A) -> np.ndarray:
    """Real roots Δx'' of the sextic for a_i drawn uniformly within the rounding (±0.0005) of ``centre``.

    Returns an array of shape (n, 2): the two real roots of each draw, sorted (NaN if not two).
    """
    rng = np.random.default_rng(seed)
    out = np.full((n, 2), np.nan)
    half = 0.5 * 10.0 ** (-A_DECIMALS)
    for i in range(n):
        a = np.array(centre) + rng.uniform(-half, half, 8)
        r = roots.real_roots(roots.sextic_roots(a, FOCAL))
        if len(r) == 2:
            out[i] = r
    return out


def _table(c: Comparison) -> str:
    return "; ".join(f"{n} {v:.{d + 2}f} (printed {pr}{'' if ok else ', MISMATCH'})" for n, pr, v, d, ok in c.rows)


def pure_parameters_check() -> Evidence:
    """The printed a_i against Solution 1's a_i computed forward by (12), at 3 decimals, in both sign conventions."""
    r = reproduce()
    rows = {}
    for name, a in (("φ of (17) (opposite to (4))", r["forward_a"]), ("φ of (4)", r["forward_a_eq4"])):
        rows[name] = [(f"a{i + 1}", pr, float(v)) for i, (pr, v) in enumerate(zip(PRINTED_A, a))
                      if not matches(float(v), pr, A_DECIMALS)]
    best = min(rows, key=lambda k: len(rows[k]))
    exact = forward_pure_parameters_exact(-1)
    text = "; ".join(f"with {k}: " + (", ".join(f"{n} = {v:.4f} (printed {pr})" for n, pr, v in bad) or "all agree")
                     for k, bad in rows.items())
    cex = {"point": {"convention": best, "F": FOCAL},
           "model": ", ".join(f"{n} = {v:.5f}" for n, _, v in rows[best]),
           "published": ", ".join(f"{n} = {pr}" for n, pr, _ in rows[best])} if rows[best] else None
    return Evidence(holds=not rows[best], proved=False,
                    derived="a = (" + ", ".join(f"{v:.4f}" for v in r["forward_a"]) + r")\ \text{(convention of (17), } F = 1)",
                    details=(f"Solution 1 (Δ = (.9, .9, 1), θ = 1° about the z axis, plane (cos 60°, cos 60°, cos 45°)/10) "
                             f"pushed through (12) with F = 1 (F is not printed; a3 = a6 = .059 fix it). Mismatches at "
                             f"the printed 3 decimals {text}. Only the sign convention of (17) puts .058 in a2; "
                             f"a4 = {r['forward_a'][3]:.5f} rounds to .026, not .027. With the exact rotation instead "
                             f"of (12) the a_i change by at most {np.max(np.abs(exact - r['forward_a'])):.1e} "
                             f"(a4 = {exact[3]:.5f}): the misprint is not the first-order approximation."),
                    counterexample=cex, assumptions=ASSUMPTIONS)


def real_roots_with(coefficients_h, a=None, focal: float = FOCAL) -> list[float]:
    """Real roots of Σ d_k Δx''^k with the given d_k (expressions in h2, h3, h6, a10, a50, a1, a5) at pure
    parameters ``a`` (default: Solution 1's, computed forward)."""
    return roots.roots_with(coefficients_h)(forward_pure_parameters(-1) if a is None else a, focal)


def _spread(k: int) -> str:
    cloud = rounding_cloud(centre=CORRECTED_A)
    col = 1 if k == 1 else 0
    return f"[{np.nanmin(cloud[:, col]):.3f}, {np.nanmax(cloud[:, col]):.3f}]"


def table_check() -> Evidence:
    """The table (3 decimals) as the example's input, with a4 = .026 restored (the table's own slip is
    th1.example.pure_parameters' finding): does it give the printed Solutions 1 and 2?"""
    r = reproduce()
    fc = r["from_corrected"]
    own = {1: (), 2: ("θ",)}   # Solution 2's θ = 1.59° is th1.example.solution2's own slip (th1.example-solution2)
    bad = {k: fc[k].mismatches_except(own[k]) for k in (1, 2) if fc[k].mismatches_except(own[k])}
    details = (f"With a4 = .026 restored (printed .027, th1.example-a4) the table's a_i (F = 1) give the derived sextic "
               f"the real roots {', '.join(f'{x:.4f}' for x in r['corrected_roots'])} (Solution 1's unrounded a_i give "
               f"{', '.join(f'{x:.6f}' for x in r['forward_roots'])}). The solution nearest Solution 1: {_table(fc[1])}; "
               f"nearest Solution 2: {_table(fc[2])}. With the a_i anywhere within ±0.0005 of the table's values the "
               f"two roots move over {_spread(1)} and {_spread(2)}, so three decimals cannot determine the printed "
               f"solutions (Solution 2's θ = 1.59°, th1.example-solution2's slip, is not counted here). The table "
               f"exactly as printed (a4 = .027) gives the roots "
               f"{', '.join(f'{x:.4f}' for x in r['printed_roots'])}.")
    cex = {"point": {"a": "the table's, a4 = .026", "F": FOCAL},
           "note": "; ".join(f"Solution {k}: " + ", ".join(m) for k, m in bad.items())} if bad else None
    return Evidence(holds=not bad, proved=False,
                    derived=rf"\text{{real roots }}\Delta x'' = {', '.join(f'{x:.4f}' for x in r['corrected_roots'])}",
                    details=details, counterexample=cex, assumptions=ASSUMPTIONS)


def _solution_check(k: int, printed_coefficients=None) -> Evidence:
    """Solution k against the real solutions of (14) for the example's unrounded a_i (Solution 1 pushed forward
    with (17)'s sign of φ, which the printed table follows: th1.example.pure_parameters), the rotation reported
    as the model (4) gives it."""
    r = reproduce()
    ff, f17 = r["from_forward_eq4"][k], r["from_forward"][k]
    details = (f"From the example's unrounded a_i (Solution 1 computed forward by (12) with F = 1 and φ of (17)'s "
               f"sign, as the printed table has it: a2 = .058, a4 = .026) the derived sextic has the real roots "
               f"{', '.join(f'{x:.6f}' for x in r['forward_roots'])}, and Solution {k} is reproduced, with the "
               f"rotation of the model (4), as {_table(ff)}. With φ read by (17)'s opposite sign instead (the "
               f"example's own convention, th1.eq17-phi-sign): {_table(f17)}. Δz = 1 fixes the scale.")
    if printed_coefficients is not None:
        details += (" With the printed coefficients (15) (d4 as printed) the sextic at Solution 1's a_i has the real "
                    f"roots {', '.join(f'{x:.4f}' for x in real_roots_with(printed_coefficients))} instead: the "
                    "example was computed with the corrected d4, so the printed d4 is a typographical error.")
    if k == 2:
        details += (" Solution 2 is Solution 1 with the translation direction and the plane normal swapped "
                    "(Δ₂ ∝ (a, b, c)₁; see th1.sec3.two_real_roots).")
    cex = {"point": {"a": "Solution 1's, unrounded", "F": FOCAL}, "note": "; ".join(ff.mismatches)} \
        if ff.mismatches else None
    return Evidence(holds=not ff.mismatches, proved=False, derived=rf"\text{{{_table(ff)}}}", details=details,
                    counterexample=cex, assumptions=ASSUMPTIONS)


def solution1_check(printed_coefficients=None) -> Evidence:
    """Solution 1; with ``printed_coefficients`` (d0..d6 of (15) as printed) also the roots of the printed sextic."""
    return _solution_check(1, printed_coefficients)


def solution2_check() -> Evidence:
    """Solution 2 (the swapped solution)."""
    return _solution_check(2)
