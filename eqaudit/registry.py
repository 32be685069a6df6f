"""Where claims come from: the built-in papers, or a user's own module."""
from __future__ import annotations

import difflib
import importlib
import importlib.util
import os
import sys
from pathlib import Path

from .claim import Claim


class RegistryError(ValueError):
    """A claim module that cannot be loaded, or an unknown claim id."""


def builtin_claims() -> list[Claim]:
    """Every registered claim of the built-in papers, in paper order."""
    from eqaudit.claims import PAPERS
    out: list[Claim] = []
    for name in PAPERS:
        out += importlib.import_module(f"eqaudit.claims.{name}").CLAIMS
    return out


def load_module(path: str) -> list[Claim]:
    """The ``CLAIMS`` list of a user's module file (``eqaudit audit path/to/module.py``)."""
    p = Path(path)
    if not p.is_file():
        raise RegistryError(f"no such file: {path}")
    spec = importlib.util.spec_from_file_location(f"eqaudit_user_{p.stem}", p)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    from . import guards
    try:
        guards.importable(p, spec.loader.exec_module, module)
    except SyntaxError as exc:
        raise RegistryError(f"{path}:{exc.lineno}: syntax error: {exc.msg}") from None
    except Exception as exc:
        raise RegistryError(f"{path}: cannot load the module: {type(exc).__name__}: {exc}") from None
    claims = getattr(module, "CLAIMS", None)
    if not isinstance(claims, (list, tuple)) or not all(isinstance(c, Claim) for c in claims):
        raise RegistryError(f"{path}: the module must define CLAIMS, a list of eqaudit.Claim")
    return guards.check(list(claims), path)


def check_unique(claims: list[Claim]) -> None:
    seen = set()
    for c in claims:
        if c.id in seen:
            raise RegistryError(f"duplicate claim id: {c.id}")
        seen.add(c.id)


def find(claims: list[Claim], claim_id: str) -> Claim:
    """The claim with this id, or an error naming the nearest ids."""
    by_id = {c.id: c for c in claims}
    if claim_id in by_id:
        return by_id[claim_id]
    ids = list(by_id)
    spelled = difflib.get_close_matches(claim_id, ids, n=5, cutoff=0.6)
    common = max((len(os.path.commonprefix([claim_id, i])) for i in ids), default=0)
    prefixed = [i for i in ids if common and i.startswith(claim_id[:common])][:5]
    msg = f"unknown claim id: {claim_id}"
    if spelled:
        msg += "; nearest: " + ", ".join(spelled)
    if prefixed:
        msg += "; by prefix: " + ", ".join(prefixed)
    if not (prefixed or spelled):
        papers = dict.fromkeys(i.split(".", 1)[0] + "." for i in ids)
        msg += "; claim ids start with " + ", ".join(papers) + " (eqaudit list shows them all)"
    raise RegistryError(msg)
