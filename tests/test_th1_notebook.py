"""The Part I walkthrough (notebooks/th1_walkthrough.ipynb) executes and shows the audit's findings."""
from __future__ import annotations

from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "notebooks" / "th1_walkthrough.ipynb"


def test_th1_walkthrough_executes_and_shows_the_findings():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(NOTEBOOK.parent)}}).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    text = "".join(o.get("text", "") for o in outputs)
    assert "multiply $4 a_{10} a_{50}$ by $a_{10}$" in text              # d4 of (15)
    assert "real roots per instance: {2: 2000}" in text                  # always two real roots
    assert "real roots from forward a_i : [0.707107 0.9     ]" in text    # the example, unrounded
    assert "th1.sec4.group" in text and "th1.eq24.order" in text
    assert any("image/png" in o.get("data", {}) for o in outputs)          # the figure, embedded (no file written)
