"""What every claim of the turntable paper shares: the seed file and a constructor."""
from __future__ import annotations

from eqaudit import Claim

SOURCE = "000_12f33fbe4c2ed754.txt"


def claim(key: str, label: str, section: str, latex: str, formula: str | None, target, **kw) -> Claim:
    """A claim of this paper, id ``lzk.<key>``."""
    return Claim(id=f"lzk.{key}", source=SOURCE, label=label, section=section, latex=latex,
                 formula=formula, target=target, **kw)
