"""The root causes behind Part II's discrepancies, one :class:`~eqaudit.claim.Finding` each."""
from __future__ import annotations

from eqaudit import Finding

A6_SIGN = Finding(
    "th2.a6-sign", "(6) prints +n1 sinθ in a6's numerator; the (2,3) entry of R in (5) has -n1 sinθ.", "misprint")

SAME_FACE = Finding(
    "th2.same-face",
    "Theorems I and III (and the proof step from (68)) miss the motions with Δ = -2 R n/|n|^2 (det A < 0): three equal "
    "singular values with Δ != 0 and R = λ1^{-1} A (I - 2 n n^T/|n|^2), not λ1^{-1} A; there the camera sees the patch "
    "from behind at t2.",
    "hidden_assumption",
    assumption="the camera sees the same face of the patch at t1 and t2, i.e. det(R + Δ n^T) = 1 + n·R^TΔ > 0 "
               "(det A > 0 when k > 0)")

K_POSITIVE = Finding(
    "th2.k-positive",
    "The proof of k > 0 reads z' = k z at x = y = 0, which needs the patch's point on the optical axis to be in front "
    "of the camera at t1 and t2; with four points in front but that point behind, k < 0 and Theorems I-II miss the "
    "true motion.",
    "hidden_assumption",
    assumption="the point of the patch on the optical axis (x = y = 0) is in front of the camera at t1 and t2")

LONGEST_AXIS = Finding(
    "th2.circle-longest-axis",
    "Theorem I's proof says the plane must be perpendicular to 'the major axis (the longest one)' of the ellipsoid (18); "
    "the circular sections are perpendicular to the axis of distinct length, z_n (semi-axis √d/(kλ3)), which is the "
    "longest only if λ3 < λ1 = λ2. Theorem I admits λ3 > λ1 (e.g. R = I, Δ = (0, 0, 1), plane z = 1: A = diag(1/2, "
    "1/2, 1)); there it is the shortest. The conclusion, one orientation, holds.",
    "error")

FRAME_TRANSPOSED = Finding(
    "th2.frame-transposed", "The proof of (30) writes R' = U R V^T; (23) defines R' = U^T R V (both transposes moved); "
    "det R' = det U det V holds either way.", "misprint")

EQ54_SIGN = Finding(
    "th2.eq54-sign", "(54) prints δ(α + sλ3/λ2) = β; (50) and (51) give δ(sλ3/λ2 - α) = β, which (with (53)) "
    "gives the printed α.", "misprint")

EQ59_W = Finding(
    "th2.eq59-w",
    "The display before (59) writes h R (a, b, c) as h U R' V^T V (δ, 0, 1), dropping (41)'s w: with (41) and (56), "
    "(58) gives (-β, 0, λ3/λ2 - sα) = w²h R' (δ, 0, 1), so (59) and (60), and (61), (62) solved from them, carry wh "
    "where w²h belongs (h is fixed by (58)). The conclusion, which involves only that product, is unaffected.",
    "misprint")

U_INDEX = Finding(
    "th2.eq52-U1", "The proof that s is unique says 'when U_1 changes its sign, V_i will also, where i = 1, 2, 3'; "
    "A V_i = λ_i U_i ties each V_i to its own U_i, so flipping U_1 flips V_1 only. With U_i (the seed's 1 for i) it "
    "holds, and so does s = det U det V = sgn det A.", "transcription")

EQ63_LAMBDA = Finding(
    "th2.eq63-lambda", "The left side of (63) substituted has λ3/λ2 where (61) gives λ1/λ2 (the text's conclusion "
    "λ1 = -sλ3 needs λ1).", "misprint")

FRAMES_MIXED = Finding(
    "th2.frames-mixed",
    "(65)-(66) take R' = U^T R V and Δ' = U^T Δ of (23)-(24) as the motion in the (x_n, y_n, z_n) space, but "
    "x_n = V^T x (11)-(12) makes it V^T R V and V^T Δ; (67), which follows from them, fails whenever Δ != 0.",
    "error")

PRIMES = Finding(
    "th2.primes",
    "The seed loses or misrenders primes in the proofs: (17) prints x_n'^2 as x_n^{12}, and (68) prints its first "
    "group unprimed, (k²λ1² - 1)(x_n² + y_n² + z_n²), and Δx'^2 as Δx^2, where (64) and (67) give "
    "(k²λ1² - 1)(x'_n² + y'_n² + z'_n²) and Δx'^2. With the primes restored both hold.",
    "transcription")
