"""Wall time of the whole audit: cold (no cache), cached, and with SymPy's ground types.

    python bench/audit_time.py [--repeat N] [--only PREFIX ...]

Each run is a fresh process (so imports and derivations count). Prints a table and
writes bench/results/audit_time.json.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def timed(args: list[str], env: dict) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "eqaudit.cli", "audit", "-q", *args], cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env={**os.environ, **env})
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--only", action="append", default=[])
    a = ap.parse_args()
    only = [x for p in a.only for x in ("--only", p)]
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        out = ["--out", str(Path(tmp) / "report")]
        for ground in ("flint", "python"):
            env = {"SYMPY_GROUND_TYPES": ground}
            rows[f"cold, SymPy ground types = {ground}"] = [timed([*only, *out, "--no-cache"], env) for _ in range(a.repeat)]
        env = {"EQAUDIT_CACHE": str(Path(tmp) / "cache")}
        timed([*only, *out], env)  # fill the cache
        rows["cached (second run)"] = [timed([*only, *out], env) for _ in range(a.repeat)]
    print(f"{'run':<40} {'median s':>9} {'min s':>7}")
    for k, v in rows.items():
        print(f"{k:<40} {statistics.median(v):9.2f} {min(v):7.2f}")
    res = ROOT / "bench" / "results"
    res.mkdir(exist_ok=True)
    (res / "audit_time.json").write_text(json.dumps({k: {"median_s": statistics.median(v), "runs_s": v}
                                                     for k, v in rows.items()}, indent=2) + "\n")


if __name__ == "__main__":
    main()
