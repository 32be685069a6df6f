"""Wall time of the whole audit: cold (no cache), cached, and with SymPy's ground types.

    python bench/audit_time.py [--repeat N] [--only PREFIX ...]

Each run is a fresh process (so imports and derivations count). Prints a table, and the
share of the machine's CPU time the hypervisor took meanwhile (on a shared host the wall time
depends on it), and writes bench/results/audit_time.json.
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


def _cpu_ticks() -> list[int] | None:
    """The machine's CPU time counters (user, nice, system, idle, iowait, irq, softirq, steal, ...)."""
    try:
        return [int(x) for x in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    except (OSError, ValueError):
        return None


STEAL = []  # per run: the share of the machine's CPU time the hypervisor took (Linux's steal column)


def timed(args: list[str], env: dict) -> float:
    before, t = _cpu_ticks(), time.perf_counter()
    subprocess.run([sys.executable, "-m", "eqaudit.cli", "audit", "-q", *args], cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env={**os.environ, **env})
    wall, after = time.perf_counter() - t, _cpu_ticks()
    if before and after and len(before) > 7:
        d = [y - x for x, y in zip(before, after)]
        STEAL.append(d[7] / max(1, sum(d)))
    return wall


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
    steal = f"{100 * statistics.median(STEAL):.1f} %" if STEAL else "unknown"
    print(f"CPU time taken by the hypervisor during the runs (steal, median): {steal}")
    res = ROOT / "bench" / "results"
    res.mkdir(exist_ok=True)
    out = {k: {"median_s": statistics.median(v), "runs_s": v} for k, v in rows.items()}
    out["steal"] = {"median": statistics.median(STEAL) if STEAL else None, "runs": STEAL}
    (res / "audit_time.json").write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
