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
    return rc == 1 ? 0 : 1;
}
