"""Mutation score of the engine: plant typos into every confirmed equation claim and judge each mutant.

    python bench/mutation.py [--per-claim N] [-j JOBS] [--only PREFIX ...]

The planted edits are those of :mod:`eqaudit.mutants` (a symbol for another of its family, two
symbols swapped, a term's or the whole side's sign, an exponent ± 1 or negated, a matrix
transposed, a factor 2 or 1/2).  Writes bench/results/mutation.json with
``{"mutants": N, "equivalent": E, "detected": D, "exact_repair": R, "seconds": S}`` plus the
figures by kind and every mutant that was not detected; prints a table by kind.  Goals: every
non-equivalent mutant detected (D = N - E) and R >= 0.95 (N - E).
"""
from __future__ import annotations

import argparse
import importlib
import json
import multiprocessing
import sys
import time
from collections import defaultdict
from pathlib import Path

from eqaudit.cache import ResultCache, source_hash
from eqaudit.claim import Claim, Target
from eqaudit.mutants import judge_mutant, mutants
from eqaudit.registry import builtin_claims
from eqaudit.run import audit, default_jobs

ROOT = Path(__file__).resolve().parents[1]


_CHOSEN: list[Claim] = []  # set before the workers fork (claims hold functions: not picklable)


def _rows(job: tuple[int, int]) -> list[dict]:
    """Plant the mutants of one claim and judge them (in a worker: claims share no work)."""
    i, per_claim = job
    return [judge_mutant(m) for m in mutants(_CHOSEN[i], per_claim)]


def _papers(names: set[str]) -> list:
    """The built-in claims, or only those of the named papers (``--only lzk.`` loads lzk alone)."""
    if not names:
        return builtin_claims()
    return [c for n in sorted(names) for c in importlib.import_module(f"eqaudit.claims.{n}").CLAIMS]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--per-claim", type=int, default=15, help="mutants drawn per claim at most (default 15)")
    ap.add_argument("-j", "--jobs", type=int, default=default_jobs())
    ap.add_argument("--only", action="append", default=[], metavar="PREFIX")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "mutation.json"))
    a = ap.parse_args()
    t0 = time.perf_counter()
    claims = [c for c in _papers({p.split(".")[0] for p in a.only}) if not a.only or c.id.startswith(tuple(a.only))]
    verdicts = {c.id: r.verdict for (_, r, _, _, _), c in zip(audit(claims, ResultCache(source_hash()), a.jobs), claims)}
    chosen = [c for c in claims if verdicts[c.id] == "confirmed" and isinstance(c.target(), Target)]
    print(f"mutants of {len(chosen)} confirmed equation claims, up to {a.per_claim} each", file=sys.stderr)
    _CHOSEN[:] = chosen
    with multiprocessing.get_context("fork").Pool(a.jobs) as pool:
        rows = []
        for k, claim_rows in enumerate(pool.imap(_rows, [(i, a.per_claim) for i in range(len(chosen))]), 1):
            rows += claim_rows
            if k % 10 == 0 or k == len(chosen):
                print(f"[{k}/{len(chosen)} claims, {len(rows)} mutants] {time.perf_counter() - t0:6.1f} s",
                      file=sys.stderr, flush=True)
    by_kind = defaultdict(lambda: {"mutants": 0, "equivalent": 0, "detected": 0, "exact_repair": 0})
    for r in rows:
        for key in ("all", r["kind"]):
            k = by_kind[key]
            k["mutants"] += 1
            k["equivalent"] += r["equivalent"]
            k["detected"] += r["detected"]
            k["exact_repair"] += r["exact_repair"]
    total = by_kind.pop("all")
    doc = {**total, "seconds": round(time.perf_counter() - t0, 1), "claims": len(chosen), "per_claim": a.per_claim,
           "by_kind": dict(sorted(by_kind.items())),
           "missed": [r for r in rows if not r["equivalent"] and not r["detected"]],
           "no_exact_repair": [r for r in rows if r["detected"] and not r["exact_repair"]]}
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(doc, indent=2, ensure_ascii=False) + "\n")
    print(f"| kind | mutants | equivalent | detected | exact repair |\n|---|---:|---:|---:|---:|")
    for name, k in [*doc["by_kind"].items(), ("all", total)]:
        live = k["mutants"] - k["equivalent"]
        print(f"| {name} | {k['mutants']} | {k['equivalent']} | {k['detected']} / {live} | "
              f"{k['exact_repair']} ({k['exact_repair'] / max(live, 1):.1%}) |")
    print(f"{doc['seconds']} s; written {a.out}", file=sys.stderr)
    live = total["mutants"] - total["equivalent"]
    return 0 if total["detected"] == live and total["exact_repair"] >= 0.95 * live else 1


if __name__ == "__main__":
    sys.exit(main())
