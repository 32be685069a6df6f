"""Part I, Section III statements that are not single equations: the first-order form (12),
the undeterminable scale (13), and the combinations (16) left by eliminating φ.
"""
from __future__ import annotations

import random

import mpmath
import sympy as sp

from eqaudit import Evidence
from eqaudit.scene import rational, seed_of
from eqaudit.derivations.th1 import elimination as p
from eqaudit.models.planar import F, pa, pb, pc, rotation_generator

ANGLES_DEG = (1, 5, 10, 20, 45)


def _example_geometry() -> dict:
    """Solution 1's translation, plane and focal length (Part I example), with the axis (2, 3, 6)/7."""
    c = sp.sqrt(2) / 20
    return {p.dx: sp.Rational(9, 10), p.dy: sp.Rational(9, 10), p.dz: 1, pa: sp.Rational(1, 20), pb: sp.Rational(1, 20),
            pc: c, F: 1, p.nvec[0]: sp.Rational(2, 7), p.nvec[1]: sp.Rational(3, 7), p.nvec[2]: sp.Rational(6, 7)}


def first_order_errors(angles_deg=ANGLES_DEG) -> list[tuple[float, float]]:
    """(θ in degrees, max_i |a_i(exact rotation) − a_i(12)|) on the example's geometry with a generic axis."""
    geo = _example_geometry()
    on_axis = {f: p.theta * n for f, n in zip(p.phi, p.nvec)}
    diff = [(e - s.xreplace(on_axis)).xreplace(geo) for e, s in zip(p.pure_parameters_exact(), p.pure_parameters_rigid())]
    f = sp.lambdify(p.theta, diff, "mpmath")
    with mpmath.workdps(30):
        return [(deg, float(max(abs(v) for v in f(mpmath.radians(deg))))) for deg in angles_deg]


def first_order_bias(angles_deg=ANGLES_DEG) -> list[tuple[float, float]]:
    """(θ in degrees, |Δx'' recovered − Δx'' true|) when the sextic of the first-order model is solved with
    the exact rotation's pure parameters (example geometry, axis (2, 3, 6)/7, true Δx'' = 0.9)."""
    from eqaudit.derivations.th1 import roots
    geo = _example_geometry()
    f = sp.lambdify(p.theta, [e.xreplace(geo) for e in p.pure_parameters_exact()], "numpy")
    out = []
    for deg in angles_deg:
        a = [float(v) for v in f(float(sp.pi.evalf()) * deg / 180)]
        found = roots.real_roots(roots.sextic_roots(a, 1.0))
        out.append((deg, min(abs(x - 0.9) for x in found)))
    return out


def first_order_check() -> Evidence:
    """'(R+I) ... is the rotation matrix' and (12): exact only to first order in θ (orthogonal only at θ = 0)."""
    on_axis = {f: p.theta * n for f, n in zip(p.phi, p.nvec)}
    diffs = [e - s.xreplace(on_axis) for e, s in zip(p.pure_parameters_exact(), p.pure_parameters_rigid())]
    zero0 = all(sp.cancel(d.subs(p.theta, 0)) == 0 for d in diffs)
    zero1 = all(sp.cancel(sp.diff(d, p.theta).subs(p.theta, 0)) == 0 for d in diffs)
    second = sp.factor(sp.cancel(sp.diff(diffs[0], p.theta, 2).subs(p.theta, 0) / 2))  # the θ² term of a1
    Q = sp.eye(3) + rotation_generator(p.phi)
    det = sp.expand(Q.det())                                          # 1 + |φ|² = 1 + θ²
    errors = first_order_errors()
    table = ", ".join(f"θ = {deg}°: {err:.2e}" for deg, err in errors)
    first_order = zero0 and zero1
    deg, err = errors[2]
    return Evidence(holds=False, proved=first_order and second != 0,
                    derived=r"(I + R)^T (I + R) = I + R^T R,\ \det(I + R) = " + sp.latex(det)
                            + r",\ a_i^{\mathrm{exact}} - a_i^{(12)} = O(\theta^2)",
                    details=(f"I + R is orthogonal only for φ = 0: (I + R)ᵀ(I + R) − I = RᵀR ≠ 0 and det(I + R) = "
                             f"1 + φ1² + φ2² + φ3² = 1 + θ². (12) equals the exact pure parameters (Rodrigues rotation) at θ = 0 and in the "
                             f"first derivative (symbolic: {first_order}); the θ² term is non-zero (in a1 it is "
                             f"${sp.latex(second)}$). Largest error over a1..a8 on the example's geometry with axis "
                             f"(2, 3, 6)/7: {table} — it grows as θ². Solving the sextic (14) with the exact a_i, the "
                             f"root near the true Δx'' = 0.9 is off by "
                             + ", ".join(f"{e:.1e} at {d}°" for d, e in first_order_bias())
                             + ". Part I never says the rotation is small; Part II (Section II) does."),
                    counterexample={"point": {"θ": f"{deg}°", "axis": "(2, 3, 6)/7", "Δ": "(.9, .9, 1)",
                                              "plane": "(cos 60°, cos 60°, cos 45°)/10", "F": 1},
                                    "model": f"max |a_i(exact) − a_i(12)| = {err:.3e}", "published": "0 (I + R a rotation)"},
                    assumptions=("Δz != 0, 1 + cΔz > 0 (the patch stays in front of the camera)",))


def solutions_from_roots_check(printed_coefficients) -> Evidence:
    """'potentially 6 real roots which give us 6 solutions': each real root of (14), with the coefficients
    ``printed_coefficients`` (15) prints, back-substituted by (17), is a solution of (12), i.e. reproduces every
    pure parameter (measured on random admissible motions); the derived sextic's roots are measured too."""
    import numpy as np
    from eqaudit.derivations.th1 import roots

    def worst_over(solve) -> tuple[float, int, dict | None]:
        rng = np.random.default_rng(16)
        worst, count, first = 0.0, 0, None
        for _ in range(200):
            m = roots.draw_motion(rng)
            a = roots.pure_parameters(m)
            for x in solve(a, m["F"]):
                err = float(np.max(np.abs(roots.reproduced(x, a, m["F"]) - a)))
                if err >= 1e-8 and first is None:
                    first = {"motion": {k: np.round(v, 6).tolist() for k, v in m.items()}, "root": x,
                             "max |a_i(solution) - a_i|": f"{err:.3g}"}
                worst, count = max(worst, err), count + 1
        return worst, count, first

    printed, n_printed, first = worst_over(roots.roots_with(printed_coefficients))
    derived, n_derived, _ = worst_over(lambda a, focal: roots.real_roots(roots.sextic_roots(a, focal)))
    holds = printed < 1e-8 and derived < 1e-8
    return Evidence(holds, False, rf"\max_i |a_i(\text{{solution}}) - a_i| = {derived:.1e}",
                    f"200 random admissible motions. With (15)'s coefficients as printed (d4 included, th1.eq15.d4) "
                    f"the {n_printed} real roots of (14), back-substituted by (17), reproduce the eight a_i by (12) "
                    f"only to {printed:.1e}: they are not solutions. With the derived sextic (d4 corrected) its "
                    f"{n_derived} real roots do, to {derived:.1e} (rational in Δx'', one solution per root), so k real "
                    f"roots give k solutions (at most 6).",
                    {"point": first} if first else None,
                    assumptions=("first-order rigid model (12)", "1 + cΔz > 0, patch visible"))


def scale_check() -> Evidence:
    """Δz drops out of (12) once (13) is substituted, and the 8 equations in 8 unknowns are independent."""
    s = p.dz
    scaled = {pa: p.app / s, pb: p.bpp / s, pc: p.cbar / s, p.dx: p.dxpp * s, p.dy: p.dypp * s}
    free = all(not sp.cancel(e.xreplace(scaled)).has(s) for e in p.pure_parameters_rigid())
    unknowns = (*p.phi, p.dxpp, p.dypp, p.app, p.bpp, p.cbar)
    J = sp.Matrix(p.pure_parameters_scaled()).jacobian(sp.Matrix(unknowns))
    rng = random.Random(seed_of("th1.eq13"))
    point = {u: rational(rng, -0.5, 0.5) for u in unknowns}
    point[F] = rational(rng, 0.5, 2)
    det = sp.cancel(J.xreplace(point).det())
    holds = free and det != 0
    return Evidence(holds=holds, proved=holds, derived=r"a_i = a_i(\varphi, \Delta x'', \Delta y'', a'', b'', \bar{c})",
                    details=(f"With (13) substituted every a_i of (12) is free of Δz (rational-function arithmetic), "
                             f"so Δz is an undeterminable scale; the 8×8 Jacobian of (a1..a8) with respect to the "
                             f"8 unknowns has the exact value {det} at a rational point, so it is not identically "
                             f"zero: the 8 equations are independent and the solutions are generically isolated "
                             f"(not necessarily unique; see th1.sec3.two_real_roots).") if holds else
                    f"Δz free: {free}; Jacobian determinant at a rational point: {det}.")


def h_check() -> Evidence:
    """The φ-free eliminants of (12) involve the pure parameters only through h2, h3, h6, a10, a50."""
    el = p.elimination()
    names = ("phi3", "phi2", "phi1", "cbar_x", "cbar_y", "eliminant")
    try:
        rewritten = {n: p.to_h(el[n]) for n in names}
    except AssertionError as exc:
        return Evidence(False, False, "", f"A φ-free eliminant is not a function of (16)'s combinations: {exc}")
    tex = [f"{sp.latex(sp.factor(rewritten[n]))} = 0" for n in ("phi3", "phi2", "phi1")]
    forms = "; ".join(f"{n}: ${t}$" for n, t in zip(("φ3 removed", "φ2 removed", "φ1 removed"), tex))
    return Evidence(holds=True, proved=True, derived=r",\quad ".join(tex),
                    details="Eliminating φ3 (a2, a4 equations), φ2 (a3, a7), φ1 (a6, a8) by resultants leaves "
                            "equations in which a2, a4 occur only as a2 + a4, a3, a7 only as a3/F + a7F and a6, a8 "
                            "only as a6/F + a8F; with a1 = a10 + 1, a5 = a50 + 1 all further eliminants (through the "
                            f"sextic) are polynomials in h2, h3, h6, a10, a50 (a4, a7, a8 drop out exactly). {forms}.")


def decomposition_check() -> Evidence:
    """Eq. (2) vs (7): every affine map B x + Δ is S x + R x + Δ with S symmetric (3) and R of the form (4)."""
    S = (p.B + p.B.T) / 2
    R = (p.B - p.B.T) / 2
    phis = (R[2, 1], R[0, 2], R[1, 0])
    holds = S == S.T and sp.simplify(rotation_generator(phis) - R) == sp.zeros(3) and sp.simplify(S + R - p.B) == sp.zeros(3)
    return Evidence(holds, holds, r"S = \tfrac12 (B + B^T),\ R = \tfrac12 (B - B^T)",
                    "Every B splits uniquely into its symmetric part S (the form (3)) and its skew part R, which is of "
                    "the form (4) with φ1 = (b32 − b23)/2, φ2 = (b13 − b31)/2, φ3 = (b21 − b12)/2. (R + I is a rotation "
                    "only to first order; see th1.eq12.first_order.)")


def rotation_check(printed_R: sp.Matrix) -> Evidence:
    """(4)-(6) and the text after them: with φ = θ n (5), |n| = 1 (6), I + R is the rotation by θ about the axis n
    to first order (Rodrigues' formula, :func:`eqaudit.models.rigid.rodrigues`), and R n = 0 (n is the axis)."""
    from eqaudit.models.rigid import rodrigues
    n = sp.Matrix(p.nvec)
    exact = rodrigues(n, p.theta)
    first = sp.diff(exact, p.theta).subs(p.theta, 0) * p.theta           # the θ-linear part of the rotation
    on_axis = {f: p.theta * k for f, k in zip(p.phi, p.nvec)}          # (5)
    unit = {p.nvec[2] ** 2: 1 - p.nvec[0] ** 2 - p.nvec[1] ** 2}       # (6)
    R = printed_R.xreplace(on_axis)

    def zero(m) -> bool:
        return sp.simplify(sp.expand(m).subs(unit)) == sp.zeros(*m.shape)
    linear = zero(first - R)
    axis = zero(exact * n - n) and zero(R * n)
    angle = zero(sp.Matrix([exact.trace() - (1 + 2 * sp.cos(p.theta))]))
    holds = linear and axis and angle
    return Evidence(holds, holds, r"\mathrm{Rot}(n, \theta) = I + R + O(\theta^2),\ R n = 0",
                    f"With φ = θ n and n1² + n2² + n3² = 1, the θ-linear part of the rotation by θ about n (Rodrigues) "
                    f"is the printed R (4): {linear}; n is fixed by the rotation and R n = 0 (the axis): {axis}; "
                    f"trace = 1 + 2 cos θ (the angle is θ): {angle}. So φ of (5) is the rotation vector, and (4) fixes "
                    f"its sign: a positive φ3 turns the x axis towards the y axis.")


def not_unique_check() -> Evidence:
    """'It turns out it is not [unique]': the swapped solution gives the same pure parameters (12) and differs
    from the true one unless the translation t = (Δx'', Δy'', 1) is parallel to the plane normal (a'', b'', c̄)."""
    from eqaudit.derivations.th1 import roots
    same = roots.swap_identity()
    t = sp.Matrix([p.dxpp, p.dypp, 1])
    n = sp.Matrix([p.app, p.bpp, p.cbar])
    # Δx'' -> a''/c̄ keeps Δx'' for every solution only where a'' = c̄ Δx'' (and likewise for Δy''): t ∥ n
    differ = sp.factor(p.app / p.cbar - p.dxpp) != 0 and sp.factor(t.cross(n)[1]) != 0
    holds = same and differ
    return Evidence(holds, holds, r"(t, n, \varphi) \mapsto (n/\bar{c}, \bar{c}\, t, \varphi + n \times t)",
                    f"The swap (Δx'', Δy'', a'', b'', c̄, φ) -> (a''/c̄, b''/c̄, c̄Δx'', c̄Δy'', c̄, φ + n × t) leaves "
                    f"every pure parameter of (12) unchanged (symbolic: {same}); it moves Δx'' to a''/c̄, a different "
                    f"solution unless t = (Δx'', Δy'', 1) is parallel to n = (a'', b'', c̄), i.e. unless the motion "
                    f"is along the plane normal (see th1.sec3.two_real_roots).")
