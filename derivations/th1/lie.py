"""Part I, Section IV: the Lie algebra of the pure-parameter group, eqs. (19)-(25).

The operators (19) are derived from (10) at the identity; brackets are computed as
commutators of first-order differential operators.  Each operator X_j is the vector
field of a 3×3 generator G_j acting on homogeneous image coordinates (X, Y, 1); its
one-parameter group exp(λ X_j) is the homography exp(λ G_j), checked against the flow
ODE.  Compositions of the eight flows are compared with the printed (24).
"""
from __future__ import annotations

import itertools
import random
from functools import lru_cache

import numpy as np
import sympy as sp

from eqaudit import Evidence, symbols
from eqaudit.scene import rational, seed_of
from eqaudit.derivations.th1 import elimination as p
from eqaudit.models.planar import X, Y

IDENTITY = (1, 0, 0, 0, 1, 0, 0, 0)
XI = symbols(r"\xi_1 \xi_2 \xi_3 \xi_4 \xi_5 \xi_6 \xi_7 \xi_8")
ETA = symbols(r"\eta_1 \eta_2 \eta_3 \eta_4 \eta_5 \eta_6 \eta_7 \eta_8")
LAM = symbols(r"\lambda_1 \lambda_2 \lambda_3 \lambda_4 \lambda_5 \lambda_6 \lambda_7 \lambda_8")
t = sp.Symbol("t", real=True)


def transformation(a=p.A) -> tuple[sp.Expr, sp.Expr]:
    """T1, T2 of eq. (10)."""
    den = a[6] * X + a[7] * Y + 1
    return (a[0] * X + a[1] * Y + a[2]) / den, (a[3] * X + a[4] * Y + a[5]) / den


@lru_cache(maxsize=None)
def operators() -> tuple[tuple[sp.Expr, sp.Expr], ...]:
    """(ξ_j, η_j) with X_j = ξ_j ∂/∂X + η_j ∂/∂Y = ∂T1/∂a_j|e ∂/∂X + ∂T2/∂a_j|e ∂/∂Y (eq. (19))."""
    T1, T2 = transformation()
    at_e = dict(zip(p.A, IDENTITY))
    return tuple((sp.expand(sp.diff(T1, a).xreplace(at_e)), sp.expand(sp.diff(T2, a).xreplace(at_e))) for a in p.A)


def bracket(v, w) -> tuple[sp.Expr, sp.Expr]:
    """[V, W] = V W − W V for first-order operators V = v0 ∂X + v1 ∂Y (the second derivatives cancel)."""
    def apply(field, f):
        return field[0] * sp.diff(f, X) + field[1] * sp.diff(f, Y)
    return tuple(sp.expand(apply(v, w[k]) - apply(w, v[k])) for k in range(2))


def _coordinates(field) -> list[sp.Expr] | None:
    """Coefficients c_k with field = Σ c_k X_k (constants), or None if it is not in the span."""
    c = sp.symbols("c1:9")
    combo = [sum(ck * op[k] for ck, op in zip(c, operators())) for k in range(2)]
    eqs = []
    for k in range(2):
        eqs += sp.Poly(sp.expand(field[k] - combo[k]), X, Y).coeffs()
    sol = sp.solve(eqs, c, dict=True)
    return [sol[0].get(ck, 0) for ck in c] if sol else None


def independence_rank() -> int:
    """Rank of the 8 operators' coefficients on the monomials of (X, Y): 8 means linearly independent."""
    monos = [X ** i * Y ** j for i in range(3) for j in range(3) if i + j <= 2]
    rows = []
    for xi, eta in operators():
        px, py = sp.Poly(xi, X, Y), sp.Poly(eta, X, Y)
        rows.append([px.coeff_monomial(m) for m in monos] + [py.coeff_monomial(m) for m in monos])
    return sp.Matrix(rows).rank()


@lru_cache(maxsize=None)
def structure_constants() -> dict[tuple[int, int], dict[int, sp.Expr]] | None:
    """{(i, j): {k: c_ij^k}} (1-based, i < j, non-zero entries) with [X_i, X_j] = Σ c_ij^k X_k (eq. (21));
    None if some bracket leaves the span."""
    out = {}
    ops = operators()
    for i, j in itertools.combinations(range(8), 2):
        coords = _coordinates(bracket(ops[i], ops[j]))
        if coords is None:
            return None
        out[(i + 1, j + 1)] = {k + 1: c for k, c in enumerate(coords) if c != 0}
    return out


@lru_cache(maxsize=None)
def generators() -> tuple[sp.Matrix, ...]:
    """G_j with trace-free normalisation G33 = 0 whose induced vector field on (X, Y) is X_j."""
    g = sp.Matrix(3, 3, sp.symbols("g0:9"))
    hom = sp.Matrix([X, Y, 1])
    v = g * hom
    induced = (sp.expand(v[0] - X * v[2]), sp.expand(v[1] - Y * v[2]))
    out = []
    for op in operators():
        eqs = [g[2, 2]]
        for k in range(2):
            eqs += sp.Poly(induced[k] - op[k], X, Y).coeffs()
        sol = sp.solve(eqs, list(g), dict=True)
        out.append(g.xreplace(sol[0]).xreplace({s: 0 for s in g}))
    return tuple(out)


@lru_cache(maxsize=None)
def flows() -> tuple[sp.Matrix, ...]:
    """exp(t G_j): the one-parameter subgroups exp(t X_j) as homographies."""
    return tuple(sp.simplify((t * G).exp()) for G in generators())


def flow_ode_holds() -> bool:
    """Each flow solves dΦ/dt = X_j(Φ), Φ(0) = identity, so it is exp(t X_j) (Lie series = flow)."""
    for H, (xi, eta) in zip(flows(), operators()):
        q = H * sp.Matrix([X, Y, 1])
        phi = (q[0] / q[2], q[1] / q[2])
        at = {X: phi[0], Y: phi[1]}
        ok = all(sp.cancel(sp.diff(phi[k], t) - (xi, eta)[k].xreplace(at)) == 0 for k in range(2))
        ok = ok and all(sp.cancel(phi[k].subs(t, 0) - (X, Y)[k]) == 0 for k in range(2))
        if not ok:
            return False
    return True


def composition(order, signs=(1,) * 8) -> sp.Matrix:
    """Product H = Π_k exp(s_k λ_k G_k) in the listed ``order`` (first factor leftmost), normalised to H33 = 1.

    The operator product of (22), exp(λ8 X8) ··· exp(λ1 X1) applied to the coordinate function X, is the point
    map Φ1 ∘ Φ2 ∘ ··· ∘ Φ8 (Φ8 acts first), i.e. ``order = (1, 2, ..., 8)``.
    """
    H = product(order, signs)
    return sp.Matrix(H / H[2, 2])


def product(order, signs=(1,) * 8) -> sp.Matrix:
    """Π_k exp(s_k λ_k G_k) in the listed ``order``, not normalised (:func:`composition`)."""
    H = sp.eye(3)
    for k in order:
        H = H * flows()[k - 1].xreplace({t: signs[k - 1] * LAM[k - 1]})
    return H


def as_pure_parameters(H: sp.Matrix) -> list[sp.Expr]:
    return [H[0, 0], H[0, 1], H[0, 2], H[1, 0], H[1, 1], H[1, 2], H[2, 0], H[2, 1]]


ORDER_22 = (1, 2, 3, 4, 5, 6, 7, 8)


def first_order_signs(printed: list[sp.Expr]) -> tuple[int, ...] | None:
    """Signs s_k with ∂a/∂λ_k at λ = 0 equal to s_k G_k: the first-order terms of any composition of
    exp(s_k λ_k X_k) are Σ s_k λ_k G_k whatever the order, so they fix the sign convention (or show none fits)."""
    at0 = {l: 0 for l in LAM}
    signs = []
    for k, G in enumerate(generators()):
        d = [sp.nsimplify(sp.diff(e, LAM[k]).xreplace(at0)) for e in printed]
        g = as_pure_parameters(G)
        for s in (1, -1):
            if all(sp.simplify(di - s * gi) == 0 for di, gi in zip(d, g)):
                signs.append(s)
                break
        else:
            return None
    return tuple(signs)


def order_search(printed: list[sp.Expr]) -> tuple[tuple[int, ...] | None, list[tuple[int, ...]]]:
    """(signs, orders): the sign convention fixed by :func:`first_order_signs` and all 8! orders whose
    composition (:func:`composition`) equals the printed a1..a8 (expressions in λ) at two random λ (float64, 1e-9)."""
    signs = first_order_signs(printed)
    if signs is None:
        return None, []
    rng = random.Random(seed_of("th1.eq24.order"))
    fns = [sp.lambdify(t, f, "numpy") for f in flows()]
    target_fn = sp.lambdify(LAM, printed, "numpy")
    perms = np.array(list(itertools.permutations(range(8))))
    ok = np.ones(len(perms), dtype=bool)
    for _ in range(2):
        lam = [float(rational(rng, -0.6, 0.6)) for _ in range(8)]
        H = np.array([np.array(fns[k](signs[k] * lam[k]), dtype=float) for k in range(8)])
        prod = H[perms[:, 0]]
        for col in range(1, 8):
            prod = prod @ H[perms[:, col]]
        a = (prod / prod[:, 2:3, 2:3]).reshape(len(perms), 9)[:, :8]
        target = np.array(target_fn(*lam), dtype=float)
        ok &= np.all(np.abs(a - target) <= 1e-9 * np.maximum(1, np.abs(target)), axis=1)
    return signs, [tuple(int(k) + 1 for k in perms[i]) for i in np.nonzero(ok)[0]]


def identity_check() -> Evidence:
    """T(e) is the identity map for e = (1, 0, 0, 0, 1, 0, 0, 0)."""
    T1, T2 = transformation(IDENTITY)
    holds = sp.cancel(T1 - X) == 0 and sp.cancel(T2 - Y) == 0
    return Evidence(holds, holds, "T_1(X, Y; e) = X, T_2(X, Y; e) = Y", "Substituting e into (10) gives (X, Y) exactly.")


def closure_check() -> Evidence:
    """(21): the eight operators are linearly independent and their brackets close with constant c_ij^k."""
    rank = independence_rank()
    sc = structure_constants()
    if sc is None or rank != 8:
        return Evidence(False, True, f"rank {rank}", "A bracket leaves the span of X1..X8, or the operators are dependent.")
    table = "; ".join(f"[X{i},X{j}] = " + " + ".join(f"{c}·X{k}" for k, c in v.items()) for (i, j), v in sc.items() if v)
    tex = r",\ ".join(f"[X_{i}, X_{j}] = " + " + ".join(f"{c} X_{k}" for k, c in v.items())
                       for (i, j), v in sc.items() if v)
    zero = sum(1 for v in sc.values() if not v)
    return Evidence(True, True, tex,
                    f"Rank of the coefficient matrix on the monomials 1, X, Y, X², XY, Y²: {rank} (independent). Every "
                    f"bracket [X_i, X_j] = X_i X_j − X_j X_i is a constant combination (linear solve over the monomial "
                    f"coefficients); {zero} of the 28 brackets vanish; the others: {table}.{_sl3()}")


def _sl3() -> str:
    """A remark, checked: the generators are distinct elementary matrices other than E33."""
    units = {(i, j) for G in generators() for i in range(3) for j in range(3) if G[i, j] == 1}
    elementary = all(sum(abs(v) for v in G) == 1 for G in generators()) and len(units) == 8 and (2, 2) not in units
    return " The generators G_j are the elementary matrices E_ij other than E_33, so the algebra is gl(3)/R·I ≅ sl(3, R)." \
        if elementary else ""


def equivalence_check() -> Evidence:
    """(22) ⇔ (23) near the identity: each exp(λ_k X_k) is the homography exp(λ_k G_k) (its flow ODE, symbolically),
    so the composition in (22)'s order is a homography, of the form (23) where its (3, 3) entry is not 0; and
    λ -> a(λ) has an invertible Jacobian at λ = 0, so every map (23) near the identity is such a composition."""
    flows_ok = flow_ode_holds()
    normalisable = sp.cancel(product(ORDER_22)[2, 2]) != 0
    a = as_pure_parameters(composition(ORDER_22))
    jac = sp.Matrix([[sp.diff(e, lam) for lam in LAM] for e in a]).xreplace({lam: 0 for lam in LAM})
    rank = jac.rank()
    holds = flows_ok and normalisable and rank == 8
    return Evidence(holds, holds, ", ".join(f"a_{i + 1} = {sp.latex(sp.factor(e))}" for i, e in enumerate(a)),
                    f"Each exp(λ_k X_k) is the homography exp(λ_k G_k): its flow solves the ODE of X_k "
                    f"(symbolically: {flows_ok}); so the product in (22)'s order is a homography, of the form (23) "
                    f"with the a_i shown wherever its (3, 3) entry is not 0 (not identically 0: {normalisable}). "
                    f"Conversely the Jacobian ∂a/∂λ at λ = 0 has rank {rank} of 8, so every map (23) near the identity "
                    f"is such a composition (the inverse function theorem).")


def order_check(printed: list[sp.Expr]) -> Evidence:
    """Which composition order and sign convention, if any, reproduces (24) as printed."""
    signs, orders = order_search(printed)
    if signs is None:
        return Evidence(False, False, "no sign convention",
                        "The first-order terms of (24) are not ±G_k for every k: no order of exp(±λ_k X_k) gives (24).")
    stated = [o for o in orders if o in (ORDER_22, ORDER_22[::-1])]
    holds = bool(stated) and all(s == 1 for s in signs)
    flipped = [f"λ{k + 1}" for k, s in enumerate(signs) if s < 0]
    text = ", ".join("Φ" + "∘Φ".join(map(str, o)) for o in orders)
    first = r"\circ ".join(f"\\Phi_{{{k}}}" for k in orders[0]) if orders else r"\text{none}"
    derived = (rf"\text{{(24)}} = {first},\ \Phi_k = \exp(s_k \lambda_k X_k),\ s = {signs}"
               rf"\ \text{{(one of {len(orders)} orders)}}")
    return Evidence(holds, False, derived,
                    (f"The first-order terms of (24) fix the signs: (24) needs exp(−λ_k X_k) for "
                     f"{', '.join(flipped) or 'no k'} (a7 = −λ7 to first order, while (19)/(20) make a7 = +λ7). With "
                     f"these signs, of the 8! orders exactly {len(orders)} reproduce (24) at two random λ (all give "
                     f"the same product): {text} (point maps, the rightmost acts first). Neither reading of "
                     f"(22) — the Lie-series reading Φ1∘Φ2∘···∘Φ8 nor the point-map reading Φ8∘···∘Φ1 — is among them."),
                    counterexample=None if holds else {"point": {"stated order": "exp(λ8X8)···exp(λ1X1)"},
                                                       "note": f"reproducing orders: {text}; signs {signs}"})


def taylor_check() -> Evidence:
    """(25) as printed (an equality) against f(T(X, Y; e + εβ)) − f(X, Y) = ε Σ β_i X_i f + O(ε²): it holds to
    first order only; ``proved`` says the first-order identity was proved symbolically."""
    eps = sp.Symbol("epsilon")
    beta = sp.symbols("beta1:9")
    f = sp.Function("f")
    T1, T2 = transformation([e + eps * b for e, b in zip(IDENTITY, beta)])
    delta = f(T1, T2) - f(X, Y)
    first = sp.diff(delta, eps).subs(eps, 0).doit()
    fx, fy = sp.diff(f(X, Y), X), sp.diff(f(X, Y), Y)
    predicted = sum(b * (xi * fx + eta * fy) for b, (xi, eta) in zip(beta, operators()))
    holds = sp.simplify(first - predicted) == 0 and sp.simplify(delta.subs(eps, 0)) == 0
    # a warped Gaussian blob: the first-order error shrinks as ε²
    blob = sp.exp(-((X - sp.Rational(1, 5)) ** 2 + Y ** 2) * 4)
    bv = [sp.Rational(k, 7) - sp.Rational(1, 2) for k in (1, 2, 3, 4, 5, 6, 2, 5)]
    pt = {X: sp.Rational(3, 10), Y: sp.Rational(-1, 5)}
    rows = []
    for e in (sp.Rational(1, 100), sp.Rational(1, 1000)):
        sub = {eps: e, **dict(zip(beta, bv))}
        T = [v.xreplace(sub).xreplace(pt) for v in (T1, T2)]
        exact = blob.xreplace({X: T[0], Y: T[1]}) - blob.xreplace(pt)
        lin = e * sum(b * (xi * sp.diff(blob, X) + eta * sp.diff(blob, Y)) for b, (xi, eta) in zip(bv, operators()))
        rows.append((e, float(sp.N((exact - lin.xreplace(pt)) / e ** 2, 15))))
    e, r = rows[0]
    cex = {"point": {"β": f"{float(e)} × (" + ", ".join(str(b) for b in bv) + ")", "(X, Y)": "(0.3, -0.2)",
                     "f": "exp(-4((X - 1/5)² + Y²))"},
           "model": f"Δf − Σ β_i X_i f = {float(r * e ** 2):.3e}", "published": "0"}
    return Evidence(False, holds, r"\Delta f = \sum_i \beta_i X_i f + O(|\beta|^2)",
                    ("d/dε [f(T(X, Y; e + εβ)) − f(X, Y)] at ε = 0 equals Σ β_i X_i f for a generic smooth f "
                     "(symbolic), with β_i = a_i − e_i (so a1 = β1 + 1, a5 = β5 + 1, a_i = β_i otherwise). (25) is a "
                     "first-order relation: for a Gaussian blob warped by (10) the remainder/ε² is "
                     + ", ".join(f"{r:.4f} at ε = {float(e)}" for e, r in rows) + " (bounded, so O(ε²)). Note: Δf is "
                     "defined as f(X', Y') − f(X, Y) with the same f; the observable difference of two frames, "
                     "I2(X, Y) − I1(X, Y) with I2(X', Y') = I1(X, Y), is −Σ β_i X_i I1 to first order. (25) is "
                     "printed as an equality; it holds only to first order in β."), counterexample=cex)


def matrix(a) -> sp.Matrix:
    """The homography of (10) in homogeneous image coordinates: (X', Y', 1) ∝ M (X, Y, 1)."""
    return sp.Matrix([[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], 1]])


def group_check() -> Evidence:
    """'G, the transformations for all (a1, ..., a8) in R^8, is a group': test closure and inverses exactly."""
    a, b = (1, 0, 0, 0, 1, 0, 1, 0), (1, 0, -1, 0, 1, 0, 0, 0)
    prod = matrix(a) * matrix(b)  # T_a ∘ T_b
    T1, T2 = transformation(a)
    U1, U2 = transformation(b)
    comp = [sp.cancel(T.xreplace({X: U1, Y: U2})) for T in (T1, T2)]
    den = sp.fraction(comp[0])[1]
    closure_fails = prod[2, 2] == 0 and den.subs({X: 0, Y: 0}) == 0
    zero = (0,) * 8
    singular = matrix(zero).det() == 0
    holds = not (closure_fails or singular)
    return Evidence(holds, True, r"G = \{M : M_{33} \neq 0\} \subset PGL(3, \mathbb{R})\ \text{(not closed)}",
                    (f"Closure fails: for a = {a} and b = {b} the composite T_a∘T_b = ({sp.sstr(comp[0])}, "
                     f"{sp.sstr(comp[1])}) has a denominator without constant term (M_a M_b has entry (3,3) = "
                     f"{prod[2, 2]}), so it is not of the form (10) for any a. Inverses fail: a = 0 gives the constant map "
                     "to (0, 0) (det M = 0). The maps of (10) with det M ≠ 0 form an open neighbourhood of e in the "
                     "projective group PGL(3, R), i.e. a local Lie group (the Lie algebra results (19)-(21) are local "
                     "and unaffected)."),
                    counterexample={"point": {"a": str(a), "b": str(b)}, "note": "T_a∘T_b is not of the form (10)"})


def essential_check() -> Evidence:
    """'The a_i in (10) are essential (functionally independent)': rank of ∂(T1, T2)/∂a as functions of (X, Y)."""
    rng = random.Random(seed_of("th1.sec4.essential"))
    a = [1 + rational(rng, -0.3, 0.3) if i in (0, 4) else rational(rng, -0.3, 0.3) for i in range(8)]
    T1, T2 = transformation(p.A)
    at = dict(zip(p.A, a))
    den = (p.a7 * X + p.a8 * Y + 1).xreplace(at)
    rows = []
    for ai in p.A:
        polys = [sp.Poly(sp.cancel(sp.diff(T, ai).xreplace(at) * den ** 2), X, Y) for T in (T1, T2)]
        rows.append(polys)
    monos = sorted({m for r in rows for q in r for m in q.monoms()})
    M = sp.Matrix([[q.coeff_monomial(m) for q in r for m in monos] for r in rows])
    rank = M.rank()
    return Evidence(rank == 8, rank == 8, rf"\operatorname{{rank}} = {rank}",
                    f"At a random rational a the eight functions ∂(T1, T2)/∂a_j of (X, Y) (times the squared denominator) "
                    f"have coefficient rank {rank} on the monomials: the a_i are essential parameters.")


@lru_cache(maxsize=None)
def identity_element() -> tuple[sp.Expr, ...]:
    """The parameters a for which (10) is the identity map, solved from N_k(a) = (X, Y)_k · D(a) in (X, Y)."""
    T1, T2 = transformation()
    eqs = []
    for coord, target in zip((T1, T2), (X, Y)):
        num, den = sp.fraction(sp.together(coord))
        eqs += sp.Poly(sp.expand(num - target * den), X, Y).coeffs()
    (sol,) = sp.solve(eqs, p.A, dict=True)
    return tuple(sol[a] for a in p.A)


def independence_check() -> Evidence:
    """'None of the X_j can be expressed as a linear combination of the others' (before (21))."""
    rank = independence_rank()
    return Evidence(rank == 8, True, rf"\operatorname{{rank}} = {rank}",
                    f"The coefficients of X1..X8 (20) on the monomials 1, X, Y, X², XY, Y² of ∂/∂X and ∂/∂Y form an "
                    f"8 × 12 matrix of rank {rank}: the operators are linearly independent over the constants.")
