"""The essential matrix and its four-fold decomposition, audited against rigid motion.

Source: R. Hartley and A. Zisserman, *Multiple View Geometry in Computer Vision*, 2nd ed.,
Cambridge University Press, 2003, Section 9.6 ("The essential matrix"): equations (9.11),
(9.12), (9.14), Result 9.18, Result 9.19 and the two statements that follow it (the
"twisted pair" and the point in front of both cameras), with the matrices W and Z of (9.13),

    W = [[0, -1, 0], [1, 0, 0], [0, 0, 1]],   Z = [[0, 1, 0], [-1, 0, 0], [0, 0, 0]].

The printed text of each claim was transcribed from the book's page for this module (no copy of
the book is in the repository): check a quotation against the printed edition before citing it.

The cameras are P = [I | 0] and P' = [R | t] in normalised coordinates (the book's
convention: x' = R x + t maps a point from the first camera's frame to the second's, column
vectors, active rotations).  The model (``eqaudit.models.rigid``): R and U are rotations of
random rational quaternions, the baseline is t = U e_3 (so |t| = 1, the scale the book's SVD
diag(1, 1, 0) fixes), a point X is drawn at random; E = [t]_x R.  Its SVD is derived, not
assumed: for a rotation U, [U e_3]_x = U [e_3]_x U^T and [e_3]_x = diag(1, 1, 0) W, hence
E = U diag(1, 1, 0) V^T with V = R^T U W^T (a rotation).

Run: ``eqaudit audit examples/essential.py``; the verdicts are pinned by
``tests/claims/test_essential.py``; the walkthrough is ``notebooks/essential_walkthrough.ipynb``.
"""
from __future__ import annotations

import random

import sympy as sp

from eqaudit import Claim, Evidence, PropertyTarget, Scene, Target, rational, symbols
from eqaudit.models.rigid import quaternion_rotation, rodrigues

SOURCE = "Hartley & Zisserman, Multiple View Geometry, 2nd ed. (2003), Sect. 9.6"
SECTION = "9.6 The essential matrix"

W = sp.Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
Z = sp.Matrix([[0, 1, 0], [-1, 0, 0], [0, 0, 0]])
D = sp.diag(1, 1, 0)

a = symbols("a_0 a_1 a_2 a_3")          # quaternion of U
b = symbols("b_0 b_1 b_2 b_3")          # quaternion of R
X = sp.Matrix(symbols("X_1 X_2 X_3"))   # the point, in the first camera's frame


def _mat(name: str) -> sp.Matrix:
    return sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"{name}_{{{i + 1}{j + 1}}}", real=True))


def skew(v) -> sp.Matrix:
    """[v]_x, the matrix of the cross product with v (HZ (A4.5))."""
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


E_, R_, U_, V_ = _mat("e"), _mat("r"), _mat("u"), _mat("v")
t_ = sp.Matrix(symbols("t_1 t_2 t_3"))
x_ = sp.Matrix([*symbols("x_1 x_2"), 1])
xp_ = sp.Matrix([*symbols("x'_1 x'_2"), 1])

U_MODEL = quaternion_rotation(*a)
R_MODEL = quaternion_rotation(*b)
T_MODEL = U_MODEL[:, 2]
E_MODEL = skew(T_MODEL) * R_MODEL
V_MODEL = R_MODEL.T * U_MODEL * W.T
XP_MODEL = R_MODEL * X + T_MODEL


def _draw(rng: random.Random) -> dict:
    """Random rotations (non-zero quaternions) and a point in front of both cameras."""
    while True:
        pt = {s: rational(rng) for s in (*a, *b)}
        pt.update({X[0]: rational(rng), X[1]: rational(rng), X[2]: rational(rng, 2, 6)})
        if all(sum(pt[s] ** 2 for s in q) > sp.Rational(1, 10) for q in (a, b)) and XP_MODEL[2].subs(pt) > 0:
            return pt


def _values() -> dict:
    vals = {s: s for s in (*a, *b, *X)}
    vals.update(dict(zip(t_, T_MODEL)))  # before U: the symbolic step identifies u_i3 with t_i, not the reverse
    for sym, model in ((E_, E_MODEL), (R_, R_MODEL), (U_, U_MODEL), (V_, V_MODEL)):
        vals.update(dict(zip(sym, model)))
    vals.update({x_[0]: X[0] / X[2], x_[1]: X[1] / X[2], xp_[0]: XP_MODEL[0] / XP_MODEL[2],
                 xp_[1]: XP_MODEL[1] / XP_MODEL[2]})
    return vals


SCENE = Scene("hz.two_views", (*a, *b, *X), _values(), _draw,
              hypotheses=("q_U, q_R != 0 (rotations)", "|t| = 1", "X_3 > 0 and (R X + t)_3 > 0 (in front of both cameras)"))


def _plain(m: sp.Matrix) -> str:
    """A matrix of symbols or numbers in the plain syntax (``u_{11}`` is typed ``u11``)."""
    from eqaudit.formula import alias
    plain = m.xreplace({s: sp.Symbol(alias(s.name)) for s in m.free_symbols})
    rows = [", ".join(str(e) for e in plain.row(i)) for i in range(m.rows)]
    return "Matrix([" + ", ".join(f"[{r}]" for r in rows) + "])"


# ---------------------------------------------------------------- the derivations

def _epipolar() -> Target:
    """Coplanarity of the two rays and the baseline: x' . (t x R x) = 0 (in the second camera's frame)."""
    return Target(derived=sp.Eq(xp_.dot(t_.cross(R_ * x_)), 0), scene=SCENE,
                  definitions=dict(zip(E_, skew(t_) * R_)), prove_on_model=False)


def _e_of_motion() -> Target:
    """E as the model defines it from the motion, E = [t]_x R."""
    return Target(derived=sp.Eq(E_, skew(t_) * R_), scene=SCENE, prove_on_model=False)


def _svd_factorisation() -> Target:
    """E = U diag(1, 1, 0) V^T, the SVD derived from the model (module docstring)."""
    return Target(derived=sp.Eq(E_, U_ * D * V_.T), scene=SCENE, defined_up_to="scale", prove_on_model=False)


def _twist() -> Target:
    """The rotation by pi about the baseline (Rodrigues' formula of eqaudit.models), applied after R."""
    return Target(derived=sp.Eq(U_ * W * V_.T, rodrigues(t_, sp.pi) * R_), scene=SCENE, prove_on_model=False)


POINTS = 24  # drawn motions at which the property claims are checked in exact rational arithmetic


def _at_points(*exprs: sp.Matrix) -> list[list[sp.Matrix]]:
    """The model matrices at the scene's first POINTS draws, exactly (rationals, no rounding)."""
    return [[m.xreplace(pt) for m in exprs] for pt in SCENE.exact_points(POINTS)]


def _singular_values() -> Evidence:
    """The characteristic polynomial of E E^T, exactly at each drawn motion: lambda (lambda - 1)^2."""
    lam = sp.Symbol("lambda")
    bad = [i for i, (e,) in enumerate(_at_points(E_MODEL))
           if sp.expand((e * e.T).charpoly(lam).as_expr() - lam * (lam - 1) ** 2) != 0]
    return Evidence(holds=not bad, proved=False, derived=r"\det(\lambda I - E E^T) = \lambda (\lambda - 1)^2",
                    details=f"det(λI - E E^T) = λ(λ - 1)^2, so the singular values are 1, 1, 0, at {POINTS - len(bad)} "
                            f"of {POINTS} random motions with |t| = 1, in exact rational arithmetic.",
                    counterexample={"point": {str(k): str(v) for k, v in SCENE.exact_points(POINTS)[bad[0]].items()}}
                    if bad else None)


def _four_solutions() -> Evidence:
    """Each of the four (R', t') is a rotation with [t']_x R' = ±E, and the true (R, t) is exactly one of them."""
    found, wrong = [], 0
    flip = sp.diag(1, -1, -1)  # (U flip) D (V flip)^T is another SVD of E, with u_3 -> -u_3 and W <-> W^T
    for U, V, R, t, E in _at_points(U_MODEL, V_MODEL, R_MODEL, T_MODEL, E_MODEL):
        for four in (candidates(U, V), candidates(U * flip, V * flip)):
            ok = all(Rc.T * Rc == sp.eye(3) and Rc.det() == 1 and skew(tc) * Rc in (E, -E) for Rc, tc in four.values())
            true = [k for k, (Rc, tc) in four.items() if Rc == R and tc == t]
            wrong += not ok or len(true) != 1
            found += true
    names = sorted(set(found))
    return Evidence(holds=not wrong, proved=False, derived="the true P' = " + " or ".join(names),
                    details=f"At {POINTS} random motions, each with two SVDs of E, in exact rational arithmetic: all "
                            f"four R' are rotations, each [t']_x R' = ±E, and the true (R, t) is exactly one of the "
                            f"four in {2 * POINTS - wrong} of {2 * POINTS} cases (it was {' and '.join(names)}).")


def candidates(U: sp.Matrix, V: sp.Matrix) -> dict[str, tuple[sp.Matrix, sp.Matrix]]:
    """The four (R', t') of Result 9.19 for the SVD factors U, V."""
    u3 = U[:, 2]
    return {"[UWV^T | +u_3]": (U * W * V.T, u3), "[UWV^T | -u_3]": (U * W * V.T, -u3),
            "[UW^TV^T | +u_3]": (U * W.T * V.T, u3), "[UW^TV^T | -u_3]": (U * W.T * V.T, -u3)}


def depths(Rc: sp.Matrix, tc: sp.Matrix, x1: sp.Matrix, x2: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    """The depths (z, z') with z' x2 = z Rc x1 + tc: the point triangulated with the camera pair (exact)."""
    A = sp.Matrix.hstack(Rc * x1, -x2)
    z = (A.T * A).solve(-A.T * tc)
    return z[0], z[1]


def _in_front() -> Evidence:
    """At each drawn motion, the drawn point triangulated with each candidate: positive depths for one only."""
    fronts, bad = [], 0
    for U, V, R, t, X_ in _at_points(U_MODEL, V_MODEL, R_MODEL, T_MODEL, X):
        x1, x2 = X_ / X_[2], (R * X_ + t) / (R * X_ + t)[2]
        front = [k for k, (Rc, tc) in candidates(U, V).items() if all(z > 0 for z in depths(Rc, tc, x1, x2))]
        bad += len(front) != 1
        fronts += front
    return Evidence(holds=not bad, proved=False, derived="in front of both cameras: " + ", ".join(sorted(set(fronts))),
                    details=f"At {POINTS - bad} of {POINTS} random motions (exact rational arithmetic) the point, "
                            f"in front of both true cameras, triangulates in front of both cameras for exactly one "
                            f"of the four candidates.")


# ---------------------------------------------------------------- the claims

def _claim(key: str, label: str, latex: str, formula: str | None, target, **kw) -> Claim:
    """A claim of HZ Sect. 9.6; the printed text is matrix notation, so SymPy's LaTeX parser is not tried."""
    return Claim(id=f"hz.{key}", source=SOURCE, label=label, section=SECTION, latex=latex, formula=formula,
                 target=target, try_latex_parser=False, **kw)


XT = "Matrix([[x1', x2', 1]])"
XC = "Matrix([x1, x2, 1])"
CLAIMS = [
    _claim("eq9.11", "(9.11)", r"\hat{\mathbf{x}}'^{\mathsf T} E \hat{\mathbf{x}} = 0",
           f"{XT}*{_plain(E_)}*{XC} = 0", _epipolar,
           hypotheses=(r"\hat{\mathbf{x}} = K^{-1}\mathbf{x}", "normalised image coordinates"),
           transcription="The homogeneous image points are written with third coordinate 1 (any scale is allowed)."),
    _claim("eq9.12", "(9.12)", r"E = [\mathbf{t}]_\times R = R[R^{\mathsf T}\mathbf{t}]_\times",
           f"{_plain(E_)} = {_plain(R_)}*{_plain(skew(R_.T * t_))}", _e_of_motion,
           transcription="The first equality is the definition of E (the model's); the claim is the second one, "
                         "with [v]_x written out and R^T t as a column of the r_ij, t_i."),
    _claim("result9.18", "Result 9.18",
           r"A $3\times 3$ matrix is an essential matrix if and only if two of its singular values are equal, "
           r"and the third is zero.", None, lambda: PropertyTarget(check=_singular_values),
           notes="Checked in the direction the decomposition relies on: every E = [t]_x R has singular values "
                 "(|t|, |t|, 0); the converse is the construction of Result 9.19 (hz.result9.19)."),
    _claim("eq9.14.W", "(9.14)", r"S = UZU^{\mathsf T} \quad R = UWV^{\mathsf T}",
           f"{_plain(E_)} = {_plain(U_)}*{_plain(Z)}*{_plain(U_.T)}*{_plain(U_)}*{_plain(W)}*{_plain(V_.T)}",
           _svd_factorisation, composed="E = SR with S and the first R of (9.14)."),
    _claim("eq9.14.WT", "(9.14)", r"S = UZU^{\mathsf T} \quad R = UW^{\mathsf T}V^{\mathsf T}",
           f"{_plain(E_)} = {_plain(U_)}*{_plain(Z)}*{_plain(U_.T)}*{_plain(U_)}*{_plain(W.T)}*{_plain(V_.T)}",
           _svd_factorisation, composed="E = SR with S and the second R of (9.14); the book says 'ignoring signs'."),
    _claim("result9.19", "Result 9.19",
           r"P' = [UWV^{\mathsf T} \mid +\mathbf{u}_3] \text{ or } [UWV^{\mathsf T} \mid -\mathbf{u}_3] \text{ or } "
           r"[UW^{\mathsf T}V^{\mathsf T} \mid +\mathbf{u}_3] \text{ or } [UW^{\mathsf T}V^{\mathsf T} \mid -\mathbf{u}_3]",
           None, lambda: PropertyTarget(check=_four_solutions),
           hypotheses=(r"E = U\,\mathrm{diag}(1, 1, 0)V^{\mathsf T}", "P = [I | 0]")),
    _claim("in_front", "Sect. 9.6.3",
           r"a reconstructed point $\mathbf{X}$ will be in front of both cameras in one of these four solutions only",
           None, lambda: PropertyTarget(check=_in_front), hypotheses=("X in front of both true cameras",)),
    _claim("twisted_pair", "Sect. 9.6.3",
           r"the two solutions differ by a rotation through $180^\circ$ about the line joining the two camera centres",
           f"{_plain(U_)}*{_plain(W)}*{_plain(V_.T)} = (2*{_plain(t_)}*{_plain(t_.T)} - {_plain(sp.eye(3))})*{_plain(R_)}",
           _twist, transcription="The 'twisted pair' of the text, written as a formula: the rotation by 180° "
                                 "about the unit baseline t is 2 t t^T - I."),
]
