"""Run the audit of many claims: from the cache where possible, in parallel processes.

Claims are independent, so the misses are judged by a pool of forked workers (each
result is deterministic, so the order of work never shows in the report).  Results
come back in claim order, as they are ready, for the progress output.
"""
from __future__ import annotations

import multiprocessing
import os
import time
from typing import Iterator

from .cache import ResultCache
from .claim import Claim
from .formula import FormulaError
from .result import Result
from .verdict import judge

_CLAIMS: list[Claim] = []  # set before the workers fork; read by _judge_one


def _judge_one(index: int) -> tuple[int, Result | str, float]:
    t = time.perf_counter()
    try:
        return index, judge(_CLAIMS[index]), time.perf_counter() - t
    except FormulaError as exc:
        return index, f"cannot read its formula: {exc}", time.perf_counter() - t


def default_jobs() -> int:
    return max(1, min(len(os.sched_getaffinity(0)), 8))


def audit(claims: list[Claim], cache: ResultCache | None, jobs: int) -> Iterator[tuple[int, Result | str, float, bool]]:
    """(index, result or error message, seconds, from cache) for every claim, in order."""
    global _CLAIMS
    cached = {i: cache.get(c.id) for i, c in enumerate(claims)} if cache else {}
    todo = [i for i in range(len(claims)) if cached.get(i) is None]
    _CLAIMS = claims
    if jobs > 1 and len(todo) > 1:
        pool = multiprocessing.get_context("fork").Pool(min(jobs, len(todo)))
        fresh = pool.imap(_judge_one, todo)
    else:
        pool, fresh = None, map(_judge_one, todo)
    try:
        for i in range(len(claims)):
            if cached.get(i) is not None:
                yield i, cached[i], 0.0, True
                continue
            index, result, seconds = next(fresh)
            assert index == i
            if cache and isinstance(result, Result):
                cache.put(result)
            yield i, result, seconds, False
    finally:
        if pool is not None:
            pool.terminate()
