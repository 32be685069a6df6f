"""Root causes behind the discrepancies of Li, Zang, Klette: one :class:`Finding` each.

The evidence for each is asserted independently in ``tests/claims/test_lzk_findings.py``.
"""
from __future__ import annotations

from eqaudit import Finding

F_SENSOR = Finding(
    "lzk.sensor-inversion", "The four inversions of the sensor display (x_{v_i}, y_{v_i}, i = 1, 2) subtract the "
                            "image centre c_x, c_y (pixels) from x_i d'_x, y_i d_y (sensor units): the display gives "
                            "x_v = (x_i − c_x) d'_x/s_x and y_v = (y_i − c_y) d_y.", "error")
F_HYP4 = Finding(
    "lzk.theorem2.1-hyp4", "The last condition of Theorem 2.1 (Appendix A's 'third condition') prints a'_1 + a'_3 − k'²(a''_1 + a''_3) ≠ 0, where "
                           "a'' is never defined (each exponent 2 became a prime); reconstructed from Appendix A as "
                           "a_1² + a_3² − k'²(a'_1² + a'_3²) ≠ 0, the leading coefficient the proof divides by.",
    "transcription")
F_B3 = Finding(
    "lzk.b3-index", "b_3 prints r_8 T_z; the third row of −Rᵀ T − T_c is −(r_3 T_x + r_6 T_y + r_9 T_z + Z_c): "
                    "replace r_8 by r_9.", "misprint")
F_EQ21 = Finding(
    "lzk.eq21-row3", "The third row of (21) prints a_1' Z_1' + b_1', with Z'_1 defined nowhere; reconstructed as "
                     "a_3' Z'_k + b_3', the third row of a' Z'_k + b' that (26) uses.", "transcription")
F_CITES_10 = Finding(
    "lzk.eq28-cites-10", "Appendix A derives (28) 'from equation (10)', Section 3's z_1; (28) is the X row of (20) ((24) "
                         "with the sides exchanged): one digit repairs it, (20) for (10).", "misprint")
F_CITES_24 = Finding(
    "lzk.eq29-cites-24", "Appendix A derives (29) 'from equation (24)', the X row of (20); (29) is its Z row ((26) with "
                         "the sides exchanged): one digit repairs it, (20) or (26) for (24).", "misprint")
F_SIDES_31 = Finding(
    "lzk.eq31-sides", "Appendix A expands 'the left hand side of equation (31)' into (31) and 'the right hand side of (31)' "
                      "into (32); (31) is an expression with no sides, and both are the sides of (30): (30) for (31).",
    "misprint")
F_EQ13 = Finding(
    "lzk.eq13-b3", "(13) states z_1 = (c_1 − c_1 cos θ + c_2 sin θ)/(a_1 b_3 − a_3 b_1 cos θ + a_3 b_2 sin θ): the "
                   "factor b_3 of (10) is lost from the numerator (the equation between the two fractions still "
                   "holds, b_3 cancels); (17) repeats it.", "misprint")
F_EQ18 = Finding(
    "lzk.eq18-x2-sign", "The x² coefficient of the cubic (18) prints −2a_3(b_1c_1 − b_2c_2); the elimination gives "
                        "−2a_3(b_1c_1 + b_2c_2). The f of (19) repeats it.", "misprint")
F_RADICAL = Finding(
    "lzk.eq19-radical", "The seed sets ∓b/2 inside the square roots of (19): read so, the root formula is wrong "
                        "(for x³ − 8 it gives 0.135, not 2); read with ∓b/2 outside, as in Cardano's formula, it "
                        "returns the real root of the cubic.", "transcription")
