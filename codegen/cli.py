"""``eqaudit codegen`` (rewrite generated/) and ``eqaudit codegen --check`` (fail with a diff if stale)."""
from __future__ import annotations

import sys
from pathlib import Path


def _run(args) -> int:
    from .generate import GENERATED, check, write
    out = Path(args.out) if args.out else GENERATED
    if args.check:
        diff = check(out)
        if diff:
            sys.stdout.write(diff)
            print(f"eqaudit codegen --check: {out} is stale; run `eqaudit codegen`", file=sys.stderr)
            return 1
        print(f"eqaudit codegen --check: {out} is up to date")
        return 0
    try:
        written = write(out)
    except OSError as exc:  # a user's --out that cannot hold the files: say so, exit 2
        print(f"eqaudit codegen: --out {out}: cannot write the solvers there: {exc.strerror or exc}", file=sys.stderr)
        return 2
    for p in written:
        print(p)
    if args.build:
        from .bindings import build
        print(build(out))
    return 0


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("codegen", help="regenerate the C and NumPy solvers in generated/")
    p.add_argument("--check", action="store_true", help="regenerate into a temporary folder; exit 1 with a diff if stale")
    p.add_argument("--out", help="target folder (default: the repository's generated/)")
    p.add_argument("--build", action="store_true", help="also compile the shared library into <out>/build")
    p.set_defaults(func=_run)
