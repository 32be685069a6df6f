"""Run the audit of many claims: from the cache where possible, in parallel processes.

Claims are independent, so the misses are judged by a pool of forked workers (each
result is deterministic, so the order of work never shows in the report).  The claims
of one paper share its derivations, which each process memoises, so a paper's claims
go to one worker (:func:`work_units`): split across two, the shared models would be
derived twice.  Results come back in claim order, as they are ready, for the progress
output.  A claim whose transcription cannot be read is a result too (verdict ``error``).
:func:`time_limit` bounds the wall-clock time of one ``eqaudit check``.
"""
from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import sys
import time
from typing import Callable, Iterator

from sympy.core import random as sympy_random

from .cache import ResultCache
from .claim import Claim
from .formula import FormulaError
from .outcome import base_result
from .result import Result
from .scene import seed_of
from .verdict import judge

_CLAIMS: list[Claim] = []  # set before the workers fork; read by _judge_one
_PREPARE: Callable[[Result], object] | None = None  # likewise
_OUTCOMES = None  # the workers' queue of (index, result, seconds, prepared), likewise


def unreadable(claim: Claim, exc: FormulaError) -> Result:
    """The ``error`` result of a claim whose transcription cannot be read (it stays in the report and counts)."""
    where = f" (column {exc.position + 1})" if exc.position is not None else ""
    return base_result(claim, "error", claim.formula or "", "", f"Cannot read the formula: {str(exc).splitlines()[0]}{where}.")


def _judge(claim: Claim) -> Result:
    sympy_random.seed(seed_of(claim.id))  # SymPy's random choices (e.g. in factor) repeat, and so does the time
    try:
        return judge(claim)
    except FormulaError as exc:
        return unreadable(claim, exc)
    except (MemoryError, OverflowError) as exc:  # e.g. exp(exp(exp(exp(x)))) in a user's transcription
        too_large = FormulaError(f"its values are too large to compute at the model's points "
                                 f"({type(exc).__name__}; limit 'memory')")
        return unreadable(claim, too_large)


def _judge_one(index: int) -> tuple[int, Result, float, object]:
    t = time.perf_counter()
    result = _judge(_CLAIMS[index])
    seconds = time.perf_counter() - t
    return index, result, seconds, _PREPARE(result) if _PREPARE is not None else None


def _judge_unit(indices: list[int]) -> None:
    """Judge one work unit in a worker, sending each claim's outcome to the parent as it is ready."""
    for i in indices:
        _OUTCOMES.put(_judge_one(i))


def paper_of(claim_id: str) -> str:
    """The paper a claim belongs to: the first component of its id (``th2`` for ``th2.eq15``)."""
    return claim_id.split(".", 1)[0]


def work_units(claims: list[Claim], todo: list[int], jobs: int) -> list[list[int]]:
    """The claims to judge, in units for the workers: one unit per paper, the papers with the most
    claims first (so that the last unit to finish is a small one) and each in claim order, or one
    unit per claim when there are fewer papers than workers (then sharing would leave a worker idle)."""
    units: dict[str, list[int]] = {}
    for i in todo:
        units.setdefault(paper_of(claims[i].id), []).append(i)
    if len(units) < jobs:
        return [[i] for i in todo]
    return sorted(units.values(), key=len, reverse=True)


class BudgetExceeded(BaseException):
    """The wall-clock budget ran out (a BaseException, so that no ``except Exception`` in a library swallows it)."""


@contextlib.contextmanager
def time_limit(seconds: float):
    """Raise :class:`BudgetExceeded` in the main thread once ``seconds`` of wall-clock time have passed.

    The alarm repeats every 0.1 s after it first fires, in case a library catches it anyway; where
    Python cannot raise it (in a finaliser or a garbage-collector callback) it is not reported.
    """
    def expire(signum, frame):
        raise BudgetExceeded(seconds)

    def unraisable(info):
        if not isinstance(info.exc_value, BudgetExceeded):
            hook(info)

    hook, sys.unraisablehook = sys.unraisablehook, unraisable
    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds, 0.1)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        sys.unraisablehook = hook


def default_jobs() -> int:
    return max(1, min(len(os.sched_getaffinity(0)), 8))


def audit(claims: list[Claim], cache: ResultCache | None, jobs: int,
          prepare: Callable[[Result], object] | None = None) -> Iterator[tuple[int, Result, float, bool, object]]:
    """(index, result, seconds, from cache, prepared) for every claim, in order (an unreadable claim:
    verdict ``error``); ``prepared`` is ``prepare(result)`` computed by the worker that judged the
    claim (None for a cached result), e.g. the report's rendering of it, so that it runs in parallel."""
    global _CLAIMS, _PREPARE, _OUTCOMES
    cached = {i: cache.get(c.id) for i, c in enumerate(claims)} if cache else {}
    todo = [i for i in range(len(claims)) if cached.get(i) is None]
    _CLAIMS, _PREPARE = claims, prepare
    if jobs > 1 and len(todo) > 1:
        context = multiprocessing.get_context("fork")
        _OUTCOMES = context.SimpleQueue()
        pool = context.Pool(min(jobs, len(todo)))
        for unit in work_units(claims, todo, jobs):
            pool.apply_async(_judge_unit, (unit,), error_callback=_OUTCOMES.put)
        fresh = _in_order(_OUTCOMES, todo)
    else:
        pool, fresh = None, map(_judge_one, todo)
    try:
        for i in range(len(claims)):
            if cached.get(i) is not None:
                yield i, cached[i], 0.0, True, None
                continue
            index, result, seconds, prepared = next(fresh)
            assert index == i
            if cache:
                cache.put(result)
            yield i, result, seconds, False, prepared
    finally:
        if pool is not None:
            pool.terminate()


def _in_order(outcomes, todo: list[int]) -> Iterator[tuple[int, Result, float, object]]:
    """The workers' outcomes for ``todo``, in that order (an exception a worker raised is raised here)."""
    ready: dict[int, tuple[int, Result, float, object]] = {}
    for i in todo:
        while i not in ready:
            outcome = outcomes.get()
            if isinstance(outcome, BaseException):
                raise outcome
            ready[outcome[0]] = outcome
        yield ready.pop(i)
