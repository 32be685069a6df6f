"""Root causes behind the discrepancies of Tsai & Huang, Part I: one :class:`Finding` each.

The evidence for each is asserted independently in ``tests/claims/test_th1_findings.py``.
"""
from __future__ import annotations

from eqaudit import Finding

F_EQ1 = Finding(
    "th1.eq1-case", "The seed prints (1) as X = F X/z (object and image coordinates in the same capital letters); "
                    "read with the object coordinates x, y, z of the text, X = F x/z holds.", "transcription")
F_A8 = Finding(
    "th1.eq12-a8", "(12) prints a8 with a factor F in the numerator as well as the denominator; (11) and the model "
                   "give a8 = (φ1 + bΔz)/((1 + cΔz)F): delete the numerator F.", "misprint")
F_D4 = Finding(
    "th1.eq15-d4", "The last term of d4 in (15) is printed 4a10a50; the elimination gives 4a10²a50 (the numerical "
                   "example was computed with the correct term), so the sextic (14) as printed is wrong too.",
    "misprint")
F_PHI_SIGN = Finding(
    "th1.eq17-phi-sign", "(17) gives φ1, φ2, φ3 with the opposite sign to (4) and (12): a reader who uses (17) gets "
                         "−φ, i.e. I − R = (I + R)ᵀ, the inverse of the rotation I + R (to first order); flip the "
                         "sign of each right-hand side. The numerical example follows (17): by (12) its Solution 1 "
                         "(1° about +z) has a2 = .026, a4 = .058, the printed a2 and a4 exchanged, so in the model "
                         "(4) the example's table is a rotation about -z and its solutions' axes are reversed. The "
                         "sign is the same in all six forms and in the example: an error of convention, not a slip.",
                         "error")
F_EQ18 = Finding(
    "th1.eq18-k", "The pure-translation formulas (18) are built on a wrong 1 + c̄ = (a1a8F − a1 + 1)/((a1a8 − a2a7)F) "
                  "(resp. (a5a7F − a5 + 1)/((a5a7 − a4a8)F)); (12) with φ = 0 gives 1 + c̄ = a8/(a1a8 − a2a7) = "
                  "a7/(a5a7 − a4a8), hence Δx'' = a2/(F a8), Δy'' = a4/(F a7), a'' = F a7 a8/(a1a8 − a2a7), "
                  "b'' = F a8²/(a1a8 − a2a7). a'' and b'' follow exactly from the wrong value; c̄ (a2, a3 printed for "
                  "a8), Δx'' (a sign) and Δy'' (a3 for a5 and a sign) carry further slips.", "error")
F_EX_A4 = Finding(
    "th1.example-a4", "In the example's table a4 is printed .027; Solution 1's a4 is 0.02573 (with the φ of (17)), "
                      "which rounds to .026.", "misprint")
F_EX_TABLE = Finding(
    "th1.example-precision", "The example's a_i are printed to three decimals, too few to determine its solutions: "
                             "even with a4 corrected to .026 (th1.example-a4) the sextic's real roots are Δx'' = "
                             "0.711, 0.895, not 0.707, 0.9 (0.758, 0.841 from the table as printed), and moving the "
                             "a_i within their rounding moves a root over about 0.16.",
    "hidden_assumption", assumption="the a_i to more digits than the three printed (Solution 1's unrounded values)")
F_EX_SOL2 = Finding(
    "th1.example-solution2", "Solution 2 of the example prints θ = 1.59°; the second solution of Solution 1's "
                             "a_i has θ = 1.49° (and n3 = cos 47.9°, printed 'cos 47' without decimals or degree "
                             "sign); every other printed value agrees in the example's own convention, (17)'s "
                             "(th1.eq17-phi-sign reverses the axis in the model's).", "misprint")
F_GROUP = Finding(
    "th1.sec4-group", "G (the maps (10) for all a in R⁸) is not a group: T_a∘T_b can leave the form (10) and a with "
                      "det M = 0 has no inverse; the axioms hold only locally, near the identity.",
    "hidden_assumption", assumption="a restricted to a neighbourhood of e = (1, 0, 0, 0, 1, 0, 0, 0) (a local Lie "
                                    "group, an open piece of PGL(3, R))")
F_EQ24 = Finding(
    "th1.eq24-composition", "(24) is not the composition (22) in its stated order: it needs exp(−λ7X7), exp(−λ8X8) "
                            "(a7 = −λ7 to first order, against (19)-(20)) and one of 12 other orders of the factors.",
    "error")
F_SMALL_ROTATION = Finding(
    "th1.small-rotation", "'(R+I) … is the rotation matrix' and hence (12) hold only to first order in θ: I + R is "
                          "not orthogonal (det = 1 + θ²), and the a_i of (12) differ from the exact rotation's by "
                          "O(θ²) (1e-2 at 10°).", "hidden_assumption",
    assumption="a small rotation angle θ (first order in θ), which Part I does not state (Part II does)")
F_EQ25 = Finding(
    "th1.eq25-first-order", "(25) Δf = Σ β_i X_i f is printed as an equality; it is the first-order term of "
                            "f(T(X, Y; e + β)) − f(X, Y) only (the remainder is O(|β|²)).", "hidden_assumption",
    assumption="β = a − e small (first order in β)")
