#!/usr/bin/env bash
# Instructions per time step of a bench, counted by valgrind's callgrind: a
# measure that does not depend on what else the machine runs (wall-clock
# figures need a quiet machine, bench/compare_builds.py).
#
#   bench/callgrind_step.sh [--cache-sim] [--LL=SIZE,ASSOC,LINE] BENCH FILTER [STEPS] [WORKDIR]
#   bench/callgrind_step.sh build/bench/triax_bench '^DenseStep/5000/1/' 20 bench_run
#   bench/callgrind_step.sh --cache-sim --LL=1048576,16,64 build/bench/triax_bench '^DenseStep/5000/1/' 10 bench_run
#
# Runs BENCH (a triax_bench binary) on one thread with TRIAX_BENCH_STEPS=STEPS
# (default 20) in WORKDIR (default .; the cached packings bench_packing_*.h5
# live there: prepare them first with a plain run, which is 50 times faster
# than one under valgrind), counting only inside Simulation::step, and prints
# per step: instructions (Ir), conditional branches (Bc) and those that
# callgrind's simple predictor mispredicts (Bcm), then the functions by Ir.
# Each benchmark steps 10 times before it is timed, so calls = STEPS + 10.
#
# --cache-sim adds callgrind's cache simulation (a model of the host's L1 and
# last-level caches, the same on a loaded machine as on an idle one): data
# reads and writes (Dr, Dw) and their L1 and last-level misses (D1mr, DLmr,
# D1mw, DLmw) per step and per candidate pair (the bench's candidate_pairs
# counter). By default the last level is the host's (here a 32 MiB L3, which
# holds every bench packing whole); --LL= models another, e.g. a core's 1 MiB
# L2 (--LL=1048576,16,64), which is where a packing's order shows.
set -euo pipefail
sim_args=(--branch-sim=yes)
while [[ $# -gt 0 && $1 == --* ]]; do
  case $1 in
    --cache-sim) sim_args+=(--cache-sim=yes) ;;
    --LL=*) sim_args+=("$1") ;;
    *) echo "callgrind_step.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
bench=$(realpath "$1")
filter=$2
steps=${3:-20}
workdir=${4:-.}
out=$(mktemp --suffix=.callgrind)
cd "$workdir"
TRIAX_BENCH_STEPS=$steps OMP_NUM_THREADS=1 valgrind --tool=callgrind "${sim_args[@]}" \
  --toggle-collect='triax::Simulation::step()' --callgrind-out-file="$out" \
  "$bench" --benchmark_filter="$filter" --benchmark_format=json >"$out.json" 2>"$out.log"
calls=$((steps + 10))
pairs=$(awk -F': ' '/"candidate_pairs"/ { gsub(",", "", $2); print $2; exit }' "$out.json")
grep -h "cache found, using" "$out.log" | head -1 || true
callgrind_annotate "$out" | awk -v c="$calls" -v pairs="${pairs:-0}" '
  /^Events shown:/ { for (k = 3; k <= NF; ++k) ev[k - 2] = $k; n_ev = NF - 2 }
  /PROGRAM TOTALS/ {
    gsub(/\( *[0-9.]+%\)/, ""); gsub(",", "")
    line = "per step:"
    for (k = 1; k <= n_ev; ++k) line = line sprintf("  %s %.0f", ev[k], $k / c)
    print line
    if (pairs > 0) {
      line = sprintf("per candidate pair (%d):", pairs)
      for (k = 1; k <= n_ev; ++k) if (ev[k] ~ /^(Ir|Dr|Dw|D1mr|D1mw|DLmr|DLmw)$/) line = line sprintf("  %s %.2f", ev[k], $k / c / pairs)
      print line
    } }
  /file:function/ { listing = 1; next }
  listing && NF > 0 && $1 ~ /^[0-9,]+$/ && shown < 8 {
    match($0, /\( *[0-9.]+%\)/); pct = substr($0, RSTART + 1, RLENGTH - 3)
    fn = $0; gsub(/\( *[0-9.]+%\)/, "", fn); sub(/^[ 0-9,.]*/, "", fn); sub(/^[^:]*:/, "", fn); sub(/ \[.*/, "", fn)
    printf "  %5.1f %% %s\n", pct, fn; shown++ }'
echo "(callgrind output: $out)"
