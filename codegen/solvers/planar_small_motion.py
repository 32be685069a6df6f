"""Solver 4: small rotation (Tsai & Huang, Part I): every valid solution from the sextic's real roots.

The sextic in Δx'' is :func:`part1.sextic` (eqs. (14)-(16), corrected); each real root is
carried through :func:`part1.back_substitution` (eq. (17), corrected) and kept when the
eight equations (12) (:func:`part1.pure_parameters_scaled`) hold to the tolerance and the
patch stays in front of the camera (1 + c̄ > 0).
"""
from __future__ import annotations

from eqaudit.derivations.th1 import elimination as d

from ..printing import nonzero_denominators, step
from ..spec import Solver

P1 = "eqaudit.derivations.th1.elimination"
NAMES = {**{a: f"a{i + 1}" for i, a in enumerate(d.A)}, d.F: "F"}
UNKNOWNS = {d.dxpp: "dxpp", d.dypp: "dypp", d.app: "app", d.bpp: "bpp", d.cbar: "cbar",
            d.phi[0]: "phi1", d.phi[1]: "phi2", d.phi[2]: "phi3"}


def blocks():
    var, coeffs = d.sextic()
    back = d.back_substitution()
    order = [k for k in UNKNOWNS if k != d.dxpp]
    names = {**NAMES, d.dxpp: "dxpp"}
    model = d.pure_parameters_scaled()
    return {
        "sextic": [step(f"{P1}.sextic", tuple(f"d{i}" for i in range(7)), tuple(coeffs), NAMES)],
        "back": [step(f"{P1}.back_substitution", ("ok", *(UNKNOWNS[k] for k in order)),
                      (nonzero_denominators([back[k] for k in order]), *(back[k] for k in order)), names)],
        "model": [step(f"{P1}.pure_parameters_scaled (eq. (12) at the solution)",
                       tuple(f"m{i + 1}" for i in range(8)), model, {**NAMES, **UNKNOWNS})],
    }


SOLVER = Solver(
    name="planar_small_motion",
    title="Planar patch, small rotation: all solutions from the sextic (Tsai & Huang, Part I, eqs. (12)-(17))",
    sources=("eqaudit.derivations.th1.elimination",),
    doc="""\
in  = {a1, ..., a8, F, tol}: the eight pure parameters (Part I eq. (9)), the focal length,
      and the relative tolerance for accepting a root (1e-8 is a good default).
out = up to 6 solutions of 8 values {dxpp, dypp, app, bpp, cbar, phi1, phi2, phi3}: the
      unknowns of eq. (13) (translation Delta_z (dx'', dy'', 1), plane Delta_z (a, b, c))
      and the first-order rotation phi of eq. (4), in increasing dx''.
A real root of the sextic (14) is a solution when its back-substitution (17) is finite,
the eight equations (12) hold to tol * (1 + |a_i|), and 1 + c_bar > 0 (the patch is in
front of the camera after the motion).
Returns the number of solutions; EQ_ERR_NONFINITE; EQ_ERR_ARGUMENT (tol outside [0, 1));
EQ_ERR_DEGENERATE (the sextic vanishes identically, e.g. no motion);
EQ_ERR_NO_SOLUTION (no real root passes).""",
    inputs=tuple(NAMES.values()), n_in="10", n_out="48", blocks=blocks)
