"""The `eqaudit check` commands of issue 10 that concern lzk: a wrong scale or sign is a discrepancy with the factor
as repair, and `--strict` exits 1 (Theorem 2.1's Z_k; the user example examples/pythagoras.py)."""
from __future__ import annotations

from pathlib import Path

import pytest

from eqaudit.cli import main

EXAMPLE = str(Path(__file__).resolve().parents[2] / "examples" / "pythagoras.py")
ZK = "(-(a1*b1 + a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'^2*(a1'^2 + a3'^2))"


@pytest.mark.parametrize("args, difference, repair", [
    (["lzk.theorem2.1", f"Zk = 3*{ZK}"], "3/2 times the derived value", r"by $\frac{2}{3}$"),
    (["lzk.theorem2.1", f"Zk = -2*{ZK}"], "the opposite sign", "repair: flip the sign of"),
    (["lzk.theorem2.1", f"Zk = {ZK}"], "1/2 times the derived value", "by $2$"),
    (["demo.pythagoras", "c^2 = 2*(a^2+b^2)", "--module", EXAMPLE], "2 times the derived value", "by $2$"),
    (["demo.pythagoras", "c^2 = -(a^2+b^2)", "--module", EXAMPLE], "the opposite sign", "repair: flip the sign of"),
], ids=["zk-3/2", "zk-sign", "zk-half", "pythagoras-2", "pythagoras-sign"])
def test_wrong_scale_or_sign_is_a_discrepancy_with_its_repair(capsys, args, difference, repair):
    assert main(["check", "--strict", *args]) == 1
    out = capsys.readouterr().out
    assert ": discrepancy" in out.splitlines()[0]
    assert f"The published value is {difference} at every point" in out and repair in out


def test_the_true_depth_is_confirmed(capsys):
    assert main(["check", "--strict", "lzk.theorem2.1", f"Zk = 2*{ZK}"]) == 0
    assert ": confirmed" in capsys.readouterr().out.splitlines()[0]
