"""A short fuzzing run of every C entry point (fuzz/harness.c), fit for CI.

With clang's libFuzzer (``clang -fsanitize=fuzzer``) each harness is built with
AddressSanitizer and UndefinedBehaviorSanitizer and run for RUNS executions from the seed
corpus (fuzz/seeds.py); without it, the same harness is linked with the plain driver
fuzz/driver.c under gcc (with the sanitizers when gcc has them) and fed RUNS random and
mutated-seed inputs.  Either way the harness aborts on a crash, a sanitizer report, a NaN in
a valid solution, a wrong error code, a wrong answer (its oracles: the SVD reconstructs A,
roots bracket sign changes, motions decompose A, ...) or a batch/single mismatch, and the test
fails.  The reproducers in fuzz/regressions/ (bench/FINDINGS.md F1, F2, F7-F9, F11, F12, F14-F16,
F19, F20, F22, since fixed) are replayed; those named *-fullrange with every double (no EQ_FUZZ_MAX_EXP).
``EQAUDIT_FUZZ_DRIVER=gcc`` forces the plain driver (to test that path where clang exists).
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
from functools import lru_cache
from pathlib import Path

import pytest

from eqaudit.codegen import simd

ROOT = Path(__file__).resolve().parents[1]
FUZZ, GEN = ROOT / "fuzz", ROOT / "generated"
RUNS = 20000
TARGETS = re.findall(r'\{"([a-z_0-9]+)"', (FUZZ / "harness.c").read_text().split("TARGETS[] = {")[1].split("};")[0])
REGRESSIONS = {"planar_small_motion-stack-overflow": "planar_small_motion",   # bench/FINDINGS.md F1
               "real_roots-not-ascending": "real_roots",                       # F2
               "svd3-small-singular-value": "svd3",                            # F7
               "real_roots-overflow-fullrange": "real_roots",                  # F8
               "real_roots-missed-tiny-roots-fullrange": "real_roots",         # F8
               "real_roots-monic-underflow-fullrange": "real_roots",           # F8
               "sym_eig-overflow-fullrange": "sym_eig",                        # F9
               "planar_small_motion-nonfinite-sextic": "planar_small_motion",  # F11
               "real_roots-subnormal-linear-term-fullrange": "real_roots",     # F12
               "real_roots-tiny-linear-term-fullrange": "real_roots",          # F12
               "planar_translation-underflow-fullrange": "planar_translation",  # F14
               "planar_translation-subnormal-quotient-fullrange": "planar_translation",  # F14
               "lzk_depth-underflow-fullrange": "lzk_depth",                    # F15
               "sym_eig-subnormal-fullrange": "sym_eig",                        # F12
               "planar_pure_lsq-overflow-fullrange": "planar_pure_lsq",         # F16
               "svd3-vector-dropped-component": "svd3",                         # F19
               "planar_motion-vector-zero-depth-point": "planar_motion",        # F20
               "planar_motion-vector-ill-conditioned-zero-depth": "planar_motion"}  # F22


def _compiles(cmd: list[str], tmp: Path) -> bool:
    src = tmp / "probe.c"
    src.write_text("#include <stdint.h>\n#include <stddef.h>\n"
                   "int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }\n"
                   + ("" if "-fsanitize=fuzzer" in " ".join(cmd) else "int main(void) { return 0; }\n"))
    try:
        return subprocess.run([*cmd, str(src), "-o", str(tmp / "probe")], capture_output=True).returncode == 0
    except OSError:
        return False


@lru_cache(maxsize=None)
def toolchain() -> tuple[str, list[str]]:
    """("libfuzzer", clang flags) if clang has libFuzzer, else ("driver", gcc flags)."""
    t = Path(tempfile.mkdtemp(prefix="eqaudit-fuzz-probe-"))
    for clang in () if os.environ.get("EQAUDIT_FUZZ_DRIVER") == "gcc" else ("clang-14", "clang"):
        if shutil.which(clang):
            cmd = [clang, "-O1", "-g", "-fsanitize=fuzzer,address,undefined", "-fno-sanitize-recover=all"]
            if _compiles(cmd, t):
                return "libfuzzer", cmd
    cmd = ["gcc", "-std=c99", "-O1", "-g", "-fsanitize=address,undefined", "-fno-sanitize-recover=undefined"]
    if not _compiles(cmd, t):
        cmd = ["gcc", "-std=c99", "-O1", "-g"]
    return "driver", cmd


@lru_cache(maxsize=None)
def batch_objects() -> tuple[Path, ...]:
    """generated/eqaudit_batch.c compiled once per variant (codegen/simd.py's flags), as fuzz/run.sh does."""
    cmd, tmp, objs = toolchain()[1], Path(tempfile.mkdtemp(prefix="eqaudit-fuzz-batch-")), []
    for v in simd.variants():
        obj = tmp / f"eqaudit_batch_{v}.o"
        flags = [c.replace("-fsanitize=fuzzer,", "-fsanitize=") for c in cmd]  # instrumented, no main
        subprocess.run([*flags, "-Wall", "-Wextra", "-Werror", *simd.VARIANTS[v], f"-DEQ_ISA_NAME={v}", f"-I{GEN}",
                        "-c", str(GEN / "eqaudit_batch.c"), "-o", str(obj)], check=True)
        objs.append(obj)
    return tuple(objs)


def build(target: str, tmp: Path, max_exp: int = 64) -> tuple[str, Path]:
    """The harness of ``target`` linked with the vector batch unit, inputs reduced to 2^+-max_exp
    (0: every double)."""
    kind, cmd = toolchain()
    exe = tmp / target
    srcs = [FUZZ / "harness.c", GEN / "eqaudit_solvers.c", *batch_objects()]
    srcs += [] if kind == "libfuzzer" else [FUZZ / "driver.c"]
    exp = [f"-DEQ_FUZZ_MAX_EXP={max_exp}"] if max_exp else []
    subprocess.run([*cmd, "-Wall", "-Wextra", "-Werror", f"-DEQ_FUZZ_TARGET={TARGETS.index(target)}", *exp,
                    f"-I{GEN}", *map(str, srcs), "-lm", "-o", str(exe)], check=True)
    return kind, exe


@pytest.fixture(scope="module")
def corpus(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("corpus")
    subprocess.run([sys.executable, str(FUZZ / "seeds.py"), str(out), "-n", "4"], check=True, capture_output=True)
    return out


def run(kind: str, exe: Path, files: list[Path], runs: int, tmp: Path) -> subprocess.CompletedProcess:
    if kind == "libfuzzer":
        args = [f"-runs={runs}", "-seed=1", "-max_len=512", f"-artifact_prefix={tmp}/"] if runs else []
        if runs:
            work = tmp / "work"
            work.mkdir(exist_ok=True)
            files = [work, *files]
        return subprocess.run([str(exe), *args, *map(str, files)], capture_output=True, text=True, timeout=600)
    return subprocess.run([str(exe), str(runs), *map(str, files)], capture_output=True, text=True, timeout=600, cwd=tmp)


def test_every_entry_point_has_a_harness():
    header = (GEN / "eqaudit_solvers.h").read_text()
    entries = set(re.findall(r"^(?:int|void) eq_([a-z_0-9]+)\(", header, re.M))
    entries -= {f"{t}_batch" for t in TARGETS} | {f"{t}_batch_isa" for t in TARGETS}  # with their solver
    entries -= {"finite", "batch_isa"}  # no input
    assert entries == set(TARGETS), entries ^ set(TARGETS)


# the targets whose answers the harness checks (its oracle summary names them at exit)
ORACLES = set(TARGETS)  # every target: its answers solve their equations (fuzz/harness.c)
# the targets whose batch check runs a whole vector block (EQ_SIMD_W + 1 instances per execution,
# through every variant, or for planar_three_views through the default one): an eighth of the
# executions checks about as many lanes as the others
VECTOR = ("planar_motion", "svd3", "planar_three_views")


@pytest.mark.parametrize("max_exp", [64, 0], ids=["2^+-64", "full-range"])
@pytest.mark.parametrize("target", TARGETS)
def test_short_fuzz_run(target, max_exp, corpus, tmp_path):
    kind, exe = build(target, tmp_path, max_exp)
    seeds = [corpus / target] if kind == "libfuzzer" else sorted((corpus / target).iterdir())[:64]
    runs = (RUNS if max_exp else RUNS // 4) // (8 if target in VECTOR else 1)
    proc = run(kind, exe, seeds, runs, tmp_path)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-4000:]
    assert "no contract violated" in proc.stdout or "Done" in proc.stderr, proc.stderr[-2000:]
    if target in ORACLES:
        assert re.search(rf"{target}: oracle .*: [1-9][0-9]* checks", proc.stdout), proc.stdout[-2000:]
    if target in VECTOR:  # the vector lanes ran: eq_batch_isa() found the linked kernels, and whole blocks were given
        assert re.search(rf"{target}: batch variants? (checked: EQ_ISA_NONE \.\. |eq_batch_isa\(\) = )[0-9].*"
                         rf"vector lanes run: [1-9]", proc.stdout), proc.stdout[-2000:]


@pytest.mark.parametrize("name", sorted(REGRESSIONS))
def test_regression_input(name, tmp_path):
    target = REGRESSIONS[name]
    kind, exe = build(target, tmp_path, 0 if name.endswith("-fullrange") else 64)
    proc = run(kind, exe, [FUZZ / "regressions" / name], 0, tmp_path)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
