"""Part I (Tsai & Huang): pure parameters, the sextic in Δx'', back-substitution, pure translation.

Everything is derived from :mod:`eqaudit.models.planar` (plane, central projection, motion
``x' = M x + Δ``); the printed formulas of Part I are only compared with the results
in ``claims/th1``.  Heavy eliminations are cached.

The elimination (eqs. (12)-(17)): with the unknowns of (13) the eight equations (12)
are linear in φ1, φ2, φ3; three resultants remove them and leave the combinations
h2, h3, h6 of (16).  Two more (linear) resultants remove a'' and b'', one removes c̄, and
the last one (in Δy'') leaves one polynomial in Δx''.  Nothing is assumed about its form.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from eqaudit import algebra, symbols
from eqaudit.models.rigid import rodrigues
from eqaudit.models import planar as model
from eqaudit.models.planar import F

A = symbols("a_1 a_2 a_3 a_4 a_5 a_6 a_7 a_8")
a1, a2, a3, a4, a5, a6, a7, a8 = A
B = sp.Matrix(3, 3, symbols("b_{11} b_{12} b_{13} b_{21} b_{22} b_{23} b_{31} b_{32} b_{33}"))
dx, dy, dz = symbols(r"\Delta{x} \Delta{y} \Delta{z}")
phi = symbols(r"\varphi_1 \varphi_2 \varphi_3")
theta = symbols(r"\theta")[0]
nvec = symbols("n_1 n_2 n_3")
# the unknowns of (13)
app, bpp, cbar, dxpp, dypp = symbols(r"a'' b'' \bar{c} \Delta{x}'' \Delta{y}''")
# the abbreviations of (16)
h2, h3, h6, a10, a50 = symbols("h_2 h_3 h_6 a_{10} a_{50}")
H_DEFINITIONS = {h2: a2 + a4, h3: a3 / F + a7 * F, h6: a6 / F + a8 * F, a10: a1 - 1, a50: a5 - 1}


@lru_cache(maxsize=None)
def pure_parameters_general() -> tuple[sp.Expr, ...]:
    """a1..a8 of eqs. (10), (11) for the general affine motion ``x' = B x + Δ`` (B = S + R, eq. (7)),
    in b_ij, Δx, Δy, Δz, the plane (a, b, c) and F, read off the model."""
    return tuple(model.pure_parameters(B, sp.Matrix([dx, dy, dz])))


@lru_cache(maxsize=None)
def pure_parameters_rigid() -> tuple[sp.Expr, ...]:
    """a1..a8 for the rigid motion with the rotation to first order, ``B = I + R`` (what (12) must be)."""
    return tuple(model.pure_parameters(model.small_rotation(phi), sp.Matrix([dx, dy, dz])))


@lru_cache(maxsize=None)
def pure_parameters_exact() -> tuple[sp.Expr, ...]:
    """a1..a8 for the exact rotation by θ about the unit axis (n1, n2, n3) (Rodrigues; Part II eq. (5))."""
    return tuple(model.pure_parameters(rodrigues(sp.Matrix(nvec), theta), sp.Matrix([dx, dy, dz])))


@lru_cache(maxsize=None)
def pure_parameters_scaled() -> tuple[sp.Expr, ...]:
    """(12) in the unknowns of (13): the plane ``(a'', b'', c̄)/Δz`` and ``Δ = Δz (Δx'', Δy'', 1)``.

    Δz cancels (it is the undeterminable scale of (13)); raises if it does not.
    """
    s = sp.Symbol("s", nonzero=True)
    out = model.pure_parameters(model.small_rotation(phi), sp.Matrix([dxpp * s, dypp * s, s]),
                                sp.Matrix([app, bpp, cbar]) / s)
    out = tuple(sp.cancel(e) for e in out)
    if any(e.has(s) for e in out):
        raise AssertionError("the scale Δz does not cancel from (12)")
    return out


def _equations() -> list[sp.Expr]:
    """Numerators of ``a_i - (12)_i`` in the unknowns of (13): eight polynomials."""
    return [sp.expand(sp.numer(sp.together(ai - e))) for ai, e in zip(A, pure_parameters_scaled())]


@lru_cache(maxsize=None)
def elimination() -> dict[str, sp.Expr]:
    """The resultant chain from (12) to the sextic (14); each entry is a polynomial that vanishes on the model.

    ``phi3``, ``phi2``, ``phi1``: φ eliminated (from the a2/a4, a3/a7, a6/a8 pairs);
    ``cbar_x`` (a'' removed with a1; linear in c̄), ``cbar_y`` (b'' removed with a5),
    ``h2_eq`` (a'', b'' removed from the φ3-free equation); ``dy_x`` (c̄ removed from
    ``cbar_x`` and ``h2_eq``; linear in Δy''), ``cbar_y_x`` (c̄ removed from ``cbar_x`` and
    ``cbar_y``); ``eliminant``: Δy'' removed, a polynomial in Δx'' and the pure parameters.
    """
    e = _equations()
    r3 = sp.resultant(e[1], e[3], phi[2])
    r2 = sp.resultant(e[2], e[6], phi[1])
    r1 = sp.resultant(e[5], e[7], phi[0])
    cbar_x = sp.resultant(r2, e[0], app)
    cbar_y = sp.resultant(r1, e[4], bpp)
    h2_eq = sp.resultant(sp.resultant(r3, r2, app), r1, bpp)
    dy_x = sp.resultant(cbar_x, h2_eq, cbar)
    cbar_y_x = sp.resultant(cbar_x, cbar_y, cbar)
    eliminant = sp.resultant(cbar_y_x, dy_x, dypp)
    return {"eqs": e, "phi3": r3, "phi2": r2, "phi1": r1, "cbar_x": cbar_x, "cbar_y": cbar_y, "h2_eq": h2_eq,
            "dy_x": dy_x, "cbar_y_x": cbar_y_x, "eliminant": eliminant}


def to_h(expr: sp.Expr) -> sp.Expr:
    """Rewrite an expression in a_i, F by h2, h3, h6, a10, a50 of (16) (a2, a3, a6, a1, a5 replaced).

    Raises if a4, a7, a8 survive: then the expression does not depend on (16)'s combinations only.
    """
    out = sp.expand(expr.xreplace({a2: h2 - a4, a3: F * (h3 - a7 * F), a6: F * (h6 - a8 * F),
                                   a1: a10 + 1, a5: a50 + 1}))
    if out.has(a4, a7, a8):
        raise AssertionError("the expression is not a function of h2, h3, h6, a10, a50")
    return out


@lru_cache(maxsize=None)
def eliminant_factors() -> tuple[tuple[sp.Expr, int], ...]:
    """Irreducible factors (with multiplicity) of the eliminant in Δx'' that involve Δx'', in h2, h3, h6, a10, a50
    (the eliminant is rewritten by :func:`to_h` first, which is exact and makes the factorisation cheap)."""
    _, fl = algebra.factor_list(to_h(elimination()["eliminant"]), dxpp)
    return tuple((f, m) for f, m in fl if f.has(dxpp))


@lru_cache(maxsize=None)
def sextic_h() -> tuple[sp.Symbol, tuple[sp.Expr, ...]]:
    """(Δx'', (d0, ..., d6)) in h2, h3, h6, a10, a50: the primitive part of the eliminant's factor of
    positive degree (its content, a power of F, divided out) -- what (14)-(16) must be."""
    facs = eliminant_factors()
    if len(facs) != 1:
        raise AssertionError(f"expected one irreducible factor in Δx'', got {len(facs)}")
    poly = sp.Poly(facs[0][0], dxpp)
    _, prim = poly.primitive()
    content = sp.gcd_list(prim.all_coeffs())
    coeffs = [sp.expand(sp.cancel(c / content)) for c in reversed(prim.all_coeffs())]
    return dxpp, tuple(coeffs)


@lru_cache(maxsize=None)
def sextic() -> tuple[sp.Symbol, list[sp.Expr]]:
    """(Δx'', [d0, ..., d6]): eq. (14) with the coefficients of (15) as corrected by the audit
    (d4's term 4 a10 a50 is 4 a10² a50), as expressions of a1..a8 and F (h's of (16) expanded)."""
    var, coeffs = sextic_h()
    return var, [sp.expand(c.xreplace(H_DEFINITIONS)) for c in coeffs]


def _solve_linear(poly: sp.Expr, var: sp.Symbol) -> sp.Expr:
    return sp.factor(algebra.solve_linear(poly, var))


def solve_step(name: str, unknown: sp.Symbol) -> sp.Expr:
    """``unknown`` from the (linear) eliminant ``name`` of :func:`elimination` (e.g. c̄ from ``cbar_y``)."""
    return _solve_linear(elimination()[name], unknown)


def solve_equation(i: int, unknown: sp.Symbol) -> sp.Expr:
    """``unknown`` from equation ``i`` (0-based: the one for a_{i+1}) of (12) in the unknowns of (13)."""
    return _solve_linear(elimination()["eqs"][i], unknown)


@lru_cache(maxsize=None)
def back_substitution_chain() -> dict[sp.Symbol, sp.Expr]:
    """Eq. (17) as derived, in evaluation order: each unknown in Δx'', a1..a8, F and the unknowns before it.

    Each comes from the linear step of :func:`elimination` that removed it: c̄ from
    ``cbar_x``, Δy'' from ``dy_x``, a'' from the a3/a7 pair, b'' from the a6/a8 pair, then
    φ3 from the a4 equation, φ2 from a7, φ1 from a8.  φ has the sign of eq. (4).
    """
    return {cbar: solve_step("cbar_x", cbar), dypp: solve_step("dy_x", dypp),
            app: solve_step("phi2", app), bpp: solve_step("phi1", bpp),
            phi[2]: solve_equation(3, phi[2]), phi[1]: solve_equation(6, phi[1]), phi[0]: solve_equation(7, phi[0])}


@lru_cache(maxsize=None)
def back_substitution() -> dict[sp.Symbol, sp.Expr]:
    """Eq. (17), corrected: Δy'', c̄, a'', b'', φ1, φ2, φ3 as expressions of Δx'' and a1..a8, F only
    (:func:`back_substitution_chain` with the earlier unknowns substituted)."""
    out = {}
    for k, v in back_substitution_chain().items():
        out[k] = sp.factor(sp.cancel(v.xreplace(out)))
    return out


def h_combinations() -> dict[sp.Symbol, sp.Expr]:
    """h2, h3, h6, a10, a50 on the model, in the unknowns of (13): what the φ-elimination leaves.

    From the φ3-, φ2-, φ1-free resultants: h2 = (b''Δx'' + a''Δy'')/(1 + c̄),
    h3 = (a'' + c̄Δx'')/(1 + c̄), h6 = (b'' + c̄Δy'')/(1 + c̄) (eq. (16)).
    """
    pp = dict(zip(A, pure_parameters_scaled()))
    return {k: sp.factor(sp.cancel(v.xreplace(pp))) for k, v in H_DEFINITIONS.items()}


@lru_cache(maxsize=None)
def pure_translation() -> dict[sp.Symbol, sp.Expr]:
    """The pure-translation case (φ = 0) in closed form (what (18) must be): Δx'', Δy'', a'', b'', c̄
    as rational functions of a1..a8 and F.

    With φ = 0 the eight equations (12) (unknowns of (13), k = 1 + c̄) are overdetermined.
    Resultants of the pairs that share one unknown remove it: b'' from the a2, a8
    equations gives Δx''; a'' from the a4, a7 equations gives Δy''; a'' from the a1, a7
    equations gives k; then a'' and b'' follow from the a7 and a8 equations.
    """
    k = sp.Symbol("k")
    zero = {phi[0]: 0, phi[1]: 0, phi[2]: 0}
    e = [sp.expand(sp.numer(sp.together(ai - v.xreplace(zero).xreplace({cbar: k - 1}))))
         for ai, v in zip(A, pure_parameters_scaled())]
    x = _solve_linear(sp.factor(sp.resultant(e[1], e[7], bpp)) / k, dxpp)
    y = _solve_linear(sp.factor(sp.resultant(e[3], e[6], app)) / k, dypp)
    kv = sp.factor(_solve_linear(sp.resultant(e[0], e[6], app), k).xreplace({dxpp: x}))
    return {dxpp: x, dypp: y, app: sp.factor(_solve_linear(e[6], app).xreplace({k: kv})),
            bpp: sp.factor(_solve_linear(e[7], bpp).xreplace({k: kv})), cbar: sp.factor(kv - 1)}
