"""Solver 3: the eight pure parameters from point correspondences (Tsai & Huang, Part III, Section III).

Both solvers use the two linear equations per correspondence of Part III (5)-(6)
(:func:`eqaudit.derivations.th3.systems.four_point_system`, via :mod:`.planar_rows`): four correspondences give the 8x8 system of
Part III (solved by pivoted elimination); N >= 4 are solved in the least-squares sense
after Hartley's normalisation of each image (centroid to the origin, mean distance √2),
as the eigenvector of the smallest eigenvalue of the 9x9 normal matrix (Jacobi).
"""
from __future__ import annotations

from ..printing import step
from ..spec import Solver
from .planar_rows import NAMES, SOURCE, correspondence_rows


def blocks():
    r1, r2 = correspondence_rows()
    names = tuple(f"r1_{j}" for j in range(9)) + tuple(f"r2_{j}" for j in range(9))
    return {"rows": [step(SOURCE, names, r1 + r2, NAMES)]}


FOUR = Solver(
    name="planar_pure4",
    title="Planar patch: the eight pure parameters from four correspondences (Tsai & Huang, Part III)",
    sources=("eqaudit.derivations.th3.systems",),
    doc="""\
in  = {X_1, Y_1, X'_1, Y'_1, ..., X_4, Y_4, X'_4, Y'_4}: four image points at t1 and t2 (F = 1).
out = {a1, ..., a8}: the pure parameters, X' = (a1 X + a2 Y + a3)/(a7 X + a8 Y + 1),
      Y' = (a4 X + a5 Y + a6)/(a7 X + a8 Y + 1) (Part I eq. (9), Part III eq. (3)).
Returns 1; EQ_ERR_NONFINITE; EQ_ERR_DEGENERATE when the 8x8 system is singular to
EQ_PIVOT_RTOL (three of the points collinear in an image, Part III's hypothesis).""",
    n_in="16", n_out="8", blocks=blocks)

LSQ = Solver(
    name="planar_pure_lsq",
    title="Planar patch: the pure parameters from N >= 4 correspondences by normalised least squares",
    sources=("eqaudit.derivations.th3.systems",),
    doc="""\
in  = npts x {X, Y, X', Y'} (npts >= 4), as for eq_planar_pure4.
out = {a1, ..., a8}: the h = (a1..a8, 1) minimising the algebraic error of the 2 npts
      equations of Part III eq. (5) after Hartley normalisation (the homogeneous solution
      is scaled to h9 = 1 after denormalising).
Returns 1; EQ_ERR_NONFINITE; EQ_ERR_ARGUMENT (npts < 4); EQ_ERR_DEGENERATE when the
points do not determine h (the two smallest eigenvalues of the normal matrix are both
~0: collinear configurations) or h9 = 0 (the pure parameters do not exist), or when they lie beyond the double range.""",
    n_in="4 * npts", n_out="8", args=("int npts",), blocks=blocks)
