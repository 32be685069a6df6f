"""The vector batch path of the C library (codegen/README.md, "Batch path"): the kernels
``templates/c/batch_simd_isa.c`` (filled with planar_motion's generated Theorem II blocks) become
``generated/eqaudit_batch.c``, compiled once per variant with the flags below and linked with
``eqaudit_solvers.c``, whose ``templates/c/batch_simd.c`` part dispatches at run time."""
from __future__ import annotations

import platform

BATCH = "eqaudit_batch"
# variant -> extra flags (after the library's CFLAGS); the index is EQ_ISA_* of the header.
# -O3 and no errno let gcc vectorise the lane loops (sqrt included); -fno-trapping-math lets it
# turn the selects into blends.  Neither changes a result: no contraction (-std=c99 implies
# -ffp-contract=off), no reassociation, IEEE semantics kept (the kernel refuses -ffast-math).
VARIANTS = {
    "portable": ("-O3", "-fno-math-errno", "-fno-trapping-math", "-ffp-contract=off"),
    "avx2": ("-O3", "-fno-math-errno", "-fno-trapping-math", "-ffp-contract=off", "-mavx2"),
    "avx512": ("-O3", "-fno-math-errno", "-fno-trapping-math", "-ffp-contract=off", "-mavx512f",
               "-mprefer-vector-width=512"),
}
X86 = ("avx2", "avx512")


def variants(machine: str | None = None) -> list[str]:
    """The variants to build on this machine (the x86 ones only on x86-64)."""
    m = (machine or platform.machine()).lower()
    return [v for v in VARIANTS if v not in X86 or m in ("x86_64", "amd64")]


def kernels(template, fill, blocks: dict[str, list[str]]) -> str:
    """The text of eqaudit_batch.c after its banner."""
    return (f'#include "eqaudit_solvers.h"\n\n#include <math.h>\n\n'
            + fill(template("c/batch_simd_isa.c"), blocks))


def makefile_lines() -> list[str]:
    """The Makefile's per-variant flags (``#@variants@``)."""
    return [f"FLAGS_{v} = {' '.join(f)}" for v, f in VARIANTS.items()]
