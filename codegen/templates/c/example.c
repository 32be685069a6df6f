/* A small example: call each solver once and print what it returns. */
#include <math.h>
#include <stdio.h>

#include "eqaudit_solvers.h"

int main(void)
{
    /* Section 3 of the turntable paper: the point q = (1, 0.5, 0.2) rotated by 0.6 rad about
     * the vertical axis, seen from the camera at -c with c = (0.3, 4, 0.1). */
    const double c[3] = {0.3, 4.0, 0.1}, q[3] = {1.0, 0.5, 0.2}, th = 0.6;
    const double p[3] = {cos(th) * q[0] - sin(th) * q[1], sin(th) * q[0] + cos(th) * q[1], q[2]};
    double in[9], out[1];
    int i, rc;
    for (i = 0; i < 3; ++i) {
        in[i] = (p[i] + c[i]) / 2.0;     /* a = (p + c) / z1 with z1 = 2 */
        in[3 + i] = (q[i] + c[i]) / 3.0; /* b = (q + c) / z2 with z2 = 3 */
        in[6 + i] = c[i];
    }
    rc = eq_lzk_angle(in, out);
    printf("eq_lzk_angle: rc = %d, theta = %.17g (true 0.6)\n", rc, out[0]);
    if (rc != 1)
        return 1;
    {
        /* Part II: R = rotation by 0.2 about z, t = (0.1, 0, 0.05), plane n = (0, 0.6, 0.8) at d = 1:
         * A = (R + t n^T) / (R + t n^T)_33, no image points (n_3 > 0, k > 0 assumed). */
        const double c2 = cos(0.2), s2 = sin(0.2), t[3] = {0.1, 0.0, 0.05}, n[3] = {0.0, 0.6, 0.8};
        const double R[9] = {c2, -s2, 0.0, s2, c2, 0.0, 0.0, 0.0, 1.0};
        const double h33 = R[8] + t[2] * n[2];
        double A[10], sol[32];
        int k, m;
        for (k = 0; k < 9; ++k)
            A[k] = (R[k] + t[k / 3] * n[k % 3]) / h33;
        A[9] = 1e-12; /* tolerance for equal singular values */
        rc = eq_planar_motion(0, A, sol);
        printf("eq_planar_motion: rc = %d solutions\n", rc);
        for (m = 0; m < rc; ++m)
            printf("  case %g: R11 = %.15f R21 = %.15f  t = (%.15f, %.15f, %.15f)  n = (%.15f, %.15f, %.15f)\n",
                   sol[16 * m + 15], sol[16 * m], sol[16 * m + 3], sol[16 * m + 9], sol[16 * m + 10],
                   sol[16 * m + 11], sol[16 * m + 12], sol[16 * m + 13], sol[16 * m + 14]);
    }
    return rc == 2 ? 0 : 1;
}
