"""The ``eqaudit`` command: ``audit``, ``check``, ``list``, ``show``, ``codegen``.

Exit status: 0 when the command ran (discrepancies are findings, not failures); 1 with
``--strict`` when a discrepancy or an unreadable claim (verdict ``error``) was found or a
``--check`` found drift; 2 on a usage error (bad formula, a limit or the ``check`` budget
exceeded, unknown claim, unreadable module, ``--out`` not writable); 3 on an internal error.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

USAGE, INTERNAL = 2, 3
DEFAULT_BUDGET = 120.0  # seconds of wall-clock time for one ``eqaudit check``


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


def _writable_folder(out: str) -> Path:
    """The report folder, created and probed for writing (raises OSError when it cannot be written)."""
    import tempfile
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryFile(dir=folder):
        pass
    return folder


def _audit(args) -> int:
    from .report import counts, write
    try:
        out = _writable_folder(args.out)
    except OSError as exc:  # before the audit: a read-only folder, a file, a folder under a file
        print(f"eqaudit: --out {args.out}: cannot write the report there: {exc.strerror or exc}", file=sys.stderr)
        return USAGE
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
    from .report import prepare
    from .run import audit
    cache = None if args.no_cache else ResultCache(source_hash(args.modules))
    t0 = time.perf_counter()
    results, hits, formulas = [], 0, {}
    width = len(str(len(claims)))
    for i, r, seconds, from_cache, converted in audit(claims, cache, args.jobs, prepare):
        head = f"[{i + 1:>{width}}/{len(claims)}] {claims[i].id}"
        hits += from_cache
        results.append(r)
        formulas.update(converted or {})
        if not args.quiet:
            print(f"{head:<{width * 2 + 38}} {r.verdict:<22} " + ("cached" if from_cache else f"{seconds:5.2f} s"),
                  file=sys.stderr, flush=True)
    from .findings import collect
    findings = collect(results, claims)
    md, js = write(results, out, findings, memo=not args.no_cache, formulas=formulas)
    print(_summary_table(results, findings))
    cnt = counts(results)
    print("\n" + ", ".join(f"{n} {v}" for v, n in cnt.items() if n) +
          f" — {len(results)} claims in {time.perf_counter() - t0:.1f} s" + (f" ({hits} from the cache)" if hits else ""))
    print(f"report: {md.with_name('index.html')}  {md}  {js}")
    return 1 if (args.strict and (cnt["discrepancy"] or cnt["error"])) else 0


WIDTH = 100  # the terminal tables fit this many columns


def _table(rows: list[tuple[str, ...]], caps: tuple[int, ...]) -> list[list[str]]:
    """Rows as aligned columns two spaces apart within :data:`WIDTH`, the lines of each row: a cell
    longer than its column's cap is cut with an ellipsis, the last column gets what is left and
    wraps under itself."""
    widths = [min(max(len(r[i]) for r in rows), cap) for i, cap in enumerate(caps)]
    last = max(20, WIDTH - sum(widths) - 2 * len(widths))
    indent = " " * (sum(widths) + 2 * len(widths))

    def cut(text, w):
        return text if len(text) <= w else text[:w - 1] + "…"

    out = []
    for r in rows:
        head = "".join(cut(c, w).ljust(w) + "  " for c, w in zip(r, widths))
        tail = _wrap(r[-1], last)
        out.append([(head + tail[0]).rstrip()] + [indent + t for t in tail[1:]])
    return out


def _summary_table(results, findings=()) -> str:
    """The count of findings by cause and of claims by verdict, each finding with its claims, then
    every claim: id, label, verdict, summary, in Unicode (r₈, not ``$r_{8}$``)."""
    from .report import counts
    from .unicodemath import latex_to_unicode, text_to_unicode
    from .webpage import CAUSE_LABEL
    lines = []
    if findings:
        by_cause = {}
        for f in findings:
            by_cause[f["cause"]] = by_cause.get(f["cause"], 0) + 1
        lines.append(f"{len(findings)} findings: " +
                     ", ".join(f"{n} {CAUSE_LABEL.get(k, k)}" for k, n in by_cause.items()))
        lines.append(f"{len(results)} claims: " + ", ".join(f"{n} {v}" for v, n in counts(results).items() if n))
        rows = [(f["id"], CAUSE_LABEL.get(f["cause"], f["cause"]), text_to_unicode(f["summary"])) for f in findings]
        for f, row in zip(findings, _table(rows, (28, 18))):
            lines += row
            lines += [("    claims: " + chunk) for chunk in _wrap(", ".join(f["claims"]), WIDTH - 12)]
        lines.append("")
    rows = [("claim", "label", "verdict", "summary")]
    rows += [(r.id, latex_to_unicode(r.equation), r.verdict + (f" ({r.up_to})" if r.up_to else ""),
              text_to_unicode(r.summary)) for r in results]
    return "\n".join(lines + [line for row in _table(rows, (28, 18, 22)) for line in row])


def _wrap(text: str, width: int) -> list[str]:
    import textwrap
    return textwrap.wrap(text, width, break_on_hyphens=False) or [""]


def _check(args) -> int:
    from .run import BudgetExceeded
    try:
        return _check_formula(args)
    except BudgetExceeded:
        print(f"eqaudit: the check exceeded its wall-clock budget of {args.budget:g} s (limit 'budget'; "
              "raise it with --budget SECONDS)", file=sys.stderr)
        return USAGE
    except (MemoryError, OverflowError) as exc:  # e.g. exp(exp(exp(exp(x)))): a value beyond any memory
        print(f"eqaudit: the formula's values are too large to compute at the model's points "
              f"({type(exc).__name__}; limit 'memory')", file=sys.stderr)
        return USAGE


def _check_formula(args) -> int:
    from .claim import PropertyTarget
    from .registry import find
    from .result import CX_LABELS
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
    from .formula import parse_like
    from .run import time_limit
    ns = claim.target().namespace
    with time_limit(args.budget):  # the formula's work; loading the claims is not the user's to pay for
        parse_like(args.formula, ns, claim.formula)
        r = judge(claim, formula=args.formula)
    print(f"{claim.id} {claim.label}: {r.verdict}" + (f" ({r.up_to})" if r.up_to else ""))
    print(r.summary)
    print(f"your formula: {r.published}")
    print(f"derived:      {r.derived}")
    if r.counterexample:
        cx = r.counterexample
        print("counterexample at " + ", ".join(f"{k} = {v}" for k, v in cx.get("point", {}).items()))
        for k in ("model", "published", "left", "right", "note"):
            if k in cx:
                print(f"  {CX_LABELS.get(k, k)}: {cx[k]}")
    for e in r.repairs:
        print(f"repair: {e}")
    return 1 if (args.strict and r.verdict == "discrepancy") else 0


def _list(args) -> int:
    rows = [("claim", "label", "section")] + [(c.id, c.label, c.section) for c in _claims(args.modules)]
    print("\n".join(line for row in _table(rows, (36, 30)) for line in row))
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


def _at_least_one(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {n}")
    return n


def _positive_seconds(text: str) -> float:
    try:
        s = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of seconds: {text!r}") from None
    if not 0 < s < 1e6:
        raise argparse.ArgumentTypeError(f"must be more than 0 and less than 1e6 seconds, not {text}")
    return s


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="eqaudit", description="Audit published formulas against first-principles derivations.")
    p.add_argument("--version", action="version", version=f"eqaudit {_version()}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    a = sub.add_parser("audit", help="run every claim and write report/index.html, audit.md and audit.json")
    a.add_argument("modules", nargs="*", help="claim modules to audit instead of the built-in papers")
    a.add_argument("--out", default="report", help="report folder (default: report)")
    a.add_argument("--only", action="append", metavar="PREFIX", help="only claims whose id starts with PREFIX")
    a.add_argument("--strict", action="store_true", help="exit 1 if any discrepancy is found")
    a.add_argument("-q", "--quiet", action="store_true", help="no per-claim progress lines")
    a.add_argument("--no-cache", action="store_true", help="recompute every claim (ignore and do not write the cache)")
    a.add_argument("-j", "--jobs", type=_at_least_one, default=None, metavar="N",
                   help="worker processes (default: the number of cores, at most 8)")
    a.set_defaults(func=_audit)
    c = sub.add_parser("check", help="audit your own formula against a claim's derivation")
    c.add_argument("claim", help="claim id, e.g. lzk.eq19")
    c.add_argument("formula", help="formula in eqaudit's plain syntax (see README), e.g. 'x = ...'")
    c.add_argument("--module", dest="modules", action="append", default=[], help="claim module to load")
    c.add_argument("--strict", action="store_true", help="exit 1 on a discrepancy")
    c.add_argument("--budget", type=_positive_seconds, default=DEFAULT_BUDGET, metavar="SECONDS",
                   help=f"wall-clock limit of the check (default: {DEFAULT_BUDGET:g}); exceeding it is a usage error")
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


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version("eqaudit")
    except PackageNotFoundError:
        return "unknown (not installed)"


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
