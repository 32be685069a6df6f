"""notebooks/th2_th3_walkthrough.ipynb executes, and shows the findings it claims to show."""
from __future__ import annotations

from pathlib import Path

import nbformat
from nbclient import NotebookClient

PATH = Path(__file__).resolve().parents[1] / "notebooks" / "th2_th3_walkthrough.ipynb"


def test_walkthrough_executes_and_shows_the_findings():
    nb = nbformat.read(PATH, as_version=4)
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(PATH.parent)}}).execute()
    outs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outs if o.output_type == "error"]
    text = "".join(o.get("text", "") for o in outs if o.output_type == "stream")
    assert "2 of 8 printed sign choices consistent" in text
    assert "1 of 2 printed sign choices consistent" in text
    assert "0 of 1 printed sign choices consistent" in text          # Theorem III, det A < 0
    assert "common_normals=(1,), truth_is_common=20" in text         # the third view decides
    assert "[1.000000000000000, 1.000000000000000]" in text         # both sections are circles
    assert any("image/png" in o.get("data", {}) for o in outs)
