"""Every walkthrough in notebooks/ is executed by the tests.

A notebook named in a test file of its own is executed there, with assertions on its
results; every other notebook is executed here and must run without an error.
"""
from __future__ import annotations

from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
TESTS = [t for t in (ROOT / "tests").rglob("test_*.py") if t.resolve() != Path(__file__).resolve()]


def _dedicated(nb: Path) -> bool:
    return any(nb.name in t.read_text(encoding="utf-8") for t in TESTS)


def test_every_notebook_executes():
    assert NOTEBOOKS, "notebooks/ has no walkthrough"
    for path in (nb for nb in NOTEBOOKS if not _dedicated(nb)):
        nb = nbformat.read(path, as_version=4)
        NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}).execute()
        errors = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]
        assert not errors, path.name


def test_readme_lists_every_notebook_and_how_to_open_them():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    for nb in NOTEBOOKS:
        assert f"`notebooks/{nb.name}`" in readme, nb.name
    assert "pip install -q -e '.[notebooks]' && .venv/bin/jupyter lab notebooks/" in readme
    import tomllib
    extra = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]["notebooks"]
    assert any(d.startswith("jupyterlab") for d in extra) and any(d.startswith("ipykernel") for d in extra)


def test_notebooks_write_no_files():
    """Figures are embedded (savefig into a buffer); no cell opens a file for writing or links a local image."""
    import re
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            if cell.cell_type == "code":
                assert not re.search(r"savefig\((?!\s*buf\b)", cell.source), path.name
                assert not re.search(r"open\([^)]*['\"][wa]b?['\"]|write_text|write_bytes|\.mkdir\(", cell.source), path.name
            else:
                assert not re.search(r"!\[[^\]]*\]\((?!https?:)[^)]+\)", cell.source), path.name
