#!/bin/sh
# Build and run the fuzz harness of every C entry point of generated/eqaudit_solvers.h.
#
#   fuzz/run.sh [RUNS | SECONDSs] [TARGET ...]
#
# RUNS (default 20000) executions per target, or a duration such as 600s (libFuzzer only).
# Targets default to all of them (fuzz/harness.c lists them).  Each build links the vector batch
# unit generated/eqaudit_batch.c once per variant (as generated/Makefile), so the batch checks of
# planar_motion and svd3 run the vector lanes of every variant eq_batch_isa() allows here.
# Environment: DRIVER (libfuzzer, the default: clang's libFuzzer with AddressSanitizer and
# UndefinedBehaviorSanitizer; gcc: the plain driver fuzz/driver.c under gcc -O2, random and mutated-seed inputs, no sanitizers unless
# SANITIZE=1; COVERAGE=1 builds with -O0 --coverage and prints the line coverage by gcov of each
# function of generated/eqaudit_solvers.c that the target reached),
# CLANG (default clang-14, else clang), JOBS (parallel targets, default 1), EQ_FUZZ_MAX_EXP
# (default 64: inputs within 2^+-64; 0 = every double), FUZZ_OUT (default fuzz/out),
# KEEP_GOING=1 (libFuzzer's -fork=1 -ignore_crashes=1: go on after a crash, saving each crash
# input; use SECONDSs).  Each run is `nice`d; its log is $FUZZ_OUT/<target>.log (the harness's
# oracle summary at its end) and any crash input is $FUZZ_OUT/crash-<target>-*.  Exit status 1
# if any target failed, 2 if the compiler is missing.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(dirname "$HERE")
LIMIT=${1:-20000}
[ $# -gt 0 ] && shift
TARGETS=${*:-"lzk_depth lzk_angle planar_pure4 planar_pure_lsq planar_motion planar_three_views planar_small_motion planar_translation svd3 sym_eig solve real_roots"}
DRIVER=${DRIVER:-libfuzzer}
OUT=${FUZZ_OUT:-$HERE/out}
MAX_EXP=${EQ_FUZZ_MAX_EXP:-64}
JOBS=${JOBS:-1}
if [ "$DRIVER" = libfuzzer ]; then
    CLANG=${CLANG:-$(command -v clang-14 || command -v clang || true)}
    if [ -z "$CLANG" ]; then
        echo "fuzz/run.sh: clang not found (libFuzzer needs clang, e.g. apt-get install clang-14);" \
             "set CLANG=/path/to/clang, or run DRIVER=gcc fuzz/run.sh $LIMIT for the plain driver under gcc" >&2
        exit 2
    fi
else
    command -v gcc >/dev/null || { echo "fuzz/run.sh: gcc not found" >&2; exit 2; }
    case $LIMIT in *s) echo "fuzz/run.sh: DRIVER=gcc takes a number of runs, not a duration" >&2; exit 2 ;; esac
fi
mkdir -p "$OUT/bin"
PY=${PYTHON:-$ROOT/.venv/bin/python}; [ -x "$PY" ] || PY=python3
[ -d "$OUT/corpus" ] || "$PY" "$HERE/seeds.py" "$OUT/corpus" >/dev/null
case $LIMIT in
    *s) FLAGS="-max_total_time=${LIMIT%s}" ;;
    *) FLAGS="-runs=$LIMIT" ;;
esac
[ "${KEEP_GOING:-0}" = 1 ] && FLAGS="$FLAGS -fork=1 -ignore_crashes=1"
# The vector batch unit generated/eqaudit_batch.c, compiled once per variant with the flags of
# generated/Makefile (the x86 variants on x86-64 only), so that eq_planar_motion_batch, eq_svd3_batch
# and their _isa variants run their vector lanes: batch_objects COMPILER DIR FLAGS... prints the objects.
batch_objects() {
    cc=$1; dir=$2; shift 2
    variants=portable; [ "$(uname -m)" = x86_64 ] && variants="portable avx2 avx512"
    for v in $variants; do
        vflags=$(sed -n "s/^FLAGS_$v = //p" "$ROOT/generated/Makefile")
        [ -n "$vflags" ] || { echo "fuzz/run.sh: no FLAGS_$v in generated/Makefile" >&2; exit 2; }
        # shellcheck disable=SC2086
        "$cc" "$@" $vflags -DEQ_ISA_NAME=$v -I"$ROOT/generated" -c "$ROOT/generated/eqaudit_batch.c" \
            -o "$dir/eqaudit_batch_$v.o" || exit 2
        printf '%s ' "$dir/eqaudit_batch_$v.o"
    done
}
index() { # the position of a target in fuzz/harness.c's TARGETS table
    sed -n '/^static const target TARGETS/,/^};/p' "$HERE/harness.c" | grep -o '{"[a-z_0-9]*"' | tr -d '{"' \
        | grep -nx "$1" | cut -d: -f1
}
executions() { # from a log: libFuzzer's final stats, or the driver's last line
    grep -o 'stat::number_of_executed_units: *[0-9]*' "$1" | grep -o '[0-9]*$' ||
        grep -o '[0-9]* inputs, no contract violated' "$1" | grep -o '^[0-9]*' || echo "?"
}
run_one() {
    t=$1; i=$(($(index "$t") - 1))
    bin="$OUT/bin/$t"
    EXP_FLAG=""; [ "$MAX_EXP" -gt 0 ] && EXP_FLAG="-DEQ_FUZZ_MAX_EXP=$MAX_EXP"
    if [ "$DRIVER" = libfuzzer ]; then
        mkdir -p "$OUT/bin/batch-$t"
        BATCH=$(batch_objects "$CLANG" "$OUT/bin/batch-$t" -std=c99 -g -Wall -Wextra -Werror \
            -fsanitize=address,undefined -fno-sanitize-recover=all) || exit 2
        # shellcheck disable=SC2086
        "$CLANG" -std=c99 -O1 -g -Wall -Wextra -Werror -fsanitize=fuzzer,address,undefined \
            -fno-sanitize-recover=all -DEQ_FUZZ_TARGET=$i $EXP_FLAG -I"$ROOT/generated" \
            "$HERE/harness.c" "$ROOT/generated/eqaudit_solvers.c" $BATCH -lm -o "$bin"
        mkdir -p "$OUT/work/$t"
        set -- "$bin" $FLAGS -max_len=512 -print_final_stats=1 -artifact_prefix="$OUT/crash-$t-" \
            "$OUT/work/$t" "$OUT/corpus/$t"
    else
        EXTRA=""
        [ "${SANITIZE:-0}" = 1 ] && EXTRA="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
        OPT=-O2; [ "${COVERAGE:-0}" = 1 ] && EXTRA="$EXTRA --coverage" && OPT=-O0
        mkdir -p "$OUT/gcc-$t"
        bin="$OUT/gcc-$t/$t"
        rm -f "$OUT/gcc-$t"/*.gcda
        # shellcheck disable=SC2086
        BATCH=$(batch_objects gcc "$OUT/gcc-$t" -std=c99 -g -Wall -Wextra -Werror $EXTRA) || exit 2
        # shellcheck disable=SC2086
        (cd "$OUT/gcc-$t" && gcc -std=c99 $OPT -g -Wall -Wextra -Werror $EXTRA \
            -DEQ_FUZZ_TARGET=$i $EXP_FLAG -I"$ROOT/generated" "$HERE/harness.c" "$HERE/driver.c" \
            "$ROOT/generated/eqaudit_solvers.c" $BATCH -lm -o "$bin")
        set -- "$bin" "$LIMIT" "$OUT/corpus/$t"/*
    fi
    if (cd "$OUT/gcc-$t" 2>/dev/null || cd "$OUT"; nice -n 10 "$@") >"$OUT/$t.log" 2>&1; then
        echo "$t: ok, $(executions "$OUT/$t.log") executions"
        grep "oracle\|batch variants" "$OUT/$t.log" || true
        if [ "${COVERAGE:-0}" = 1 ] && [ "$DRIVER" != libfuzzer ]; then
            (cd "$OUT/gcc-$t" && gcov -n -f ./*-eqaudit_solvers.gcda 2>/dev/null |
                grep -A1 "^Function 'eq_" | grep -v "^--" | paste - - |
                sed "s/^Function '\([a-z_0-9]*\)'.*Lines executed:\([0-9.]*%\) of \([0-9]*\)/  \1: \2 of \3 lines/" |
                grep -v "^Function\| 0.00% of") || true
        fi
    else
        echo "$t: FAILED after $(executions "$OUT/$t.log") executions:" \
             "$(grep -m1 -E 'eqaudit fuzz|ERROR: AddressSanitizer|runtime error' "$OUT/$t.log")"
        for f in "$OUT/gcc-$t"/crash-driver-*; do [ -e "$f" ] && mv "$f" "$OUT/crash-$t-driver"; done
        touch "$OUT/.failed"
        return 1
    fi
}
rm -f "$OUT/.failed"
running=0
for t in $TARGETS; do
    if [ "$JOBS" -gt 1 ]; then
        run_one "$t" &
        running=$((running + 1))
        if [ $running -ge "$JOBS" ]; then wait; running=0; fi   # batches of JOBS
    else
        run_one "$t" || true
    fi
done
wait
[ ! -e "$OUT/.failed" ]
