"""Shared pieces of the benchmark scripts: the peers (optional), timing, error summaries,
tables (ratios first) and the JSON record with the machine and the versions.

Every script times all solvers on the same instances in one process; a time is the best of
``repeat`` runs (the least disturbed one on a shared machine), per instance.
"""
from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"


def peers() -> dict:
    """The optional peers that are installed: {"cv2": module, "poselib": module}
    (``pip install -e '.[bench]'`` installs both)."""
    out = {}
    for name in ("cv2", "poselib"):
        try:
            out[name] = __import__(name)
        except ImportError:
            print(f"note: {name} is not installed (pip install -e '.[bench]'); its rows are left out")
    return out


def best_time(fn: Callable[[], object], repeat: int = 5) -> float:
    """The smallest wall time of ``repeat`` calls of ``fn`` (seconds)."""
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def per_item_ns(fn: Callable[[], object], n: int, repeat: int = 5) -> float:
    """Best time of ``fn`` (which handles ``n`` instances), in ns per instance."""
    return best_time(fn, repeat) / n * 1e9


def distribution(err: np.ndarray) -> dict:
    """median / 99th percentile / max of the finite errors, and how many were not finite."""
    err = np.asarray(err, dtype=float)
    fin = err[np.isfinite(err)]
    q = (lambda p: float(np.quantile(fin, p))) if len(fin) else (lambda p: float("nan"))
    return {"median": q(0.5), "p99": q(0.99), "max": float(fin.max()) if len(fin) else float("nan"),
            "not_found": int((~np.isfinite(err)).sum())}


def machine() -> dict:
    """The machine and the versions the numbers were measured with."""
    import numpy
    info = {"python": platform.python_version(), "numpy": numpy.__version__, "platform": platform.platform(),
            "cpus": os.cpu_count(), "OPENBLAS_CORETYPE": os.environ.get("OPENBLAS_CORETYPE")}
    try:
        info["cpu"] = next(line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name"))
    except (OSError, StopIteration):
        info["cpu"] = platform.processor()
    for name, attr in (("cv2", "__version__"), ("poselib", "__version__"), ("mpmath", "__version__")):
        try:
            info[name] = getattr(__import__(name), attr)
        except ImportError:
            info[name] = None
    try:
        info["gcc"] = subprocess.run(["gcc", "-dumpfullversion"], capture_output=True, text=True).stdout.strip()
    except OSError:
        info["gcc"] = None
    try:
        info["blas"] = numpy.show_config(mode="dicts")["Build Dependencies"]["blas"]["name"]
    except Exception:  # older numpy: no dict mode
        info["blas"] = None
    return info


def table(rows: list[dict], columns: list[tuple[str, str, str]], title: str = "") -> str:
    """A plain-text table: ``columns`` are (key, header, format) and rows are dicts."""
    head = [h for _, h, _ in columns]
    cells = [[("" if r.get(k) is None else format(r[k], f) if f else str(r[k])) for k, _, f in columns] for r in rows]
    width = [max(len(h), *(len(c[i]) for c in cells)) for i, h in enumerate(head)]
    lines = [title] if title else []
    lines.append("  ".join(h.ljust(w) for h, w in zip(head, width)))
    lines.append("  ".join("-" * w for w in width))
    lines += ["  ".join(c.ljust(w) for c, w in zip(row, width)) for row in cells]
    return "\n".join(lines)


def write(name: str, payload: dict) -> Path:
    """bench/results/<name>.json with the machine record and the command line added."""
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = RESULTS / f"{name}.json"
    payload = {"command": " ".join(["python", *sys.argv]), "machine": machine(), **payload}
    path.write_text(json.dumps(payload, indent=2, default=float) + "\n")
    return path


def c_ns(mode: str, inputs: np.ndarray, *args: int, repeat: int = 5, isa: int | None = None) -> float | None:
    """ns per instance of a kernel timed in C (bench/c/kernel_time.c, no Python in the loop):
    ``mode`` "roots" (args: degree), "motion" (eq_planar_motion_batch_isa in variant ``isa``,
    default the dispatcher's) or "svd" (eq_svd3 of the same A alone);
    None if gcc is missing."""
    from eqaudit.codegen.bindings import CFLAGS, BuildError, library
    try:
        so = library().path  # the library with its vector batch variants (codegen/simd.py)
        exe = ROOT / "bench" / "c" / "build" / f"kernel_time-{so.stem}"
        src = ROOT / "bench" / "c" / "kernel_time.c"
        exe.parent.mkdir(exist_ok=True)
        if not exe.exists() or src.stat().st_mtime > exe.stat().st_mtime:
            subprocess.run(["gcc", *CFLAGS, f"-I{ROOT / 'generated'}", "-o", str(exe), str(src), str(so),
                            f"-Wl,-rpath,{so.parent}", "-lm"], check=True)
    except (OSError, subprocess.CalledProcessError, BuildError):
        return None
    data = np.ascontiguousarray(inputs, dtype=np.float64)
    extra = [] if isa is None else [str(isa)]
    out = subprocess.run([str(exe), mode, *map(str, args), str(len(data)), str(repeat), *extra], input=data.tobytes(),
                         capture_output=True, check=True).stdout
    return float(out.split()[0])
