"""``eqaudit coverage [MODULE.py]``: which numbered equations and stated results have a claim.

Per paper (the claim id prefix), the paper's text is read with :mod:`eqaudit.extract`; an
equation is covered when a claim's ``label`` names it (``"(18)"``, ``"(65)-(66)"``,
``"(22), (23)"``) or a claim's ``seed_lines`` overlap its lines, and a stated result
(``Theorem 2.1``, ``Lemma II``) when a claim's label, id or section names it.  A module (or
a built-in paper's package) may mark numbered equations that are definitions, which need no
claim: ``DEFINITIONS = {"(16)": "introduces x = tan(θ/2)"}``; and name its text:
``SEED = "paper.txt"`` (relative to the module; else the claims' ``source`` is looked up).
"""
from __future__ import annotations

import importlib
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

from .claim import Claim
from .extract import Item, extract

ROMAN = {"i": 1, "ii": 2, "iii": 3, "iv": 4, "v": 5, "vi": 6, "vii": 7, "viii": 8, "ix": 9, "x": 10}
_NAMED = re.compile(r"(theorem|lemma|proposition|corollary|claim|result|assumption|definition)\s*"
                    r"([0-9]+(?:\.[0-9]+)*|[ivx]+)\b", re.IGNORECASE)


@dataclass
class Paper:
    """One paper's claims and the part of a text it was printed in."""

    name: str
    claims: list[Claim]
    text: Path | None
    definitions: dict[str, str] = field(default_factory=dict)
    part: int | None = None


@dataclass(frozen=True)
class Coverage:
    """What the claims of one paper cover."""

    paper: str
    text: str
    equations: list[Item]
    statements: list[Item]
    claimed: dict[str, list[str]]        # equation label -> ids of the claims naming it
    stated: dict[str, list[str]]         # statement label -> ids of the claims naming it
    definitions: dict[str, str]          # unclaimed definitions: label -> why no claim is needed
    foreign: dict[str, list[str]]        # labels named by claims but not found in the text

    @property
    def missing(self) -> list[Item]:
        return [e for e in self.equations if e.label not in self.claimed and e.label not in self.definitions]

    @property
    def missing_statements(self) -> list[Item]:
        return [s for s in self.statements if s.label not in self.stated]


def labels_of(label: str) -> list[str]:
    """Equation labels a claim's label names: ``"(65)-(66)"`` -> ``["(65)", "(66)"]``."""
    out = []
    for m in re.finditer(r"\((\d+)\)\s*[-–]\s*\((\d+)\)", label):
        out += [f"({k})" for k in range(int(m.group(1)), int(m.group(2)) + 1)]
    out += [f"({n})" for n in re.findall(r"\((\d+[a-z]?)\)", label)]
    return sorted(set(out), key=out.index)


def statement_key(text: str) -> set[str]:
    """Normalised names of stated results in ``text``: ``"Theorem II, R"`` -> ``{"theorem 2"}``."""
    keys = set()
    for kind, num in _NAMED.findall(text):
        keys.add(f"{kind.lower()} {ROMAN.get(num.lower(), num.lower())}")
    return keys


def measure(paper: Paper) -> Coverage:
    """Match a paper's claims against the numbered items of its text."""
    items = extract(paper.text, transcriptions=False) if paper.text else []
    if paper.part is not None:
        items = [i for i in items if i.part == paper.part]
    equations = list({i.label: i for i in reversed(items) if i.kind == "equation"}.values())[::-1]  # first of each label
    statements = [i for i in items if i.kind == "statement"]
    in_text = {e.label for e in equations}
    claimed: dict[str, list[str]] = {}
    foreign: dict[str, list[str]] = {}
    for c in paper.claims:
        named = labels_of(c.label)
        for lab in named:
            (claimed if lab in in_text else foreign).setdefault(lab, []).append(c.id)
        if c.seed_lines:
            lo, hi = c.seed_lines
            for e in equations:
                if e.lines[0] <= hi and lo <= e.lines[1] and e.label not in named:
                    claimed.setdefault(e.label, []).append(c.id)
    stated: dict[str, list[str]] = {}
    for s in statements:
        key = statement_key(s.label)
        ids = [c.id for c in paper.claims
               if key & statement_key(f"{c.label} {c.section} {c.id.replace('.', ' ')}")]
        if ids:
            stated[s.label] = ids
    definitions = {k: v for k, v in paper.definitions.items() if k not in claimed}
    return Coverage(paper.name, str(paper.text) if paper.text else "", equations, statements, claimed, stated,
                    definitions, foreign)


def _prefix(claim: Claim) -> str:
    return claim.id.split(".", 1)[0]


def _source_file(claims: list[Claim], folders: list[Path]) -> Path | None:
    for c in claims:
        name = c.source.split()[0] if c.source else ""
        for folder in folders:
            if name and (folder / name).is_file():
                return folder / name
    return None


def _assign_parts(papers: list[Paper]) -> None:
    """Papers that share a text with several parts take them by their seed lines, else in order."""
    by_text: dict[Path, list[Paper]] = {}
    for p in papers:
        if p.text:
            by_text.setdefault(p.text, []).append(p)
    for text, group in by_text.items():
        items = extract(text, transcriptions=False)
        parts = sorted({i.part for i in items})
        if len(parts) < 2:
            continue
        starts = {k: min(i.lines[0] for i in items if i.part == k) for k in parts}
        for order, p in enumerate(group):
            lines = [c.seed_lines[0] for c in p.claims if c.seed_lines]
            if lines:
                votes = [max((k for k in parts if starts[k] <= ln), default=0) for ln in lines]
                p.part = max(set(votes), key=votes.count)
            else:
                p.part = parts[min(order, len(parts) - 1)]


def builtin_papers() -> list[Paper]:
    """The built-in papers, each with its seed text from ``claims/seeds``."""
    from eqaudit.claims import PAPERS
    seeds = Path(importlib.import_module("eqaudit.claims").__file__).parent / "seeds"
    papers = []
    for name in PAPERS:
        pkg = importlib.import_module(f"eqaudit.claims.{name}")
        papers.append(Paper(name, list(pkg.CLAIMS), _source_file(pkg.CLAIMS, [seeds]),
                            dict(getattr(pkg, "DEFINITIONS", {}))))
    _assign_parts(papers)
    return papers


def module_papers(path: str) -> list[Paper]:
    """The papers of a user's claims module (one per claim id prefix)."""
    from .registry import load_module
    claims = load_module(path)
    module = sys.modules.get(f"eqaudit_user_{Path(path).stem}")
    folder = Path(path).resolve().parent
    seed = getattr(module, "SEED", None)
    text = (folder / seed) if seed else None
    definitions = dict(getattr(module, "DEFINITIONS", {}))
    groups: dict[str, list[Claim]] = {}
    for c in claims:
        groups.setdefault(_prefix(c), []).append(c)
    papers = [Paper(name, cs, text if text and text.is_file() else _source_file(cs, [folder, Path.cwd()]),
                    definitions) for name, cs in groups.items()]
    _assign_parts(papers)
    return papers


def _lines(items: list[Item]) -> str:
    return ", ".join(f"{i.label} (line {i.lines[0]})" for i in items)


def render(cov: Coverage) -> str:
    """The coverage of one paper as text."""
    if not cov.text:
        return f"{cov.paper}: no text found (set SEED = 'paper.txt' in the module, or name the file in Claim.source)"
    eq, st = cov.equations, cov.statements
    first = min((i.lines[0] for i in eq + st), default=0)
    last = max((i.lines[1] for i in eq + st), default=0)
    claimed = sum(e.label in cov.claimed for e in eq)
    n_claims = len({i for ids in cov.claimed.values() for i in ids})
    out = [f"{cov.paper}  ({Path(cov.text).name}, lines {first}-{last})",
           f"  numbered equations: {len(eq)} in the text, {claimed} with a claim ({n_claims} claims name them), "
           f"{len(cov.definitions)} marked as definitions, {len(cov.missing)} without a claim"]
    if cov.missing:
        out.append("    without a claim: " + _lines(cov.missing))
    if cov.definitions:
        out.append("    definitions: " + "; ".join(f"{k} {v}" for k, v in cov.definitions.items()))
    if cov.foreign:
        out.append("    named by claims but not found as a numbered display of the text: "
                   + ", ".join(f"{k} ({', '.join(v)})" for k, v in cov.foreign.items()))
    out.append(f"  stated results: {len(st)} in the text, {len(cov.stated)} with a claim, "
               f"{len(cov.missing_statements)} without a claim")
    if cov.stated:
        out.append("    with a claim: " + ", ".join(f"{k} ({len(v)} claims)" for k, v in cov.stated.items()))
    if cov.missing_statements:
        out.append("    without a claim: " + _lines(cov.missing_statements))
    return "\n".join(out)


def _run(args) -> int:
    from .registry import RegistryError
    try:
        papers = [p for m in args.modules for p in module_papers(m)] if args.modules else builtin_papers()
    except RegistryError as exc:
        print(f"eqaudit: {exc}", file=sys.stderr)
        return 2
    print("\n\n".join(render(measure(p)) for p in papers))
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser("coverage", help="per paper: the numbered equations and stated results without a claim")
    p.add_argument("modules", nargs="*", help="claim modules (default: the built-in papers)")
    p.set_defaults(func=_run)
