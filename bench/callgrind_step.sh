#!/usr/bin/env bash
# Instructions per time step of a bench, counted by valgrind's callgrind: a
# measure that does not depend on what else the machine runs (wall-clock
# figures need a quiet machine, bench/compare_builds.py).
#
#   bench/callgrind_step.sh BENCH FILTER [STEPS] [WORKDIR]
#   bench/callgrind_step.sh build/bench/triax_bench '^DenseStep/5000/1/' 20 bench_run
#
# Runs BENCH (a triax_bench binary) on one thread with TRIAX_BENCH_STEPS=STEPS
# (default 20) in WORKDIR (default .; the cached packings bench_packing_*.h5
# live there: prepare them first with a plain run, which is 50 times faster
# than one under valgrind), counting only inside Simulation::step, and prints
# per step: instructions (Ir), conditional branches (Bc) and those that
# callgrind's simple predictor mispredicts (Bcm), then the functions by Ir.
# Each benchmark steps 10 times before it is timed, so calls = STEPS + 10.
set -euo pipefail
bench=$(realpath "$1")
filter=$2
steps=${3:-20}
workdir=${4:-.}
out=$(mktemp --suffix=.callgrind)
cd "$workdir"
TRIAX_BENCH_STEPS=$steps OMP_NUM_THREADS=1 valgrind --tool=callgrind --branch-sim=yes \
  --toggle-collect='triax::Simulation::step()' --callgrind-out-file="$out" \
  "$bench" --benchmark_filter="$filter" >/dev/null 2>"$out.log"
calls=$((steps + 10))
callgrind_annotate "$out" | awk -v c="$calls" '
  /PROGRAM TOTALS/ { gsub(",", ""); printf "per step: Ir %.0f  Bc %.0f  Bcm %.0f\n", $1 / c, $3 / c, $5 / c }
  /file:function/ { listing = 1; next }
  listing && NF > 0 && $1 ~ /^[0-9,]+$/ && shown < 8 {
    match($0, /\( *[0-9.]+%\)/); pct = substr($0, RSTART + 1, RLENGTH - 3)
    fn = $0; sub(/.*\?\?\?:/, "", fn); sub(/ \[.*/, "", fn)
    printf "  %5.1f %% %s\n", pct, fn; shown++ }'
echo "(callgrind output: $out)"
