"""Part I, Section II "The basic motion equations": eqs. (2)-(7).

Derivations: :mod:`eqaudit.derivations.th1.checks`.
"""
from __future__ import annotations

from eqaudit import Claim, PropertyTarget
from eqaudit.derivations.th1 import checks as chk

CLAIMS = [
    Claim(id="th1.eq7", source="001_0e42c9827a20e409.txt (Part I)", label="(7)", section="II. The basic motion equations",
          latex=r"\text{Clearly, Eq. (2) represents an afine transformation (7). Conversely, any afine transformation "
                r"can be decomposed as in Eq. (2).}",
          formula=None, target=lambda: PropertyTarget(check=chk.decomposition_check), try_latex_parser=False),
]
