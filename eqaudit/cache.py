"""A cache of claim results, so that a second audit skips the heavy symbolic work.

Each entry is keyed by the claim id and a hash of every source file the verdict can
depend on (the engine, the derivations, the claims, and any user module), so any edit
invalidates it.  Results are deterministic, so the report never depends on the cache.
Location: ``$EQAUDIT_CACHE`` or ``~/.cache/eqaudit``; ``--no-cache`` bypasses it.
"""
from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from .result import Result

PACKAGE_ROOT = Path(__file__).resolve().parent.parent


def source_hash(extra: list[str] = ()) -> str:
    """Hash of the engine, derivations and claims sources, plus ``extra`` files."""
    h = hashlib.sha256()
    files = sorted(p for d in ("eqaudit", "derivations", "claims") for p in (PACKAGE_ROOT / d).rglob("*.py"))
    for p in [*files, *map(Path, extra)]:
        h.update(str(p.name).encode())
        h.update(p.read_bytes())
    return h.hexdigest()


class ResultCache:
    """Claim results on disk under a folder named by the source hash."""

    def __init__(self, key: str, folder: str | None = None):
        base = Path(folder or os.environ.get("EQAUDIT_CACHE") or Path.home() / ".cache" / "eqaudit")
        self.folder = base / key[:32]

    def _path(self, claim_id: str) -> Path:
        return self.folder / (hashlib.sha256(claim_id.encode()).hexdigest()[:32] + ".json")

    def get(self, claim_id: str) -> Result | None:
        try:
            return Result(**json.loads(self._path(claim_id).read_text(encoding="utf-8")))
        except (OSError, ValueError, TypeError):
            return None

    def put(self, result: Result) -> None:
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            tmp = self._path(result.id).with_suffix(".tmp")
            tmp.write_text(json.dumps(result.to_json(), ensure_ascii=False), encoding="utf-8")
            tmp.replace(self._path(result.id))
        except OSError:  # a read-only home is no reason to fail an audit
            pass
