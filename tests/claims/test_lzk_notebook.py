"""The turntable walkthrough executes and shows the audit's findings and its picture."""
from __future__ import annotations

from pathlib import Path

import nbformat
from nbclient import NotebookClient

NB = Path(__file__).resolve().parents[2] / "notebooks" / "lzk_walkthrough.ipynb"


def test_lzk_walkthrough_shows_the_findings():
    nb = nbformat.read(NB, as_version=4)
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(NB.parent)}}).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    text = "".join(o.get("text", "") for o in outputs)
    assert "replace $r_{8}$ by $r_{9}$" in text
    assert "flip the sign of the term $- b_{2} c_{2}$" in text
    assert any(o.output_type == "display_data" and "image/png" in o.get("data", {}) for o in outputs)
