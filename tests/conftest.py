"""Shared fixtures: every built-in claim audited once per test session."""
from __future__ import annotations

import pytest

from eqaudit.registry import builtin_claims
from eqaudit.verdict import judge


@pytest.fixture(scope="session", autouse=True)
def _private_cache(tmp_path_factory):
    """Keep the result cache of in-process `eqaudit audit` calls inside the test session."""
    import os
    os.environ["EQAUDIT_CACHE"] = str(tmp_path_factory.mktemp("eqaudit-cache"))


@pytest.fixture(scope="session")
def claims():
    return {c.id: c for c in builtin_claims()}


@pytest.fixture(scope="session")
def results(claims):
    """Claim id -> :class:`eqaudit.result.Result`, computed lazily and once."""
    cache = {}

    class _Lazy(dict):
        def __missing__(self, key):
            cache[key] = judge(claims[key])
            self[key] = cache[key]
            return cache[key]

    return _Lazy()
