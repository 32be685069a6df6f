"""The ``eqaudit`` command: ``audit``, ``check``, ``list``, ``show``, ``codegen``.

Exit status: 0 when the command ran (discrepancies are findings, not failures); 1 with
``--strict`` when a discrepancy was found or a ``--check`` found drift; 2 on a usage
error (bad formula, unknown claim, unreadable module); 3 on an internal error.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

USAGE, INTERNAL = 2, 3


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's default exit code is 2 already; keep the message short
        self.print_usage(sys.stderr)
        self.exit(USAGE, f"eqaudit: error: {message}\n")


def _claims(modules: list[str]):
    from .registry import builtin_claims, check_unique, load_module
    claims = []
    for m in modules:
        claims += load_module(m)
    if not modules:
        claims = builtin_claims()
    check_unique(claims)
    return claims


def _audit(args) -> int:
    from .report import counts, write
    claims = _claims(args.modules)
    if args.jobs is None:
        from .run import default_jobs
        args.jobs = default_jobs()
    if args.only:
        claims = [c for c in claims if c.id.startswith(tuple(args.only))]
        if not claims:
            print(f"eqaudit: no claim id starts with {', '.join(args.only)}", file=sys.stderr)
            return USAGE
    from .cache import ResultCache, source_hash
    from .run import audit
    cache = None if args.no_cache else ResultCache(source_hash(args.modules))
    t0 = time.perf_counter()
    results, errors, hits = [], 0, 0
    width = len(str(len(claims)))
    for i, r, seconds, from_cache in audit(claims, cache, args.jobs):
        head = f"[{i + 1:>{width}}/{len(claims)}] {claims[i].id}"
        if isinstance(r, str):
            errors += 1
            print(f"{head}: {r}", file=sys.stderr)
            continue
        hits += from_cache
        results.append(r)
        if not args.quiet:
            print(f"{head:<{width * 2 + 38}} {r.verdict:<22} " + ("cached" if from_cache else f"{seconds:5.2f} s"),
                  file=sys.stderr, flush=True)
    md, js = write(results, Path(args.out))
    print(_summary_table(results))
    cnt = counts(results)
    print("\n" + ", ".join(f"{n} {v}" for v, n in cnt.items() if n) +
          f" — {len(results)} claims in {time.perf_counter() - t0:.1f} s" + (f" ({hits} from the cache)" if hits else ""))
    print(f"report: {md}  {js}")
    if errors:
        return USAGE
    return 1 if (args.strict and cnt["discrepancy"]) else 0


def _summary_table(results) -> str:
    w = max((len(r.id) for r in results), default=10)
    lines = [f"{'claim':<{w}}  {'label':<16}  {'verdict':<22}  summary"]
    for r in results:
        s = r.summary if len(r.summary) <= 90 else r.summary[:87] + "..."
        lines.append(f"{r.id:<{w}}  {r.equation[:16]:<16}  {r.verdict:<22}  {s}")
    return "\n".join(lines)


def _check(args) -> int:
    from .claim import PropertyTarget
    from .registry import find
    from .verdict import judge
    claims = _claims(args.modules)
    claim = find(claims, args.claim)
    target = claim.target()
    if isinstance(target, PropertyTarget):
        if not target.check_target:
            print(f"eqaudit: {claim.id} is a statement, not a formula; nothing to check a formula against",
                  file=sys.stderr)
            return USAGE
        claim = find(claims, target.check_target)
    r = judge(claim, formula=args.formula)
    print(f"{claim.id} {claim.label}: {r.verdict}" + (f" ({r.up_to})" if r.up_to else ""))
    print(r.summary)
    print(f"your formula: {r.published}")
    print(f"derived:      {r.derived}")
    if r.counterexample:
        cx = r.counterexample
        print("counterexample at " + ", ".join(f"{k} = {v}" for k, v in cx.get("point", {}).items()))
        for k in ("model", "published", "note"):
            if k in cx:
                print(f"  {k}: {cx[k]}")
    for e in r.repairs:
        print(f"repair: {e}")
    return 1 if (args.strict and r.verdict == "discrepancy") else 0


def _list(args) -> int:
    for c in _claims(args.modules):
        print(f"{c.id:<36} {c.label:<18} {c.section}")
    return 0


def _show(args) -> int:
    from .registry import find
    c = find(_claims(args.modules), args.claim)
    print(f"{c.id}  {c.label}  ({c.source}, {c.section})")
    print(f"printed:     {c.latex}")
    print(f"transcribed: {c.formula}")
    if c.hypotheses:
        print("hypotheses:  " + "; ".join(c.hypotheses))
    if c.transcription:
        print(f"transcription note: {c.transcription}")
    t = c.target()
    names = getattr(t, "namespace", None)
    if names is not None:
        from .formula import alias
        print("names:       " + " ".join(sorted(alias(s.name) for s in names.symbols)))
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="eqaudit", description="Audit published formulas against first-principles derivations.")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    a = sub.add_parser("audit", help="run every claim and write report/audit.md and report/audit.json")
    a.add_argument("modules", nargs="*", help="claim modules to audit instead of the built-in papers")
    a.add_argument("--out", default="report", help="report folder (default: report)")
    a.add_argument("--only", action="append", metavar="PREFIX", help="only claims whose id starts with PREFIX")
    a.add_argument("--strict", action="store_true", help="exit 1 if any discrepancy is found")
    a.add_argument("-q", "--quiet", action="store_true", help="no per-claim progress lines")
    a.add_argument("--no-cache", action="store_true", help="recompute every claim (ignore and do not write the cache)")
    a.add_argument("-j", "--jobs", type=int, default=None, metavar="N",
                   help="worker processes (default: the number of cores, at most 8)")
    a.set_defaults(func=_audit)
    c = sub.add_parser("check", help="audit your own formula against a claim's derivation")
    c.add_argument("claim", help="claim id, e.g. lzk.eq19")
    c.add_argument("formula", help="formula in eqaudit's plain syntax (see README), e.g. 'x = ...'")
    c.add_argument("--module", dest="modules", action="append", default=[], help="claim module to load")
    c.add_argument("--strict", action="store_true", help="exit 1 on a discrepancy")
    c.set_defaults(func=_check)
    ls = sub.add_parser("list", help="list the claim ids")
    ls.add_argument("modules", nargs="*")
    ls.set_defaults(func=_list)
    sh = sub.add_parser("show", help="show one claim as printed and transcribed, with the names it may use")
    sh.add_argument("claim")
    sh.add_argument("--module", dest="modules", action="append", default=[])
    sh.set_defaults(func=_show)
    _add_codegen(sub)
    from . import coverage, extract, scaffold
    for tool in (scaffold, extract, coverage):
        tool.add_parser(sub)
    return p


def _add_codegen(sub) -> None:
    try:
        from eqaudit.codegen.cli import add_parser
    except ImportError:
        return
    add_parser(sub)


def main(argv: list[str] | None = None) -> int:
    from .formula import FormulaError
    from .registry import RegistryError
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (FormulaError, RegistryError) as exc:
        print(f"eqaudit: {exc}", file=sys.stderr)
        return USAGE
    except KeyboardInterrupt:
        print("eqaudit: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `eqaudit audit | head`: the reader left, nothing to report
        sys.stderr.close()
        return 0
    except Exception as exc:  # an internal error: say so briefly, never a user-facing traceback
        print(f"eqaudit: internal error: {type(exc).__name__}: {exc} (set EQAUDIT_DEBUG=1 for the traceback)",
              file=sys.stderr)
        import os
        if os.environ.get("EQAUDIT_DEBUG"):
            raise
        return INTERNAL


if __name__ == "__main__":
    sys.exit(main())
