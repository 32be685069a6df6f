"""Part I, Section III: the root count of (14) and the numerical example after (17).

Derivations: :mod:`eqaudit.derivations.th1.roots` (root statistics, the swap
symmetry) and :mod:`eqaudit.derivations.th1.example` (both reproductions).
"""
from __future__ import annotations

from eqaudit import Claim, PropertyTarget
from eqaudit.derivations.th1 import checks as chk, elimination as p, example as ex, roots as rt
from eqaudit.formula import Namespace, parse
from .findings import F_EX_A4, F_EX_SOL2, F_EX_TABLE
from .section3 import D_PLAIN

SOURCE = "001_0e42c9827a20e409.txt"
SECTION = "III. Motion of planar patches"


def printed_coefficients() -> list:
    """d0..d6 of (15) as printed (transcriptions of section3), in h2, h3, h6, a10, a50, a1, a5."""
    ns = Namespace((p.h2, p.h3, p.h6, p.a10, p.a50, p.a1, p.a5, p.dxpp))
    return [parse(f"Deltax'' = {D_PLAIN[k]}", ns)[0].rhs for k in range(7)]


def _claim(key, label, latex, check, **kw):
    return Claim(id=f"th1.{key}", source=SOURCE, label=label, section=SECTION, latex=latex, formula=None,
                 target=lambda: PropertyTarget(check=check), try_latex_parser=False, **kw)


PRINTED_14 = ("Eq. (14) is judged with (15)'s coefficients as printed (a symbol defined earlier means what its "
              "definition prints), so it inherits the d4 misprint; the details give the derived sextic's result, which "
              "the example's own numbers follow (th1.example.solution1). The example's claims are values of the "
              "motion, judged against the motion itself, not statements about Eq. (14).")

A_TABLE = r"a_1 = .976; a_2 = .058; a_3 = .059; a_4 = .027; a_5 = .976; a_6 = .059; a_7 = .047; a_8 = .047"

CLAIMS = [
    _claim("sec3.two_real_roots", "after (17)",
           "For all the numerical examples we have tried, only two real roots are found for Eq. (14).",
           lambda: rt.two_real_roots_check(printed_coefficients()), seed_lines=(256, 256),
           hypotheses=("first-order rigid model (12); random admissible motions and planes",),
           inherited_from="th1.eq15.d4", notes=PRINTED_14),
    _claim("sec3.root_solutions", "after (17)",
           "Since Eq. (14) is a sixth-order polynomial equation, we can have potentially 6 real roots which give us 6 "
           "solutions for the motion parameters.", lambda: chk.solutions_from_roots_check(printed_coefficients()),
           seed_lines=(256, 256), inherited_from="th1.eq15.d4", notes=PRINTED_14),
    _claim("example.pure_parameters", "example, a_i", A_TABLE, ex.pure_parameters_check, seed_lines=(258, 261),
           finding=F_EX_A4,
           notes="Checked against Solution 1 pushed forward through (12); F = 1 is inferred (not printed)."),
    _claim("example.table", "example, input", "One such numerical example follows:; " + A_TABLE, ex.table_check,
           seed_lines=(256, 261), finding=F_EX_TABLE, composed="the sentence that introduces the example and its table",
           notes="The table as the example's input: its real roots against Solutions 1 and 2. Its a4 = .027 is "
                 "restored to .026 (a further slip, th1.example.pure_parameters' finding th1.example-a4), so that the "
                 "verdict is on the precision alone; the roots of the table exactly as printed are given too."),
    _claim("example.solution1", "example, Solution 1",
           r"\Delta x = .9; \Delta y = .9; \Delta z = 1; \theta = 1^{\circ}; n_{1} = \cos 90^{\circ}; "
           r"n_{2} = \cos 90^{\circ}; n_{3} = \cos 0^{\circ}; a/A = \cos 60^{\circ}; b/A = \cos 60^{\circ}; "
           r"c/A = \cos 45^{\circ}; A = \sqrt{a^{2} + b^{2} + c^{2}} = 1/10",
           lambda: ex.solution1_check(printed_coefficients()), seed_lines=(263, 268), inherited_from="th1.eq17.phi3.1",
           transcription="The seed prints 'Solution 1 - Δx = .9' across two lines; '1 -' is the solution's number."),
    _claim("example.solution2", "example, Solution 2",
           r"\Delta x = .707; \Delta y = .707; \Delta z = 1; \theta = 1.59^{\circ}; n_{1} = \cos 58.4^{\circ}; "
           r"n_{2} = \cos 121.6^{\circ}; n_{3} = \cos 47; a/A = \cos 56.2^{\circ}; b/A = \cos 56.2^{\circ}; "
           r"c/A = \cos 51.8^{\circ}; A = \sqrt{a^{2} + b^{2} + c^{2}} = 1/8.74",
           ex.solution2_check, seed_lines=(270, 273), finding=F_EX_SOL2,
           transcription="The seed prints n_3 = cos 47 without a degree sign; read as 47° (a lost decimal, e.g. "
                         "47.9°, would change the n3 finding), a further slip restored since θ = 1.59° already makes "
                         "the claim a discrepancy."),
]
