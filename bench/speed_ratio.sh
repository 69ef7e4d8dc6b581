#!/usr/bin/env bash
# Wall-clock ratios of two builds' step, alternated in one sitting (#33).
#
#   bench/speed_ratio.sh OLD_BIN_DIR NEW_BIN_DIR [WORKDIR] [ROUNDS]
#   bench/speed_ratio.sh /tmp/old/build/bench build/bench bench_run 3
#
# OLD_BIN_DIR and NEW_BIN_DIR each hold a triax_bench. Each round runs both
# (the order swaps every round, so a drift of the machine's speed favours
# neither) on the SM bench packing (DenseStep/5000), the paper-size SM
# specimen (DenseStep/8000), the six-sphere clusters (DenseStepC6/1000), one
# and two threads each; NEW also runs the same packings with the bodies in the
# order they were built in (DenseStep*BuiltOrder, if it has them: NEW's other
# changes without the spatial order). Printed: each round's
# microseconds per step and OLD / NEW (above 1: NEW is faster), then the
# median over the rounds, and NEW's two threads against its one.
# With TRIAX_SPEED_PAPER_C6=1 the paper-size clusters (DenseStepC6/11000) too;
# TRIAX_SPEED_SM_SIZES='5000' leaves the 8,000 out (a check of the script:
# with TRIAX_BENCH_STEPS=20 too it takes seconds).
#
# The packings (bench_packing_*.h5) are read from WORKDIR (default
# bench_run); a missing one is prepared by NEW first, untimed (the 8000 one
# takes tens of minutes: prepare it before the quiet window). Three rounds
# take about 5 minutes once they are there. Run it on a quiet machine: the
# numbers are wall clock.
set -euo pipefail
old=$(realpath "$1/triax_bench")
new=$(realpath "$2/triax_bench")
workdir=${3:-bench_run}
rounds=${4:-3}
sizes=${TRIAX_SPEED_SM_SIZES:-5000|8000}
c6='1000'
[[ ${TRIAX_SPEED_PAPER_C6:-0} == 1 ]] && c6='1000|11000'
filter_old="^DenseStep(/($sizes)|C6/($c6))/[12]/"
filter_new="^DenseStep(BuiltOrder)?(/($sizes)|C6(BuiltOrder)?/($c6))/[12]/"
python=$(command -v "${PYTHON:-python3}")  # absolute: the script changes directory
mkdir -p "$workdir"
cd "$workdir"
out=$(mktemp -d)
packings=()
for n in ${sizes//|/ }; do packings+=("bench_packing_spheres_$n.h5"); done
for n in ${c6//|/ }; do packings+=("bench_packing_C6_$n.h5"); done
for f in "${packings[@]}"; do
  if [[ ! -e $f ]]; then
    echo "preparing the packings (untimed, once): $f is missing" >&2
    TRIAX_BENCH_STEPS=1 "$new" --benchmark_filter="^DenseStep(/($sizes)|C6/($c6))/1/" >/dev/null 2>&1
    break
  fi
done
for ((k = 1; k <= rounds; ++k)); do
  if ((k % 2)); then order=(old new); else order=(new old); fi
  for label in "${order[@]}"; do
    if [[ $label == old ]]; then bin=$old filter=$filter_old; else bin=$new filter=$filter_new; fi
    OMP_WAIT_POLICY=PASSIVE "$bin" --benchmark_filter="$filter" --benchmark_format=json >"$out/$label.$k.json"
  done
  echo "round $k of $rounds done" >&2
done
"$python" - "$out" "$rounds" <<'PY'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
def times(label, k):
    with open(f"{out}/{label}.{k}.json") as f:
        return {"/".join(b["name"].split("/")[:3]): b["real_time"] for b in json.load(f)["benchmarks"]
                if b.get("run_type", "iteration") == "iteration"}
ratios = {}
for k in range(1, rounds + 1):
    old, new = times("old", k), times("new", k)
    for name, t_old in old.items():
        for variant, key in (("new", name), ("new in built order", name.replace("/", "BuiltOrder/", 1))):
            if key in new:
                r = t_old / new[key]
                ratios.setdefault((name, variant), []).append(r)
                print(f"round {k} {name}: old {t_old:.0f} us, {variant} {new[key]:.0f} us, old/{variant} {r:.3f}")
    for name, t in new.items():
        if name.endswith("/1") and name[:-1] + "2" in new and "BuiltOrder" not in name:
            ratios.setdefault((name[:-2], "new 2 threads vs 1"), []).append(t / new[name[:-1] + "2"])
print()
for (name, variant), r in ratios.items():
    print(f"{name} {variant}: median {statistics.median(r):.3f} (rounds: {', '.join(f'{x:.3f}' for x in r)})")
PY
rm -r "$out"
