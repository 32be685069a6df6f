"""Every walkthrough in notebooks/ executes from top to bottom without an error.

Notebooks with a dedicated test of their own (a test file that names them) are executed
there, with assertions on their results, and not a second time here.
"""
from __future__ import annotations

from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
DEDICATED = {nb.name for nb in (ROOT / "notebooks").glob("*.ipynb")
             for t in (ROOT / "tests").rglob("test_*.py") if t.name != Path(__file__).name and nb.name in t.read_text()}
NOTEBOOKS = sorted(nb for nb in (ROOT / "notebooks").glob("*.ipynb") if nb.name not in DEDICATED)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_executes(path):
    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}).execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]
    assert not errors
    assert any(o.output_type in ("display_data", "execute_result", "stream") for c in nb.cells
               if c.cell_type == "code" for o in c.outputs)
