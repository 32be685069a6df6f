"""The compiled C library and the generated NumPy module, shared by the codegen tests."""
from __future__ import annotations

import pytest

from eqaudit.codegen.bindings import library, numpy_solvers


@pytest.fixture(scope="session")
def lib():
    return library()


@pytest.fixture(scope="session")
def npm():
    return numpy_solvers()


@pytest.fixture(params=["C", "NumPy"])
def solve(request, lib, npm):
    """solve(name, x, *args) -> (out, status) through the C batch entry point or NumPy."""
    mod = lib if request.param == "C" else npm

    def call(name, x, *args):
        return getattr(mod, name)(x, *args)

    call.lang = request.param
    return call
