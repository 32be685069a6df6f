/* Arrays passed to one call must not overlap (in place is not supported): the pointer
 * parameters are restrict-qualified.  The library needs IEEE 754 arithmetic and refuses to
 * compile with -ffast-math, -ffinite-math-only or -fassociative-math. */
#ifdef __cplusplus
#define EQ_RESTRICT __restrict
#else
#define EQ_RESTRICT restrict
#endif

/* Error codes: a solver returns the number of solutions (>= 0) or one of these. */
#define EQ_ERR_NONFINITE   (-1) /* an input is NaN or infinite */
#define EQ_ERR_DEGENERATE  (-2) /* the configuration is degenerate: the formula divides by ~0 */
#define EQ_ERR_NO_SOLUTION (-3) /* solutions exist algebraically, none is physically valid */
#define EQ_ERR_ARGUMENT    (-4) /* a count or size argument is out of range */

/* Tolerances (relative; EQ_EPS is the double-precision unit roundoff times 2). */
#define EQ_EPS 2.220446049250313e-16
#define EQ_DEGENERATE_RTOL 1e-12    /* |denominator| <= this * (sum of |its terms|): degenerate */
#define EQ_PIVOT_RTOL 1e-13         /* pivot <= this * max |entry|: singular system */
#define EQ_THREE_VIEW_NTOL 1e-6     /* plane normals of two decompositions agree: |n_a - n_b| <= this */
#define EQ_JACOBI_MAX_SWEEPS 40
#define EQ_SVD_RTOL 1e-14           /* the accuracy eq_svd3 guarantees (below) */
#define EQ_MAX_N 9                  /* largest system eq_solve / eq_sym_eig accept */
#define EQ_MAX_DEGREE 8             /* largest degree eq_real_roots accepts */
#define EQ_ROOT_MAX_STEPS 400       /* steps of one root search: 3 (11 + 53) halvings, and room */

/* 1 if all n values are finite, else 0. */
int eq_finite(const double *x, size_t n);

/* SVD of the row-major 3x3 A: A = U diag(sv) V^T with sv[0] >= sv[1] >= sv[2] >= 0, U and V
 * orthogonal (row-major; det may be -1).  Cyclic Jacobi on the Gram matrix A^T A gives V fast;
 * one-sided (Hestenes) Jacobi on the columns of A V then orthogonalises them from their own dot
 * products, so the result is accurate for every rank: |A - U diag(sv) V^T| <= EQ_SVD_RTOL |A|
 * + 2^-1074 (the rounding of a singular value below the normal range), |U^T U - I| and
 * |V^T V - I| <= EQ_SVD_RTOL (max-entry norms; |A| the largest entry).
 * Returns 0, EQ_ERR_NONFINITE, or EQ_ERR_DEGENERATE for A = 0, a singular value beyond the
 * double range, or no convergence in EQ_JACOBI_MAX_SWEEPS sweeps. */
int eq_svd3(const double *EQ_RESTRICT A, double *EQ_RESTRICT U, double *EQ_RESTRICT sv, double *EQ_RESTRICT V);

/* Cyclic Jacobi eigen-decomposition of the symmetric row-major n x n S (n <= EQ_MAX_N):
 * eigenvalues w ascending, eigenvectors the columns of V, |S V - V diag(w)| <= n EQ_SVD_RTOL |S|
 * + 2^-1074 (the rounding of an eigenvalue below the normal range) and |V^T V - I| <= n EQ_SVD_RTOL
 * (max-entry norms).  Returns 0, EQ_ERR_ARGUMENT (n out of range), EQ_ERR_NONFINITE, or
 * EQ_ERR_DEGENERATE when an eigenvalue is beyond the double range or EQ_JACOBI_MAX_SWEEPS sweeps
 * do not converge. */
int eq_sym_eig(int n, const double *EQ_RESTRICT S, double *EQ_RESTRICT w, double *EQ_RESTRICT V);

/* Solve A x = b (row-major n x n, n <= EQ_MAX_N) by Gaussian elimination with partial
 * pivoting.  Returns 0, EQ_ERR_DEGENERATE (pivot <= EQ_PIVOT_RTOL * max |A|) or an error. */
int eq_solve(int n, const double *EQ_RESTRICT A, const double *EQ_RESTRICT b, double *EQ_RESTRICT x);

/* The distinct real roots, ascending, of sum_{i<=degree} coef[i] x^i (degree <= EQ_MAX_DEGREE):
 * isolation by the derivative cascade (p is monotone between the real roots of p', found
 * the same way), safeguarded Halley steps inside each sign-changing bracket, signs decided by
 * Horner's rule with a running error bound and, where that is inconclusive, by the compensated
 * (twice-the-precision) Horner scheme, so close pairs are resolved and roots are accurate to a
 * few ulps (4 eps |x|) at any magnitude (the evaluation is rescaled by powers of two where it
 * would over- or underflow); a critical point where p vanishes even then is kept as a multiple
 * root.  Returns their number (at most the degree; roots[] must hold degree values; every root
 * finite), EQ_ERR_ARGUMENT (degree out of range), EQ_ERR_NONFINITE, EQ_ERR_DEGENERATE for the
 * zero polynomial, one whose roots may exceed the double range (root bound above 2^1023), or a
 * root search that does not converge in EQ_ROOT_MAX_STEPS steps. */
int eq_real_roots(int degree, const double *EQ_RESTRICT coef, double *EQ_RESTRICT roots);

/* eq_real_roots over n polynomials of the same degree (coef: n x (degree + 1), roots:
 * n x max(degree, 1)); status[i] is the return value for polynomial i. */
void eq_real_roots_batch(size_t n, int degree, const double *EQ_RESTRICT coef, double *EQ_RESTRICT roots,
                         int *EQ_RESTRICT status);

/* The batch entry points eq_svd3_batch and eq_planar_motion_batch run structure-of-arrays
 * blocks of EQ_SIMD_W instances in vector registers (eqaudit_batch.c, built once per variant;
 * the best variant linked that this CPU runs: AVX-512F, AVX2 on x86-64, else the portable C99
 * loops; the single-call code when eqaudit_batch.c is not linked).  A lane the block cannot
 * serve exactly as the single call would (non-finite input, max |A| outside [2^-100, 2^100],
 * sv3 <= EQ_SIMD_RANK_RTOL sv1 (for planar_motion sv3 <= EQ_SIMD_COND_RTOL sv1), rank <= 1, the
 * sweeps not converged, a singular-value gap within tol, a point test within EQ_SIMD_MARGIN of
 * zero, or a lane so near the refinement threshold of Theorem I's fold that the margin
 * EQ_SIMD_MARGIN lambda1 cannot tell on which side it lies) is solved by the single-call code,
 * bit for bit; the other lanes, those refined near the fold included, agree with it within the
 * error bounds above.  eq_planar_three_views_batch decomposes A21 and A23 by eq_planar_motion_batch,
 * EQ_SIMD_W instances at a time with up to EQ_THREE_VIEW_BLOCK_PTS points (the single call beyond),
 * with the single call's statuses. */
#define EQ_SIMD_W 32                /* instances per block: four AVX-512 vectors, their chains overlapping */
#define EQ_SIMD_SWEEPS 4            /* fixed Jacobi sweeps: every random motion converges in 4 (in 3: 56 %) */
#define EQ_SIMD_RANK_RTOL 0x1p-20   /* sv3 at or below this * sv1: the lane takes eq_svd3 */
#define EQ_SIMD_MARGIN 1e-10        /* relative to lambda1: decisions this close to a threshold take the scalar code */
#define EQ_SIMD_COND_RTOL 0x1p-7    /* planar_motion: sv3 at or below this * sv1 takes the single call (F22) */
#define EQ_THREE_VIEW_BLOCK_PTS 8   /* planar_three_views: the most points a vector block takes */
/* The variants, for tests and benchmarks: */
#define EQ_ISA_NONE     (-1) /* every lane by the single-call code */
#define EQ_ISA_PORTABLE 0    /* the vector loops in plain C99 */
#define EQ_ISA_AVX2     1
#define EQ_ISA_AVX512   2

/* The variant the batch entry points use: the best this CPU runs. */
int eq_batch_isa(void);

/* eq_svd3 over n matrices (A, U, V: n x 9, sv: n x 3); status[i] is the return value for
 * matrix i.  eq_svd3_batch_isa runs variant isa (EQ_ISA_NONE .. eq_batch_isa(); any other
 * gives EQ_ERR_ARGUMENT for every matrix). */
void eq_svd3_batch(size_t n, const double *EQ_RESTRICT A, double *EQ_RESTRICT U, double *EQ_RESTRICT sv,
                   double *EQ_RESTRICT V, int *EQ_RESTRICT status);
void eq_svd3_batch_isa(int isa, size_t n, const double *EQ_RESTRICT A, double *EQ_RESTRICT U, double *EQ_RESTRICT sv,
                       double *EQ_RESTRICT V, int *EQ_RESTRICT status);

/* eq_planar_motion_batch in the variant isa (as eq_svd3_batch_isa). */
void eq_planar_motion_batch_isa(int isa, size_t n, int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT out,
                                int *EQ_RESTRICT status);
