"""Package discovery for eqaudit (all other metadata is in pyproject.toml).

The top-level folders are sub-packages of ``eqaudit``: ``derivations/`` is
``eqaudit.derivations``, ``claims/`` is ``eqaudit.claims``, ``codegen/`` is
``eqaudit.codegen``; every folder below them with an ``__init__.py`` is included.
"""
from pathlib import Path

from setuptools import setup

ROOTS = {"eqaudit": "eqaudit", "eqaudit.derivations": "derivations", "eqaudit.claims": "claims",
         "eqaudit.codegen": "codegen"}


def packages() -> list[str]:
    here = Path(__file__).parent
    out = []
    for name, folder in ROOTS.items():
        for init in sorted((here / folder).rglob("__init__.py")):
            rel = init.parent.relative_to(here / folder).parts
            out.append(".".join((name, *rel)))
    return out


setup(packages=packages(), package_dir=ROOTS)
