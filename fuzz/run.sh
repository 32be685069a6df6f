#!/bin/sh
# Build and run the libFuzzer harness of every C entry point of generated/eqaudit_solvers.h.
#
#   fuzz/run.sh [RUNS | SECONDSs] [TARGET ...]
#
# RUNS (default 20000) executions per target, or a duration such as 600s.  Targets default
# to all of them (fuzz/harness.c lists them).  Environment: CLANG (default clang-14, else
# clang), JOBS (parallel targets, default 1), EQ_FUZZ_MAX_EXP (default 64: inputs within
# 2^+-64; 0 = every double, which finds the overflow class of bench/FINDINGS.md at once),
# FUZZ_OUT (default fuzz/out), KEEP_GOING=1 (libFuzzer's -fork=1 -ignore_crashes=1: go on after
# a crash, saving each crash input, to count executions past a known finding; use SECONDSs).  Each run is `nice`d; its log is $FUZZ_OUT/<target>.log and
# any crash input is $FUZZ_OUT/crash-<target>-*.  Exit status 1 if any target failed.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(dirname "$HERE")
LIMIT=${1:-20000}
[ $# -gt 0 ] && shift
TARGETS=${*:-"lzk_depth lzk_angle planar_pure4 planar_pure_lsq planar_motion planar_three_views planar_small_motion planar_translation svd3 sym_eig solve real_roots"}
CLANG=${CLANG:-$(command -v clang-14 || command -v clang)}
OUT=${FUZZ_OUT:-$HERE/out}
MAX_EXP=${EQ_FUZZ_MAX_EXP:-64}
JOBS=${JOBS:-1}
mkdir -p "$OUT/bin"
[ -d "$OUT/corpus" ] || python3 "$HERE/seeds.py" "$OUT/corpus" >/dev/null
case $LIMIT in
    *s) FLAGS="-max_total_time=${LIMIT%s}" ;;
    *) FLAGS="-runs=$LIMIT" ;;
esac
[ "${KEEP_GOING:-0}" = 1 ] && FLAGS="$FLAGS -fork=1 -ignore_crashes=1"
index() { # the position of a target in fuzz/harness.c's TARGETS table
    sed -n '/^static const target TARGETS/,/^};/p' "$HERE/harness.c" | grep -o '{"[a-z_0-9]*"' | tr -d '{"' \
        | grep -nx "$1" | cut -d: -f1
}
run_one() {
    t=$1; i=$(($(index "$t") - 1))
    bin="$OUT/bin/$t"
    EXP_FLAG=""; [ "$MAX_EXP" -gt 0 ] && EXP_FLAG="-DEQ_FUZZ_MAX_EXP=$MAX_EXP"
    "$CLANG" -std=c99 -O1 -g -Wall -Wextra -Werror -fsanitize=fuzzer,address,undefined \
        -fno-sanitize-recover=all -DEQ_FUZZ_TARGET=$i $EXP_FLAG -I"$ROOT/generated" \
        "$HERE/harness.c" "$ROOT/generated/eqaudit_solvers.c" -lm -o "$bin"
    mkdir -p "$OUT/work/$t"
    if nice -n 10 "$bin" $FLAGS -max_len=512 -print_final_stats=1 -artifact_prefix="$OUT/crash-$t-" \
        "$OUT/work/$t" "$OUT/corpus/$t" >"$OUT/$t.log" 2>&1; then
        echo "$t: ok, $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$OUT/$t.log" | grep -o '[0-9]*$') executions"
    else
        echo "$t: FAILED after $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$OUT/$t.log" | grep -o '[0-9]*$') executions:" \
             "$(grep -m1 -E 'eqaudit fuzz|ERROR: AddressSanitizer|runtime error' "$OUT/$t.log")"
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
