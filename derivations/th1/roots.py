"""How many real roots the sextic (14) has, and which solutions they give (Part I, Section III).

Numerically: the derived sextic of :func:`eqaudit.derivations.th1.elimination.sextic` is solved for random admissible
instances of the first-order rigid model; each real root is back-substituted with
:func:`eqaudit.derivations.th1.elimination.back_substitution_chain` and tested for physical validity.

Structurally: the system (12) is ``k A = I + R + t nᵀ`` with ``A`` the matrix of pure
parameters, ``k = 1 + c̄``, ``R`` skew, ``t = (Δx'', Δy'', 1)``, ``n = (a'', b'', c̄)``.
Swapping ``t`` and ``n`` (and adding ``n × t`` to φ) leaves ``t nᵀ − skew`` and therefore
every pure parameter unchanged (:func:`swap_identity`): the second real root is always
``Δx'' = a''/c̄`` of the first solution.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from eqaudit import Evidence
from eqaudit.derivations.th1 import elimination as p
from eqaudit.models.planar import F, pa, pb, pc

WINDOW = 0.5       # image window |X|, |Y| <= WINDOW * F in which the patch is seen
MAX_ROTATION = 0.5  # |φ| (rad) up to which a first-order rotation is taken as a small motion
UNKNOWNS = (p.cbar, p.dypp, p.app, p.bpp, p.phi[2], p.phi[1], p.phi[0])


@lru_cache(maxsize=None)
def _coefficients():
    _, d = p.sextic()
    return sp.lambdify((*p.A, F), d[::-1], "numpy")


@lru_cache(maxsize=None)
def _chain():
    chain = p.back_substitution_chain()
    return [(u, sp.lambdify((p.dxpp, *UNKNOWNS[:i], *p.A, F), chain[u], "numpy")) for i, u in enumerate(UNKNOWNS)]


@lru_cache(maxsize=None)
def _forward():
    return sp.lambdify((*p.phi, p.dx, p.dy, p.dz, pa, pb, pc, F), p.pure_parameters_rigid(), "numpy")


def pure_parameters(motion: dict) -> np.ndarray:
    """a1..a8 of (12) (first-order rigid model) for a motion dict with keys phi, delta, plane, F."""
    return np.array(_forward()(*motion["phi"], *motion["delta"], *motion["plane"], motion["F"]), dtype=float)


H_SYMBOLS = (p.h2, p.h3, p.h6, p.a10, p.a50, p.a1, p.a5)


def h_values(a, focal) -> tuple:
    """(h2, h3, h6, a10, a50, a1, a5), the quantities (15)'s coefficients are written in, at pure parameters ``a``."""
    return (a[1] + a[3], a[2] / focal + a[6] * focal, a[5] / focal + a[7] * focal, a[0] - 1, a[4] - 1, a[0], a[4])


def roots_with(coefficients_h):
    """(a, focal) -> the real roots of Σ d_k Δx''^k with the given d_k (expressions in :data:`H_SYMBOLS`, e.g. (15)
    as printed) at pure parameters a."""
    f = sp.lambdify(H_SYMBOLS, list(coefficients_h), "math")
    return lambda a, focal: real_roots(np.roots(np.array(f(*h_values(a, focal)), dtype=float)[::-1]))


def printed_root_counts(coefficients_h, n: int = 500, seed: int = 14) -> tuple[dict, dict | None]:
    """Real roots per instance of Σ d_k Δx''^k (:func:`roots_with`) on the first ``n`` instances
    :func:`root_statistics` draws, and the first with another count than two."""
    solve = roots_with(coefficients_h)
    rng = np.random.default_rng(seed)
    counts, exception = {}, None
    for _ in range(n):
        m = draw_motion(rng)
        roots = solve(pure_parameters(m), m["F"])
        counts[len(roots)] = counts.get(len(roots), 0) + 1
        if len(roots) != 2 and exception is None:
            exception = {"motion": {k: np.round(v, 6).tolist() for k, v in m.items()}, "real_roots": roots}
    return dict(sorted(counts.items())), exception


def sextic_roots(a, focal) -> np.ndarray:
    """All six complex roots of the derived sextic (14) at pure parameters ``a`` and focal length ``focal``."""
    return np.roots(np.array(_coefficients()(*a, focal), dtype=float))


def real_roots(roots: np.ndarray, tol: float = 1e-7) -> list[float]:
    return sorted(float(r.real) for r in roots if abs(r.imag) <= tol * max(1.0, abs(r)))


def back_substitute(x: float, a, focal) -> dict:
    """The solution (Δx'', Δy'', a'', b'', c̄, φ) of (12) that the root Δx'' = x gives (chain of (17))."""
    vals = []
    for _, f in _chain():
        vals.append(float(f(x, *vals, *a, focal)))
    sol = dict(zip(UNKNOWNS, vals))
    return {"dx": x, "dy": sol[p.dypp], "cbar": sol[p.cbar], "a": sol[p.app], "b": sol[p.bpp],
            "phi": np.array([sol[p.phi[0]], sol[p.phi[1]], sol[p.phi[2]]])}


def reproduced(x: float, a, focal) -> np.ndarray:
    """The pure parameters (12) of the solution the root Δx'' = x gives (:func:`back_substitute`, Δz = 1)."""
    sol = back_substitute(x, a, focal)
    return pure_parameters({"phi": sol["phi"], "delta": np.array([sol["dx"], sol["dy"], 1.0]),
                            "plane": np.array([sol["a"], sol["b"], sol["cbar"]]), "F": focal})


def rejection(sol: dict, focal: float) -> str:
    """Why a solution is not a physical motion ("" when it is one): not finite; the patch would be behind the
    camera at t2 (1 + c̄ <= 0); the plane crosses the line of sight inside the image window |X|, |Y| <= WINDOW·F
    (so z > 0 there for neither sign of the scale Δz); the rotation is not small (|φ| > MAX_ROTATION)."""
    vals = [sol["dx"], sol["dy"], sol["cbar"], sol["a"], sol["b"], *sol["phi"]]
    if not all(np.isfinite(vals)) or max(abs(v) for v in vals) > 1e6:
        return "not finite"
    if 1 + sol["cbar"] <= 0:
        return "behind the camera at t2"
    if abs(sol["cbar"]) <= WINDOW * (abs(sol["a"]) + abs(sol["b"])):
        return "plane crosses the view"
    if np.linalg.norm(sol["phi"]) > MAX_ROTATION:
        return "large rotation"
    return ""


def eigen_roots(a, focal) -> list[float]:
    """The two Δx'' values predicted without the sextic: k = 1/μ for the middle eigenvalue μ of sym(A),
    S = k sym(A) − I = p pᵀ − q qᵀ (its positive and negative eigen-parts), t, n = p ± q; Δx'' = t1/t3, n1/n3."""
    A = np.array([[a[0], a[1], a[2] / focal], [a[3], a[4], a[5] / focal], [a[6] * focal, a[7] * focal, 1.0]])
    mu = np.linalg.eigvalsh((A + A.T) / 2)
    S = (A + A.T) / 2 / mu[1] - np.eye(3)
    lam, vec = np.linalg.eigh(S)
    pp, qq = np.sqrt(lam[2]) * vec[:, 2], np.sqrt(-lam[0]) * vec[:, 0]
    t, n = pp + qq, pp - qq
    return sorted([t[0] / t[2], n[0] / n[2]])


def draw_motion(rng: np.random.Generator) -> dict:
    """A random admissible first-order rigid motion: |φ_i| <= 0.2, the patch visible and in front at t1, t2."""
    while True:
        m = {"phi": rng.uniform(-0.2, 0.2, 3), "delta": np.array([*rng.uniform(-1, 1, 2),
                                                                  rng.uniform(0.2, 1) * rng.choice((-1, 1))]),
             "plane": np.array([*rng.uniform(-0.5, 0.5, 2), rng.uniform(0.4, 1.5)]), "F": rng.uniform(0.5, 2)}
        a, b, c = m["plane"]
        if 1 + c * m["delta"][2] > 0.2 and c > WINDOW * (abs(a) + abs(b)):
            return m


@dataclass(frozen=True)
class RootStatistics:
    instances: int
    real_roots: dict[int, int]        # number of real roots -> number of instances
    valid_solutions: dict[int, int]   # number of physically valid solutions -> instances
    true_found: int                   # instances where a real root reproduces the true motion
    swap_found: int                   # instances whose other real root is the swapped solution a''/c̄
    eigen_found: int                  # instances whose real roots are the two of :func:`eigen_roots`
    rejected: dict[str, int]          # why the solutions that are not physical motions fail (see rejection)
    first_exception: dict | None      # an instance with a number of real roots other than two


@lru_cache(maxsize=None)
def root_statistics(n: int = 2000, seed: int = 14) -> RootStatistics:
    """Distribution of real roots / valid solutions over ``n`` random admissible instances."""
    rng = np.random.default_rng(seed)
    real, valid, rejected, true_found, swap_found, eigen_found, exception = {}, {}, {}, 0, 0, 0, None
    for _ in range(n):
        m = draw_motion(rng)
        a = pure_parameters(m)
        roots = real_roots(sextic_roots(a, m["F"]))
        real[len(roots)] = real.get(len(roots), 0) + 1
        sols = [back_substitute(x, a, m["F"]) for x in roots]
        reasons = [rejection(s, m["F"]) for s in sols]
        nv = reasons.count("")
        valid[nv] = valid.get(nv, 0) + 1
        for why in filter(None, reasons):
            rejected[why] = rejected.get(why, 0) + 1
        eigen_found += int(len(roots) == 2 and np.allclose(eigen_roots(a, m["F"]), roots, rtol=1e-6, atol=1e-9))
        d, pl = m["delta"], m["plane"]
        x_true, x_swap = d[0] / d[2], pl[0] / pl[2]
        true_found += int(any(abs(x - x_true) < 1e-6 * max(1, abs(x_true)) for x in roots))
        swap_found += int(any(abs(x - x_swap) < 1e-6 * max(1, abs(x_swap)) for x in roots))
        if len(roots) != 2 and exception is None:
            exception = {"motion": {k: np.round(v, 6).tolist() for k, v in m.items()}, "real_roots": roots}
    return RootStatistics(n, dict(sorted(real.items())), dict(sorted(valid.items())), true_found, swap_found,
                          eigen_found, dict(sorted(rejected.items())), exception)


@lru_cache(maxsize=None)
def arbitrary_counts(n: int = 1000, seed: int = 15) -> dict[int, int]:
    """Number of real roots of the sextic for arbitrary pure parameters a = e + N(0, 0.5²) (not from a motion)."""
    rng = np.random.default_rng(seed)
    out = {}
    for _ in range(n):
        a = np.array([1, 0, 0, 0, 1, 0, 0, 0]) + rng.normal(0, 0.5, 8)
        k = len(real_roots(sextic_roots(a, rng.uniform(0.5, 2))))
        out[k] = out.get(k, 0) + 1
    return dict(sorted(out.items()))


def swap_identity() -> bool:
    """Symbolic check that the swapped solution gives the same pure parameters (12).

    (Δx'', Δy'', a'', b'', c̄, φ) -> (a''/c̄, b''/c̄, c̄Δx'', c̄Δy'', c̄, φ + n × t),
    t = (Δx'', Δy'', 1), n = (a'', b'', c̄).
    """
    t = sp.Matrix([p.dxpp, p.dypp, 1])
    nn = sp.Matrix([p.app, p.bpp, p.cbar])
    phi2 = sp.Matrix(p.phi) + nn.cross(t)
    swap = {p.dxpp: p.app / p.cbar, p.dypp: p.bpp / p.cbar, p.app: p.cbar * p.dxpp, p.bpp: p.cbar * p.dypp,
            **{f: v for f, v in zip(p.phi, phi2)}}
    return all(sp.cancel(e.xreplace(swap) - e) == 0 for e in p.pure_parameters_scaled())


STRUCTURE = ("Why: (12) says k A = I + R + t nᵀ (A the matrix of pure parameters, k = 1 + c̄, R skew), so "
             "k A_sym − I = sym(t nᵀ) must have rank 2 with one positive and one negative eigenvalue; that fixes "
             "k = 1/μ for the middle eigenvalue μ of A_sym, and sym(t nᵀ) = S then has exactly the two "
             "factorisations (t, n) and (n, t) up to scale.")


def _distribution() -> str:
    s = root_statistics()
    return (f"{s.instances} random admissible instances (|φ_i| <= 0.2, Δ in [-1, 1]² × ±[0.2, 1], patch visible in "
            f"|X|, |Y| <= {WINDOW} F): number of real roots {s.real_roots}; physically valid solutions "
            f"(1 + c̄ > 0, plane visible in the window, |φ| <= {MAX_ROTATION}) {s.valid_solutions}, the others "
            f"rejected as {s.rejected}; the true motion is a real root in {s.true_found}/{s.instances}; the other "
            f"real root is the swapped solution Δx'' = a''/c̄ in {s.swap_found}/{s.instances}; both real roots equal "
            f"the eigenvalue construction below (no sextic) in {s.eigen_found}/{s.instances}")


def two_real_roots_check(printed_coefficients) -> Evidence:
    """'For all the numerical examples we have tried, only two real roots are found for Eq. (14).', (14) with the
    coefficients ``printed_coefficients`` (15) prints (a symbol defined earlier means what its definition prints);
    the derived sextic's count is given too."""
    s = root_statistics()
    swap = swap_identity()
    printed, first = printed_root_counts(printed_coefficients)
    derived = s.real_roots == {2: s.instances} and swap and s.eigen_found == s.instances
    holds = printed == {2: sum(printed.values())} and derived
    return Evidence(holds=holds, proved=False, derived=rf"\text{{real roots per instance: {s.real_roots}}}",
                    details=(f"Eq. (14) with (15)'s coefficients as printed (d4 included, th1.eq15.d4) has "
                             f"{printed} real roots per instance on the first {sum(printed.values())} of the random "
                             f"instances below. The derived sextic (d4 corrected, as the example was computed: "
                             f"th1.example.solution1): {_distribution()}. The swap (Δx'', Δy'', a'', b'', c̄, φ) -> "
                             f"(a''/c̄, b''/c̄, c̄Δx'', c̄Δy'', c̄, φ + n × t) leaves every pure parameter of (12) "
                             f"unchanged (symbolic: {swap}). {STRUCTURE}"),
                    counterexample={"point": first} if printed != {2: sum(printed.values())} else s.first_exception)


def at_most_two_check() -> Evidence:
    """'Aside from a scaling factor ... the number of real solutions never exceeds two' (abstract, Section V 2))."""
    s = root_statistics()
    arbitrary = arbitrary_counts()
    most = max(max(s.real_roots), max(arbitrary))
    return Evidence(holds=most <= 2, proved=False, derived=rf"\text{{at most {most} real solutions per instance}}",
                    details=(f"Each real root of the sextic gives one real solution of (12) (the back-substitution "
                             f"(17) is rational in Δx''), so real solutions = real roots. {_distribution()}. For "
                             f"{sum(arbitrary.values())} arbitrary pure parameters (a = e + N(0, 0.5²), not from a "
                             f"motion) the number of real roots is {arbitrary}. "
                             f"{STRUCTURE} The statement holds for the first-order model (12); the numbers are "
                             f"measured, the structural argument is not machine-checked."),
                    counterexample=s.first_exception)
