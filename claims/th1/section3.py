"""Part I, Section III "Motion of planar patches": eqs. (9)-(18).

Derivations: :mod:`eqaudit.derivations.th1.elimination` (elimination, back-substitution,
pure translation) on the scenes of :mod:`eqaudit.derivations.th1.scenes`.
"""
from __future__ import annotations

import sympy as sp

from eqaudit import Claim, PolynomialTarget, PropertyTarget, Target
from eqaudit.models import planar as model
from eqaudit.derivations.th1 import elimination as p, checks as chk, scenes as sc
from .findings import F_A8, F_D4, F_EQ18, F_PHI_SIGN, F_SMALL_ROTATION

SOURCE = "001_0e42c9827a20e409.txt"
SECTION = "III. Motion of planar patches"
OCR_F = "The seed prints F as \\bar{r} in (17) (OCR); read as F, the only symbol that balances the units of (12)."


def _claim(key, label, latex, formula, target, **kw):
    return Claim(id=f"th1.{key}", source=SOURCE, label=label, section=SECTION, latex=latex,
                 formula=formula, target=target, try_latex_parser=kw.pop("try_latex_parser", False), **kw)


def _eq9():
    return Target(derived=sp.Eq(sc.z, model.backproject_on_plane()[2]), scene=sc.general())


def _eq10():
    Xv, Yv = model.moved_image_point(p.B, sp.Matrix(sc.DELTA))
    return Target(derived=sp.Eq(sp.ImmutableMatrix([sc.Xp, sc.Yp]), sp.ImmutableMatrix([Xv, Yv]), evaluate=False),
                  scene=sc.general(),
                  note="a1..a8 on the scene are read off the model (pure_parameters_general).")


def _eq11():
    return Target(derived=sp.Eq(sp.ImmutableMatrix(p.A), sp.ImmutableMatrix(p.pure_parameters_general()),
                                evaluate=False), scene=sc.general())


def _eq12(i):
    return lambda: Target(derived=sp.Eq(p.A[i], p.pure_parameters_rigid()[i]), scene=sc.rigid())


def _coefficient(k):
    def target():
        _, coeffs = p.sextic_h()
        return Target(derived=sp.Eq(sc.D[k], coeffs[k]), scene=sc.rigid(),
                      definitions={p.a1: p.a10 + 1, p.a5: p.a50 + 1})
    return target


def _sextic():
    var, coeffs = p.sextic_h()
    return PolynomialTarget(poly=sum(c * var ** k for k, c in enumerate(coeffs)), var=var, scene=sc.rigid(),
                            definitions={p.a1: p.a10 + 1, p.a5: p.a50 + 1},
                            note="Derived by five resultants from (12) (φ3, φ2, φ1, a'', b'', c̄, Δy'' eliminated), "
                                 "rewritten in h2, h3, h6, a10, a50 (a4, a7, a8 drop out), content F³ divided out.")


def _unknown(sym, expr_fn, defs=True):
    def target():
        return Target(derived=sp.Eq(sym, expr_fn()), scene=sc.rigid(),
                      definitions=dict(p.H_DEFINITIONS) if defs else {})
    return target


NO_REPAIR_18 = ("(18) rests on a wrong value of 1 + c̄ (finding th1.eq18-k), several terms deep; no single edit nor "
                "pair of edits repairs any of its eight formulas (the full search runs in tests/claims/test_th1_findings.py)")


def _translation(sym):
    return lambda: Target(derived=sp.Eq(sym, p.pure_translation()[sym]), scene=sc.translation(), no_repair=NO_REPAIR_18)


L11 = (r"a_{1} = \frac{b_{11} + a\Delta x}{b_{33} + c\Delta z} \qquad a_{4} = \frac{b_{21} + a\Delta y}{b_{33} + c\Delta z} "
       r"a_{2} = \frac{b_{12} + b\Delta x}{b_{33} + c\Delta z} \qquad a_{5} = \frac{b_{22} + b\Delta y}{b_{33} + c\Delta z} "
       r"a_{3} = \frac{(b_{13} + c\Delta x)F}{b_{33} + c\Delta z} \qquad a_{6} = \frac{(b_{23} + c\Delta y)F}{b_{33} + c\Delta z} "
       r"a_{7} = \frac{b_{31} + a\Delta z}{(b_{33} + c\Delta z)F} a_{8} = \frac{b_{32} + b\Delta z}{(b_{33} + c\Delta z)F}")
F11 = ("Matrix([a1, a2, a3, a4, a5, a6, a7, a8]) = Matrix([(b11 + a*Deltax)/(b33 + c*Deltaz), (b12 + b*Deltax)/(b33 + c*Deltaz), "
       "(b13 + c*Deltax)*F/(b33 + c*Deltaz), (b21 + a*Deltay)/(b33 + c*Deltaz), (b22 + b*Deltay)/(b33 + c*Deltaz), "
       "(b23 + c*Deltay)*F/(b33 + c*Deltaz), (b31 + a*Deltaz)/((b33 + c*Deltaz)*F), (b32 + b*Deltaz)/((b33 + c*Deltaz)*F)])")
L12 = {
    1: r"a_{1} = \frac{1 + a\Delta x}{1 + c\Delta z}",
    2: r"a_{2} = \frac{-\varphi_{3} + b\Delta x}{1 + c\Delta z}",
    3: r"a_{3} = \frac{(\varphi_{2} + c\Delta x)F}{1 + c\Delta z}",
    6: r"a_{6} = \frac{(-\varphi_{1} + c\Delta y)F}{1 + c\Delta z}",
    7: r"a_{7} = \frac{-\varphi_{2} + a\Delta z}{(1 + c\Delta z)F}",
    8: r"a_{8} = \frac{(\varphi_{1} + b\Delta z)F}{(1 + c\Delta z)F}",
}
F12 = {
    1: "a1 = (1 + a*Deltax)/(1 + c*Deltaz)",
    2: "a2 = (-varphi3 + b*Deltax)/(1 + c*Deltaz)",
    3: "a3 = (varphi2 + c*Deltax)*F/(1 + c*Deltaz)",
    6: "a6 = (-varphi1 + c*Deltay)*F/(1 + c*Deltaz)",
    7: "a7 = (-varphi2 + a*Deltaz)/((1 + c*Deltaz)*F)",
    8: "a8 = (varphi1 + b*Deltaz)*F/((1 + c*Deltaz)*F)",
}
T12_8 = ("Transcribed as printed, with the factor F in the numerator; SymPy cancels it against the F of the "
         "denominator, so the published a8 is read as (φ1 + bΔz)/(1 + cΔz), and a repair that restores a factor "
         "1/F amounts to deleting the printed numerator F.")

D_LATEX = {
    6: r"d_{6} = a_{50}h_{3}^{2} - h_{6}(h_{3}h_{2} - h_{6}a_{10})",
    5: r"d_{5} = h_{3}(h_{2}^{2} + h_{6}^{2} + h_{3}^{2} - 4a_{10}a_{50})",
    4: r"d_{4} = -h_{3}^{2}(a_{50} + 5a_{10}) + a_{10}(2h_{6}^{2} - h_{2}^{2}) - 3h_{2}h_{3}h_{6} + 4a_{10}a_{50}",
    3: r"d_{3} = 2h_{3}(h_{2}^{2} + h_{6}^{2} - h_{3}^{2} + 4a_{10}^{2})",
    2: r"d_{2} = (-h_{3}^{2} + 4a_{10}^{2})a_{50} + (6h_{3}^{2} - 4a_{10}^{2} - 2h_{2}^{2} + h_{6}^{2})a_{10} - 3h_{2}h_{3}h_{6}",
    1: r"d_{1} = h_{3}(h_{2}^{2} + h_{6}^{2} + h_{3}^{2} - 4a_{10}^{2} + 4a_{10}a_{50})",
    0: r"d_{0} = (a_{5} - a_{1})h_{3}^{2} - h_{2}(h_{2}a_{10} + h_{3}h_{6})",
}
D_PLAIN = {
    6: "a50*h3^2 - h6*(h3*h2 - h6*a10)",
    5: "h3*(h2^2 + h6^2 + h3^2 - 4*a10*a50)",
    4: "-h3^2*(a50 + 5*a10) + a10*(2*h6^2 - h2^2) - 3*h2*h3*h6 + 4*a10*a50",
    3: "2*h3*(h2^2 + h6^2 - h3^2 + 4*a10^2)",
    2: "(-h3^2 + 4*a10^2)*a50 + (6*h3^2 - 4*a10^2 - 2*h2^2 + h6^2)*a10 - 3*h2*h3*h6",
    1: "h3*(h2^2 + h6^2 + h3^2 - 4*a10^2 + 4*a10*a50)",
    0: "(a5 - a1)*h3^2 - h2*(h2*a10 + h3*h6)",
}
T15 = "The seed breaks d4 and d2 over two lines; the continuation lines (- 3h2h3h6 ...) are read as further terms."
L14 = r"d_6 \Delta x''^6 + d_5 \Delta x''^5 + d_4 \Delta x''^4 + d_3 \Delta x''^3 + d_2 \Delta x''^2 + d_1 \Delta x'' + d_0 = 0"
F14 = ("d6*Deltax''^6 + d5*Deltax''^5 + d4*Deltax''^4 + d3*Deltax''^3 + d2*Deltax''^2 + d1*Deltax'' + d0 = 0; "
       + "; ".join(f"d{k} = {D_PLAIN[k]}" for k in range(6, -1, -1)))
SIGN_NOTE = ("Judged as printed: φ in (17) has the opposite sign to (4) and (12), so (17) returns −φ, i.e. the "
             "first-order rotation I − R = (I + R)ᵀ, the inverse of I + R; the numerical example uses the same "
             "opposite sign (see th1.example.pure_parameters).")


PHI_17 = (  # key, label, printed, transcription, φ index, equation of (12) solved, transcription note, seed line
    ("phi1.1", "(17), φ1 (first form)", r"\varphi_1 = b'' - (\bar{c} + 1)a_8 \bar{r}",
     "varphi1 = b'' - (barc + 1)*a8*F", 0, 7, OCR_F, 250),
    ("phi1.2", "(17), φ1 (second form)", r"\varphi_1 = … = (\bar{c} + 1)\frac{a_6}{\bar{r}} - \Delta y''\bar{c}",
     "varphi1 = (barc + 1)*a6/F - Deltay''*barc", 0, 5, OCR_F, 250),
    ("phi2.1", "(17), φ2 (first form)", r"\varphi_2 = -a'' + (\bar{c} + 1)a_7 \bar{r}",
     "varphi2 = -a'' + (barc + 1)*a7*F", 1, 6, OCR_F, 252),
    ("phi2.2", "(17), φ2 (second form)", r"\varphi_2 = … = -(\bar{c} + 1)\frac{a_3}{\bar{r}} + \Delta x''\bar{c}",
     "varphi2 = -(barc + 1)*a3/F + Deltax''*barc", 1, 2, OCR_F, 252),
    ("phi3.1", "(17), φ3 (first form)", r"\varphi_3 = \Delta y''a'' - a_\Delta (\bar{c} + 1)",
     "varphi3 = Deltay''*a'' - a4*(barc + 1)", 2, 3,
     "The seed prints a_\\Delta (OCR); read as a_4, the pure parameter paired with φ3 in (12).", 254),
    ("phi3.2", "(17), φ3 (second form)", r"\varphi_3 = … = -\Delta x''b'' + a_2(\bar{c} + 1)",
     "varphi3 = -Deltax''*b'' + a2*(barc + 1)", 2, 1, "", 254),
)
L12_LINE = {1: 170, 2: 172, 3: 174, 6: 176, 7: 178, 8: 180}
D_LINES = {6: (207, 207), 5: (209, 209), 4: (211, 213), 3: (215, 215), 2: (217, 219), 1: (221, 221), 0: (223, 223)}

CLAIMS = [
    _claim("eq9", "(9)", r"z = \frac{F}{aX + bY + cF}", "z = F/(a*X + b*Y + c*F)", _eq9, try_latex_parser=True,
           seed_lines=(143, 145)),
    _claim("eq10", "(10)", r"X' = \frac{a_1 X + a_2 Y + a_3}{a_7 X + a_8 Y + 1} \stackrel{\triangle}{=} T_1(X, Y) "
                           r"Y' = \frac{a_4 X + a_5 Y + a_6}{a_7 X + a_8 Y + 1} \stackrel{\triangle}{=} T_2(X, Y)",
           "Matrix([X', Y']) = Matrix([(a1*X + a2*Y + a3)/(a7*X + a8*Y + 1), (a4*X + a5*Y + a6)/(a7*X + a8*Y + 1)])",
           _eq10, hypotheses=("the point lies on the plane (8) at t1",), seed_lines=(147, 152),
           transcription="The names ≜ T1(X, Y), T2(X, Y) that (10) gives the two maps are dropped."),
    _claim("eq11", "(11)", L11, F11, _eq11, seed_lines=(154, 166),
           transcription="The eight lines of (11) written as one vector a1..a8 (the seed prints them in two columns)."),
    *[_claim(f"eq12.a{i}", f"(12), a{i}", L12[i], F12[i], _eq12(i - 1), transcription=T12_8 if i == 8 else "",
             finding=F_A8 if i == 8 else None, seed_lines=(L12_LINE[i], L12_LINE[i]),
             try_latex_parser=True, hypotheses=("rigid motion, R + I the rotation to first order in θ",))
      for i in (1, 2, 3, 6, 7, 8)],
    Claim(id="th1.eq12.lost", source=SOURCE, label="(12), lines a4, a5", section=SECTION,
          latex=r"We now specialize to the case of a rigid planar patch. Then Eqs. (11) become … (12)", formula=None,
          seed_lines=(168, 182),
          target=lambda: PropertyTarget(missing="the printed lines a4, a5 of (12) (the seed goes from a3 to a6); the "
                                                "derivation gives a4 = (φ3 + aΔy)/(1 + cΔz), a5 = (1 + bΔy)/(1 + cΔz)",
                                        check_target="th1.eq12.a1")),
    _claim("eq12.first_order", "(12), small-angle form",
           r"(R+I), where I is a 3x3 unit matrix, is the rotation matrix … We now specialize to the case of a rigid "
           r"planar patch. Then Eqs. (11) become", None, lambda: PropertyTarget(check=chk.first_order_check),
           seed_lines=(128, 168), finding=F_SMALL_ROTATION,
           composed="the sentence after (6) with the one that introduces (12)",
           notes="(12) is (11) with B = I + R, exact only to first order in θ; the check measures the error. The "
                 "claims (12)-(17) are judged on that first-order model, the model the paper uses."),
    _claim("eq13", "(13)",
           r"It is obvious first of all from looking at the right-hand sides of Eqs. (12) that  $\Delta z$  is a scale "
           r"factor which cannot be determined; \mathbf{a''} \stackrel{\triangle}{=} \mathbf{a} \triangle \mathbf{z} "
           r"\qquad \mathbf{b''} = \mathbf{b} \triangle \mathbf{z} \qquad \overline{\mathbf{c}} \stackrel{\triangle}{=} "
           r"\mathbf{c} \triangle \mathbf{z}; \Delta \mathbf{x''} \stackrel{\triangle}{=} \frac{\Delta \mathbf{x}}"
           r"{\Delta \mathbf{z}} \qquad \Delta \mathbf{y''} \stackrel{\triangle}{=} \frac{\Delta \mathbf{y}}"
           r"{\Delta \mathbf{z}}; Thus we have 8 nonlinear equations with 8 unknowns.",
           None, lambda: PropertyTarget(check=chk.scale_check), seed_lines=(186, 198),
           composed="the sentence before (13), (13), and the count of equations after it",
           transcription="The seed prints Δ in a'', b'', c̄ of (13) as \\triangle (OCR) and the symbols in bold; read "
                         "as a'' = aΔz, b'' = bΔz, c̄ = cΔz.",
           notes="Statement checked: Δz is a scale that cannot be determined, and (12) becomes 8 equations in the 8 unknowns "
                 "φ1, φ2, φ3, Δx'', Δy'', a'', b'', c̄ (with a non-singular Jacobian, so isolated solutions)."),
    _claim("sec3.not_unique", "III, after (13)",
           "This, however, does not mean that the solution is necessarily unique. In fact, it turns out it is not.",
           None, lambda: PropertyTarget(check=chk.not_unique_check), seed_lines=(198, 198)),
    _claim("eq16", "(16)", r"h_{2} = a_{2} + a_{4}; h_{3} = \frac{a_{3}}{F} + a_{7}F; h_{6} = \frac{a_{6}}{F} + a_{8}F; "
                           r"a_{10} = a_{1} - 1; a_{50} = a_{5} - 1",
           None, lambda: PropertyTarget(check=chk.h_check), seed_lines=(229, 238),
           notes="Statement checked: eliminating φ1, φ2, φ3 from (12) leaves the pure parameters only in these combinations."),
    _claim("eq14", "(14)", L14, F14, _sextic, transcription=T15, seed_lines=(200, 225), finding=F_D4,
           composed="(14) with the coefficients d0..d6 of (15) substituted (the printed d4 included)",
           notes="(16) is used through the symbols h2, h3, h6, a10, a50 (checked in th1.eq16)."),
    *[_claim(f"eq15.d{k}", f"(15), d{k}", D_LATEX[k], f"d{k} = {D_PLAIN[k]}", _coefficient(k),
             transcription=T15 if k in (4, 2) else "", seed_lines=D_LINES[k], finding=F_D4 if k == 4 else None)
      for k in range(6, -1, -1)],
    _claim("eq17.dy", "(17), Δy''",
           r"\Delta y'' = \frac{-h_6 \Delta x''^3 + h_2 \Delta x''^2 - h_6 \Delta x'' + h_2}{-h_3 \Delta x''^2 + 2a_{10} \Delta x'' + h_3}",
           "Deltay'' = (-h6*Deltax''^3 + h2*Deltax''^2 - h6*Deltax'' + h2)/(-h3*Deltax''^2 + 2*a10*Deltax'' + h3)",
           _unknown(p.dypp, lambda: p.back_substitution_chain()[p.dypp]), seed_lines=(240, 242)),
    _claim("eq17.cbar.1", "(17), c̄ (first form)", r"\bar{c} = \frac{h_3 \Delta x'' - a_{10}}{\Delta x''^2 - h_3 \Delta x'' + a_1}",
           "barc = (h3*Deltax'' - a10)/(Deltax''^2 - h3*Deltax'' + a1)",
           _unknown(p.cbar, lambda: p.back_substitution_chain()[p.cbar]), seed_lines=(244, 244)),
    _claim("eq17.cbar.2", "(17), c̄ (second form)",
           r"\bar{c} = … = \frac{h_6 \Delta y'' - a_{50}}{\Delta y''^2 - h_6 \Delta y'' + a_5}",
           "barc = (h6*Deltay'' - a50)/(Deltay''^2 - h6*Deltay'' + a5)",
           _unknown(p.cbar, lambda: p.solve_step("cbar_y", p.cbar)), seed_lines=(244, 244)),
    _claim("eq17.b", "(17), b''", r"b'' = \bar{c} (h_6 - \Delta y'') + h_6", "b'' = barc*(h6 - Deltay'') + h6",
           _unknown(p.bpp, lambda: p.back_substitution_chain()[p.bpp]), seed_lines=(246, 246)),
    _claim("eq17.a", "(17), a''", r"a'' = \bar{c} (h_3 - \Delta x'') + h_3", "a'' = barc*(h3 - Deltax'') + h3",
           _unknown(p.app, lambda: p.back_substitution_chain()[p.app]), seed_lines=(248, 248)),
    *[_claim(f"eq17.{key}", label, latex, formula, _unknown(p.phi[i], lambda i=i, eq=eq: p.solve_equation(eq, p.phi[i])),
             transcription=tr, notes=SIGN_NOTE, finding=F_PHI_SIGN, seed_lines=(line, line))
      for key, label, latex, formula, i, eq, tr, line in PHI_17],
]

_T18 = ("The seed prints the unknown of the last line of (18) as c; the unknowns of (13) have c̄ there, so it is "
        "read as c̄ (a further slip restored: the wrong 1 + c̄ of (18) makes the claim a discrepancy either way).")
CLAIMS_18 = [  # key, label, unknown, printed, transcription, transcription note, seed line
    ("dx", "Δx''", p.dxpp, r"\Delta x'' = \frac{a_1(a_1a_8F - a_1 + 1) + (a_1a_8 - a_2a_7)F}{a_7F(a_1a_8F - a_1 + 1)}",
     "Deltax'' = (a1*(a1*a8*F - a1 + 1) + (a1*a8 - a2*a7)*F)/(a7*F*(a1*a8*F - a1 + 1))", "", 279),
    ("dy", "Δy''", p.dypp, r"\Delta y'' = \frac{a_3(a_5a_7F - a_5 + 1) + (a_5a_7 - a_4a_8)F}{a_8F(a_5a_7F - a_5 + 1)}",
     "Deltay'' = (a3*(a5*a7*F - a5 + 1) + (a5*a7 - a4*a8)*F)/(a8*F*(a5*a7*F - a5 + 1))", "", 281),
    ("a.1", "a'' (first form)", p.app, r"a'' = \frac{(a_5a_7F - a_5 + 1)a_7}{a_5a_7 - a_4a_8}",
     "a'' = (a5*a7*F - a5 + 1)*a7/(a5*a7 - a4*a8)", "", 283),
    ("a.2", "a'' (second form)", p.app, r"a'' = … = \frac{(a_1a_8F - a_1 + 1)a_7}{a_1a_8 - a_2a_7}",
     "a'' = (a1*a8*F - a1 + 1)*a7/(a1*a8 - a2*a7)", "", 283),
    ("b.1", "b'' (first form)", p.bpp, r"b'' = \frac{(a_5a_7F - a_5 + 1)a_8}{a_5a_7 - a_4a_8}",
     "b'' = (a5*a7*F - a5 + 1)*a8/(a5*a7 - a4*a8)", "", 285),
    ("b.2", "b'' (second form)", p.bpp, r"b'' = … = \frac{(a_1a_8F - a_1 + 1)a_8}{a_1a_8 - a_2a_7}",
     "b'' = (a1*a8*F - a1 + 1)*a8/(a1*a8 - a2*a7)", "", 285),
    ("c.1", "c̄ (first form)", p.cbar, r"c = \frac{a_2a_7F - a_1 + 1}{(a_1a_2 - a_7a_2)F}",
     "barc = (a2*a7*F - a1 + 1)/((a1*a2 - a7*a2)*F)", _T18, 287),
    ("c.2", "c̄ (second form)", p.cbar, r"c = … = \frac{a_4a_8F - a_5 + 1}{(a_5a_7 - a_3a_4)F}",
     "barc = (a4*a8*F - a5 + 1)/((a5*a7 - a3*a4)*F)", _T18, 287),
]
CLAIMS += [_claim(f"eq18.{key}", f"(18), {label}", latex, formula, _translation(sym), transcription=tr,
                  hypotheses=("pure translation: φ1 = φ2 = φ3 = 0",), finding=F_EQ18, seed_lines=(line, line))
           for key, label, sym, latex, formula, tr, line in CLAIMS_18]
