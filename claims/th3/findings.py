"""Part III's findings: one per root cause (Tsai & Huang, Part III, seed 001)."""
from __future__ import annotations

from eqaudit import Finding

A9 = Finding("th3.a9", "(3) prints a_9 in the denominator of Y' where a_8 belongs (A has no a_9; (5)-(7) use a_8).",
             "misprint")

COFACTORS = Finding("th3.lemma1-cofactors",
                    "The three cofactors of Lemma I's proof are not the determinants of the printed 5x5 minor (the "
                    "true ones have degree 5 in the image coordinates, the printed ones degree 3); Lemma I's det(D) "
                    "itself is right.", "error")

PRIMES = Finding("th3.primes",
                 "The seed loses or misrenders primes: the left sides of (15) and of the first line after (28) lose "
                 "theirs (and R_0), reading x = k A x and x_n = k A R_0 x_n; (16) prints z'_i as z_i^2, reading "
                 "z_i^2/z_i k_0 = z_i k_0; (67) and (69) print x_n'^2 as x_n^{12} (x_n''^2 as x_n^{112}). With "
                 "x'_i, R_0 x'_n and x'_n restored, and (16) read as z'_i/(z_i k_0) (its linear fraction's "
                 "denominator z_i k_0; as z'_i/z_i · k_0 it still fails), all hold.", "transcription")

LAMBDA_AS_A = Finding("th3.eq82-lambda",
                      "(82) prints the SVD brackets as (U_23 A_23 V_23^T)(U_21 A_21 V_21^T)^{-1}: with the "
                      "pure-parameter matrices A inside, the chain says A = U A V^T, false on the random three views "
                      "drawn; with the singular values Λ_23, Λ_21 of (42), as (83) prints them, it holds.",
                      "transcription")

XY_CASE = Finding("th3.case", "The seed's text confuses the case of x and X: the line after (15) prints "
                  "z'_i = k_0(a_7 X_i + a_8 Y_i + z_i) with X_i, Y_i for the object coordinates x_i, y_i (the next line "
                  "substitutes x_i = z_i X_i), and (21) prints x_0, y_0 for the image coordinates X_0, Y_0 (the line before "
                  "it has X_0, Y_0); read so, both hold.", "transcription")

S_EXPONENT = Finding("th3.eq22-exponent", "(22) defines s = (X_0² + Y_0² + 1)^{1/2}; the unit column R03 = s(X_0, Y_0, 1) "
                     "needs the exponent −1/2 (as (21) has it).", "misprint")

X0_PRIMED = Finding("th3.eq25-26-primes", "(25)-(26) print the denominator s[X'_0 Y'_0 1]J''; the camera rotation R_0 "
                    "is the same at t_2, so it is s[X_0 Y_0 1]J'' (unprimed), as in (23)-(24).", "misprint")

NORMALISED = Finding("th3.a33-normalisation",
                     "The pure-parameter matrices are normalised to (A)_33 = 1 by (4), but (29)-(30) and (35)-(37) equate "
                     "them with products and inverses that are not: A_n = R_0^T A R_0, A_12 = A_21^{-1}, k_12 = k_21^{-1}, "
                     "A_13 = A_23 A_12 and k_13 = k_23 k_12 hold only up to the varying (3,3) factor (the products "
                     "k A are right); the uniqueness conclusions are unaffected.", "error")

BPDP = Finding("th3.III2-BpDp", "III.2 defines G' as the intersection of A'D' and B'D', two lines through D' that meet at "
               "D', and says it coincides with none of A'..D'; G = AD ∩ BC gives B'C' for B'D'.", "misprint")

AGC = Finding("th3.III2-AGC", "III.2 fixes E' for E on AD by 'the three points A, G, C, which are colinear with E'; A, G "
              "and E lie on AD, and C does not (no three of A..D are collinear): A, G, D.", "misprint")

NOT_PARALLEL = Finding("th3.III2-parallel", "III.2's 'Obviously, A'D' is also not parallel to B'C'' is false: when the "
                       "intersection G of AD and BC is imaged at infinity at t2 (its object point on the camera's "
                       "focal plane), A'D' and B'C' are parallel although A..D are in front; the construction of G' "
                       "then needs another pairing of the four points.", "error")

A21_INVERSE = Finding("th3.eq34-inverse", "(34) prints k_21^{-1} A_21 x' = x; inverting (32) gives k_21^{-1} A_21^{-1} x' = x.",
                      "misprint")

Z_PRIMED = Finding("th3.eq41-z", "(41) prints the t1 point as (x', y', z''); it is (x', y', z').", "misprint")

THREE_VIEWS = Finding("th3.three-views",
                      "Section IV's result (four correspondences in three views give a unique motion) is false: "
                      "both plane orientations are common to the two motions, and two solutions remain, in the two "
                      "families where the normals' bisectors agree: V23 = V21 up to signs with δ' = δ (views 1 and 3 "
                      "sharing the centre are such, with Λ23 ∝ Λ21, but Λ23 need not be), and V23 = V21 with columns "
                      "1 and 3 interchanged with δ' = 1/δ. The proof fails on exactly these: step (i), both orientations "
                      "common ⇒ V21 = V23 diag(±1), misses the second (w, w' fix the unit normals only up to independent "
                      "signs); step (ii), Λ21 = g Λ23, fails on the first where Λ23 is not ∝ Λ21 (th3.circle-centres); "
                      "and step (iii)'s contradiction is none where views 1 and 3 share the centre (Λ13 ∝ I makes "
                      "t1 -> t3 a pure rotation, Part II's Theorem III, which says nothing about the plane).",
                      "error")

MULTIPLE = Finding("th3.multiple-singular-values", "After (44)-(45): 'if any equality sign holds the solution is unique "
                   "by Theorem I' holds for λ1 = λ2 != λ3 only; with λ1 = λ2 = λ3 (Theorem III, Δ21 = 0) every plane "
                   "fits the motion t2 -> t1 and both solutions of t2 -> t3 remain.", "error")

V23_LOST = Finding("th3.eq64-65-V23", "(64)-(65) (and the line before (64)) print [s_1 x_n, s_2 y_n, s_3 z_n]^T = "
                   "[x, y, z]^T; with (60), (61) the right side is V23^T [x, y, z]^T (as the text after them says: the "
                   "systems are obtained by rotating with V23).", "misprint")

CENTRES = Finding("th3.circle-centres", "Step (ii)'s geometry after (69) is wrong: the circles a fixed plane cuts from the "
                  "ellipsoids (66) all have one centre, Q^{-1}n/(n^T Q^{-1}n), whatever d_1, so it does not approach the "
                  "z_n axis as d_1 grows, and circles of (66) and (68) with a common centre exist only when the two fixed "
                  "centres coincide. Where both orientations are common and (60) holds (V23 = V21 up to signs, δ' = δ) "
                  "they do not unless Λ23 ∝ Λ21, so step (ii), Λ21 = g Λ23, is not proved, and is false there.",
                  "error")

K_DROPPED = Finding("th3.eq71-72-k", "(71)-(72) substitute (70) into (66), (68) but drop the factors k_21², k_23² of "
                    "(66), (68) (the right sides are d_1/k_21², d_2/k_23²); (73)-(80) only change g by k_23/k_21, so "
                    "Λ21 ∝ Λ23 still follows.", "misprint")

CITES_78 = Finding("th3.eq73-cites-78", "The step to λ1^(2,1) = g λ1^(2,3) says 'Substituting (78) into (73)'; (78) is "
                   "about λ2, which (73) does not contain; (77) λ3^(2,1) = g λ3^(2,3) gives the display.", "misprint")

LAMBDA2_SIGN = Finding("th3.eq78-sign", "(78) prints −λ_2^(2,1) = g λ_2^(2,3); (75) with g > 0 and non-negative singular "
                       "values gives λ_2^(2,1) = g λ_2^(2,3).", "misprint")

U23_LAST = Finding("th3.eq83-U21", "(83)'s first line ends in U_21^T, as (82) gives; the following lines end in U_23^T, which "
                   "is wrong unless U_21 = U_23 (the conclusion Λ13 = g^{-1} I is unaffected).", "misprint")

W_IN_48 = Finding("th3.eq48-w", "(48) prints the first t2 -> t3 normal as w V23 (δ', 0, 1), with the constant w that "
                  "makes (46)-(47)'s direction cosines unit; |w V23 (δ', 0, 1)| = (1 + δ'²)^½ / (1 + δ²)^½ is not 1 unless "
                  "δ' = δ. (49) and the sentence after it give the second constant, w': a lost prime.",
                  "transcription")

W_PRIMED = Finding("th3.w-after-61", "After (61) the t2 -> t1 normals in the V21 frame are printed "
                   "V21^T w V21 (±δ, 0, 1) = w' (±δ, 0, 1); V21^T V21 = I gives w, not w' (which belongs to t2 -> t3).",
                   "misprint")
