/* The structure-of-arrays kernels of the batch path, compiled once per instruction set with
 * -DEQ_ISA_NAME=<variant> and the flags of codegen/simd.py (only the instruction set differs:
 * the same operations in the same order, no contraction, so every variant returns the same
 * bits).  Lane l of an array x[k][EQ_SIMD_W] is instance l of the block; every loop runs over
 * the lanes with no branch (selects only), so the compiler turns it into vector instructions.
 * The dispatch, the lane flags and the scalar fallbacks are in eqaudit_solvers.c. */

#if defined(__FAST_MATH__) || defined(__ASSOCIATIVE_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "eqaudit_batch.c needs IEEE 754 arithmetic (NaN tests): compile it without -ffast-math, -ffinite-math-only and -fassociative-math"
#endif
#ifndef EQ_ISA_NAME
#error "eqaudit_batch.c is compiled once per variant with -DEQ_ISA_NAME=portable, avx2 or avx512"
#endif
#define EQ_SOA__(f, isa) f##_##isa
#define EQ_SOA_(f, isa) EQ_SOA__(f, isa)
#define EQ_SOA(f) EQ_SOA_(f, EQ_ISA_NAME) /* eq_svd3_soa -> eq_svd3_soa_avx2 */

/* The SVD of EQ_SIMD_W matrices (A: row-major 3x3 each, stride doubles apart) in EQ_SIMD_SWEEPS fixed
 * cyclic Jacobi sweeps on the Gram matrix A^T A, sorted, then U from A V by Gram-Schmidt and a
 * cross product (as eq_svd3).  ok[l] = 0 where the lane must take eq_svd3 instead: a non-finite
 * entry, max |A| outside [2^-100, 2^100] (eq_svd3 prescales those), the sweeps not converged
 * (|g_pq| > EQ_EPS sqrt(g_pp g_qq), eq_svd3's own test), sv3 <= EQ_SIMD_RANK_RTOL sv1 (rank
 * <= 1 and the small singular values that eq_svd3 orthogonalises by one-sided Jacobi), or the
 * components of A V that U diag(sv) drops (u1 . w2, u1 . w3, u2 . w3: A - U diag(sv) V^T is
 * (A V - U diag(sv)) V^T) above EQ_SVD_RTOL |A| / 4, so that eq_svd3's bound holds in every lane
 * served (the Gram matrix's rounding, about eps sv1^2, can tilt v2 and v3 where sv2 << sv1). */
/* One Jacobi rotation of every lane in the plane (p, q) of the Gram matrices, o the third index
 * (eq_jacobi_rotation's formulas), skipped (c = 1, s = t = 0: nothing changes) where eq_gram_rotate
 * skips it, g_pq^2 <= EQ_EPS^2 |g_pp g_qq|: there d^2 + 4 g_pq^2 may underflow, and a rotation from
 * its rounded square root would not be orthogonal (bench/FINDINGS.md F21).  gpp, gqq, gpq, gop,
 * goq are the entries (p, p), (q, q), (p, q), (o, p), (o, q), vp, vq the columns p, q of V. */
#define EQ_SOA_ROTATE(gpp, gqq, gpq, gop, goq, vp, vq) \
    for (l = 0; l < EQ_SIMD_W; ++l) { \
        const double gam = gpq[l], d = gqq[l] - gpp[l], rr = sqrt(d * d + 4.0 * gam * gam), ww = fabs(d) + rr; \
        const int idle = gam * gam <= EQ_EPS * EQ_EPS * fabs(gpp[l] * gqq[l]); \
        const double g2 = d >= 0.0 ? 2.0 * gam : -2.0 * gam, wq = idle ? 1.0 : ww, qq = idle ? 1.0 : sqrt(2.0 * rr * ww); \
        const double t = idle ? 0.0 : g2 / wq, c = idle ? 1.0 : ww / qq, s = idle ? 0.0 : g2 / qq, tg = t * gam; \
        const double xp = gop[l], xq = goq[l]; \
        gpp[l] -= tg; \
        gqq[l] += tg; \
        gpq[l] = idle ? gam : 0.0; \
        gop[l] = c * xp - s * xq; \
        goq[l] = s * xp + c * xq; \
        for (r = 0; r < 3; ++r) { \
            const double cp = vp[r][l], cq = vq[r][l]; \
            vp[r][l] = c * cp - s * cq; \
            vq[r][l] = s * cp + c * cq; \
        } \
    }

/* Columns p < q of W and V (and their norms) exchanged in the lanes where the norm of q is larger. */
#define EQ_SOA_ORDER(p, q) \
    for (l = 0; l < EQ_SIMD_W; ++l) { \
        const double np = nrm[p][l], nq = nrm[q][l]; \
        const int swap = nq > np; \
        nrm[p][l] = swap ? nq : np; \
        nrm[q][l] = swap ? np : nq; \
        for (r = 0; r < 3; ++r) { \
            const double wp = w[3 * r + p][l], wq = w[3 * r + q][l], vp = v[3 * r + p][l], vq = v[3 * r + q][l]; \
            w[3 * r + p][l] = swap ? wq : wp; \
            w[3 * r + q][l] = swap ? wp : wq; \
            v[3 * r + p][l] = swap ? vq : vp; \
            v[3 * r + q][l] = swap ? vp : vq; \
        } \
    }

void EQ_SOA(eq_svd3_soa)(const double *EQ_RESTRICT A, size_t stride, double u[EQ_RESTRICT 9][EQ_SIMD_W],
                         double sv[EQ_RESTRICT 3][EQ_SIMD_W], double v[EQ_RESTRICT 9][EQ_SIMD_W],
                         int ok[EQ_RESTRICT EQ_SIMD_W])
{
    double a[9][EQ_SIMD_W], g00[EQ_SIMD_W], g11[EQ_SIMD_W], g22[EQ_SIMD_W], g01[EQ_SIMD_W], g02[EQ_SIMD_W];
    double g12[EQ_SIMD_W], c0[3][EQ_SIMD_W], c1[3][EQ_SIMD_W], c2[3][EQ_SIMD_W]; /* the columns of V */
    double w[9][EQ_SIMD_W], nrm[3][EQ_SIMD_W], big[EQ_SIMD_W], dropped[EQ_SIMD_W];
    int i, j, r, l, sweep;
    for (i = 0; i < 9; ++i)
        for (l = 0; l < EQ_SIMD_W; ++l)
            a[i][l] = A[stride * (size_t)l + (size_t)i];
    for (l = 0; l < EQ_SIMD_W; ++l)
        big[l] = 0.0;
    for (i = 0; i < 9; ++i)
        for (l = 0; l < EQ_SIMD_W; ++l) { /* max |a|, or NaN for a NaN or infinite entry */
            const double x = fabs(a[i][l]), y = big[l] + (a[i][l] - a[i][l]);
            big[l] = x > big[l] ? x : y;
        }
    for (l = 0; l < EQ_SIMD_W; ++l) {
        g00[l] = a[0][l] * a[0][l] + a[3][l] * a[3][l] + a[6][l] * a[6][l];
        g11[l] = a[1][l] * a[1][l] + a[4][l] * a[4][l] + a[7][l] * a[7][l];
        g22[l] = a[2][l] * a[2][l] + a[5][l] * a[5][l] + a[8][l] * a[8][l];
        g01[l] = a[0][l] * a[1][l] + a[3][l] * a[4][l] + a[6][l] * a[7][l];
        g02[l] = a[0][l] * a[2][l] + a[3][l] * a[5][l] + a[6][l] * a[8][l];
        g12[l] = a[1][l] * a[2][l] + a[4][l] * a[5][l] + a[7][l] * a[8][l];
        for (r = 0; r < 3; ++r) {
            c0[r][l] = r == 0 ? 1.0 : 0.0;
            c1[r][l] = r == 1 ? 1.0 : 0.0;
            c2[r][l] = r == 2 ? 1.0 : 0.0;
        }
    }
    for (sweep = 0; sweep < EQ_SIMD_SWEEPS; ++sweep) {
        EQ_SOA_ROTATE(g00, g11, g01, g02, g12, c0, c1)
        EQ_SOA_ROTATE(g00, g22, g02, g01, g12, c0, c2)
        EQ_SOA_ROTATE(g11, g22, g12, g01, g02, c1, c2)
    }
    /* The flags (int) apart from the double arithmetic, in loops of their own: gcc vectorises a loop
     * that mixes the two only where the instruction set converts masks (not SSE2). */
    for (l = 0; l < EQ_SIMD_W; ++l) { /* in range, and converged by the test eq_gram_rotate skips rotations by */
        const double e2 = EQ_EPS * EQ_EPS;
        ok[l] = (big[l] >= 0x1p-100) & (big[l] <= 0x1p100) & (g01[l] * g01[l] <= e2 * fabs(g00[l] * g11[l])) &
                (g02[l] * g02[l] <= e2 * fabs(g00[l] * g22[l])) & (g12[l] * g12[l] <= e2 * fabs(g11[l] * g22[l]));
    }
    for (r = 0; r < 3; ++r)
        for (l = 0; l < EQ_SIMD_W; ++l) {
            v[3 * r][l] = c0[r][l];
            v[3 * r + 1][l] = c1[r][l];
            v[3 * r + 2][l] = c2[r][l];
        }
    for (r = 0; r < 3; ++r) /* W = A V */
        for (j = 0; j < 3; ++j)
            for (l = 0; l < EQ_SIMD_W; ++l)
                w[3 * r + j][l] = a[3 * r][l] * v[j][l] + a[3 * r + 1][l] * v[3 + j][l] + a[3 * r + 2][l] * v[6 + j][l];
    for (j = 0; j < 3; ++j)
        for (l = 0; l < EQ_SIMD_W; ++l)
            nrm[j][l] = sqrt(w[j][l] * w[j][l] + w[3 + j][l] * w[3 + j][l] + w[6 + j][l] * w[6 + j][l]);
    EQ_SOA_ORDER(0, 1) /* sort by decreasing norm */
    EQ_SOA_ORDER(1, 2)
    EQ_SOA_ORDER(0, 1)
    for (l = 0; l < EQ_SIMD_W; ++l) {
        const double n0 = nrm[0][l] > 0.0 ? nrm[0][l] : 1.0;
        const double u1[3] = {w[0][l] / n0, w[3][l] / n0, w[6][l] / n0};
        const double proj = u1[0] * w[1][l] + u1[1] * w[4][l] + u1[2] * w[7][l];
        const double u2r[3] = {w[1][l] - proj * u1[0], w[4][l] - proj * u1[1], w[7][l] - proj * u1[2]};
        const double n2 = sqrt(u2r[0] * u2r[0] + u2r[1] * u2r[1] + u2r[2] * u2r[2]);
        const double n1 = n2 > 0.0 ? n2 : 1.0;
        const double u2[3] = {u2r[0] / n1, u2r[1] / n1, u2r[2] / n1};
        const double u3[3] = {u1[1] * u2[2] - u1[2] * u2[1], u1[2] * u2[0] - u1[0] * u2[2], u1[0] * u2[1] - u1[1] * u2[0]};
        const double side = u3[0] * w[2][l] + u3[1] * w[5][l] + u3[2] * w[8][l] < 0.0 ? -1.0 : 1.0;
        const double p13 = u1[0] * w[2][l] + u1[1] * w[5][l] + u1[2] * w[8][l];
        const double p23 = u2[0] * w[2][l] + u2[1] * w[5][l] + u2[2] * w[8][l];
        u[0][l] = u1[0]; u[3][l] = u1[1]; u[6][l] = u1[2];
        u[1][l] = u2[0]; u[4][l] = u2[1]; u[7][l] = u2[2];
        u[2][l] = side * u3[0]; u[5][l] = side * u3[1]; u[8][l] = side * u3[2];
        sv[0][l] = nrm[0][l]; sv[1][l] = nrm[1][l]; sv[2][l] = nrm[2][l];
        dropped[l] = fabs(proj) + fabs(p13) + fabs(p23);
    }
    for (l = 0; l < EQ_SIMD_W; ++l)
        ok[l] &= (nrm[2][l] > EQ_SIMD_RANK_RTOL * nrm[0][l]) & (dropped[l] <= 0.25 * EQ_SVD_RTOL * big[l]);
}

/* Theorem II's two solutions (the generated formulas of planar_motion) for the lanes of one
 * block from their SVDs, into sol[16 m + k][l] (solution m, value k).  With normalise (npts = 0)
 * they are normalised as eq_planar_keep does without points (|n| = 1, n_3 >= 0; the same
 * operations, so the same bits), and done[l] = 1 where both are then finite with n != 0: the
 * lane's result is complete (else done[l] = 0 and the caller finishes it). */
void EQ_SOA(eq_motion_soa)(double u[EQ_RESTRICT 9][EQ_SIMD_W], double sv[EQ_RESTRICT 3][EQ_SIMD_W],
                           double v[EQ_RESTRICT 9][EQ_SIMD_W], int normalise, double sol[EQ_RESTRICT 32][EQ_SIMD_W],
                           int done[EQ_RESTRICT EQ_SIMD_W])
{
    double test[2][EQ_SIMD_W];
    int l, m, k;
    for (l = 0; l < EQ_SIMD_W; ++l) {
        const double U11 = u[0][l], U12 = u[1][l], U13 = u[2][l], U21 = u[3][l], U22 = u[4][l], U23 = u[5][l];
        const double U31 = u[6][l], U32 = u[7][l], U33 = u[8][l];
        const double V11 = v[0][l], V12 = v[1][l], V13 = v[2][l], V21 = v[3][l], V22 = v[4][l], V23 = v[5][l];
        const double V31 = v[6][l], V32 = v[7][l], V33 = v[8][l];
        const double l1 = sv[0][l], l2 = sv[1][l], l3 = sv[2][l];
        /*@sign@*/
        /*@theorem2@*/
        sol[0][l] = a_R11; sol[1][l] = a_R12; sol[2][l] = a_R13; sol[3][l] = a_R21;
        sol[4][l] = a_R22; sol[5][l] = a_R23; sol[6][l] = a_R31; sol[7][l] = a_R32;
        sol[8][l] = a_R33; sol[9][l] = a_t1; sol[10][l] = a_t2; sol[11][l] = a_t3;
        sol[12][l] = a_n1; sol[13][l] = a_n2; sol[14][l] = a_n3; sol[15][l] = 2.0;
        sol[16][l] = b_R11; sol[17][l] = b_R12; sol[18][l] = b_R13; sol[19][l] = b_R21;
        sol[20][l] = b_R22; sol[21][l] = b_R23; sol[22][l] = b_R31; sol[23][l] = b_R32;
        sol[24][l] = b_R33; sol[25][l] = b_t1; sol[26][l] = b_t2; sol[27][l] = b_t3;
        sol[28][l] = b_n1; sol[29][l] = b_n2; sol[30][l] = b_n3; sol[31][l] = 2.0;
    }
    for (m = 0; normalise && m < 32; m += 16)
        for (l = 0; l < EQ_SIMD_W; ++l) {
            const double nn = sqrt(sol[m + 12][l] * sol[m + 12][l] + sol[m + 13][l] * sol[m + 13][l] +
                                   sol[m + 14][l] * sol[m + 14][l]);
            const double sgn = sol[m + 14][l] >= 0.0 ? 1.0 : -1.0, ft = sgn * nn, fn = sgn / nn;
            double fin = 0.0; /* NaN if a value is not finite */
            for (k = 0; k < 15; ++k) {
                const double x = sol[m + k][l] * (k < 9 ? 1.0 : k < 12 ? ft : fn);
                sol[m + k][l] = x;
                fin += x - x;
            }
            test[m / 16][l] = nn > 0.0 ? fin : -1.0; /* 0 where finite with n != 0 */
        }
    for (l = 0; l < EQ_SIMD_W; ++l)
        done[l] = normalise && test[0][l] == 0.0 && test[1][l] == 0.0;
}
