"""A cache of claim results, so that a second audit skips the heavy symbolic work.

Each entry is keyed by the claim id and by :func:`source_hash`: every source file the
verdict can depend on (the engine, the derivations, the built-in claims, every Python
module loaded from outside the installed distributions — a user's claims module and the
helpers it imports —, every ``.py`` file beside a user's module) and the installed versions
of SymPy, mpmath and NumPy.  An entry is used only if it has the shape of a
:class:`~eqaudit.result.Result` and the id it is stored under; anything else is recomputed.
Results are deterministic, so the report never depends on the cache.
Location: ``$EQAUDIT_CACHE`` or ``~/.cache/eqaudit``; ``--no-cache`` bypasses it.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import re
import sys
import sysconfig
from importlib import metadata
from pathlib import Path

from .result import VERDICTS, Result

PACKAGE_ROOT = Path(__file__).resolve().parent.parent
VERSIONED = ("sympy", "mpmath", "numpy")  # the libraries whose results a verdict depends on


def _installed(path: Path) -> bool:
    """Whether ``path`` lies in the interpreter's library folders (the standard library, site-packages)."""
    roots = {sysconfig.get_path(k) for k in ("stdlib", "platstdlib", "purelib", "platlib")}
    return any(r and path.is_relative_to(Path(r).resolve()) for r in roots)


def loaded_sources() -> list[Path]:
    """The files of every loaded Python module that is not part of the interpreter's installed libraries."""
    out = set()
    for module in list(sys.modules.values()):
        f = getattr(module, "__file__", None)
        if f and f.endswith(".py"):
            p = Path(f).resolve()
            if p.is_file() and not _installed(p):
                out.add(p)
    return sorted(out)


def source_hash(modules: list[str] = ()) -> str:
    """Hash of the sources a verdict can depend on (see the module docstring), after ``modules`` were loaded."""
    files = {p.resolve() for d in ("eqaudit", "derivations", "claims") for p in (PACKAGE_ROOT / d).rglob("*.py")}
    files |= set(loaded_sources())
    for m in modules:
        files |= {p.resolve() for p in Path(m).resolve().parent.glob("*.py")}
    h = hashlib.sha256()
    for name in VERSIONED:
        h.update(f"{name}=={metadata.version(name)}\n".encode())
    h.update(f"python {sys.version_info[0]}.{sys.version_info[1]}\n".encode())
    for p in sorted(files):
        h.update(str(p).encode() + b"\0")
        h.update(hashlib.sha256(p.read_bytes()).digest())
    return h.hexdigest()


def _conforms(value, annotation: str) -> bool:
    """Whether a JSON value has the type a :class:`Result` field declares (``str``, ``list[str]``, ``dict | None``, ...)."""
    options = [a.strip() for a in annotation.split("|")]
    if len(options) > 1:
        return any(_conforms(value, a) for a in options)
    m = re.fullmatch(r"list\[(\w+)\]", annotation)
    if m:
        return isinstance(value, list) and all(_conforms(v, m.group(1)) for v in value)
    simple = {"str": str, "dict": dict, "None": type(None), "float": (int, float)}
    if annotation == "int":
        return isinstance(value, int) and not isinstance(value, bool)
    return annotation in simple and isinstance(value, simple[annotation])


def validate(entry, claim_id: str) -> Result | None:
    """The :class:`Result` an entry holds, if it is one for ``claim_id`` (every field, of its declared type)."""
    fields = {f.name: f.type for f in dataclasses.fields(Result)}
    if not isinstance(entry, dict) or set(entry) != set(fields):
        return None
    if not all(_conforms(entry[k], t) for k, t in fields.items()):
        return None
    if entry["id"] != claim_id or entry["verdict"] not in VERDICTS:
        return None
    return Result(**entry)


class ResultCache:
    """Claim results on disk under a folder named by the source hash."""

    def __init__(self, key: str, folder: str | None = None):
        base = Path(folder or os.environ.get("EQAUDIT_CACHE") or Path.home() / ".cache" / "eqaudit")
        self.folder = base / key[:32]

    def _path(self, claim_id: str) -> Path:
        return self.folder / (hashlib.sha256(claim_id.encode()).hexdigest()[:32] + ".json")

    def get(self, claim_id: str) -> Result | None:
        """The stored result of ``claim_id``, or None if there is none or it is not a valid one."""
        try:
            return validate(json.loads(self._path(claim_id).read_text(encoding="utf-8")), claim_id)
        except (OSError, ValueError, RecursionError):  # missing, unreadable, truncated, not JSON, nested too deep
            return None

    def put(self, result: Result) -> None:
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            tmp = self._path(result.id).with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(json.dumps(result.to_json(), ensure_ascii=False), encoding="utf-8")
            tmp.replace(self._path(result.id))
        except OSError:  # a read-only home is no reason to fail an audit
            pass
