#!/usr/bin/env bash
# Are two solver builds' results the same bits? Runs the test scenes
# (tests/data/*.yaml) with each binary, one thread, in a temporary folder, and
# compares every result with h5diff, the attributes that differ by nature
# (timing, provenance) apart. Also: a specimen and a checkpoint written by the
# first binary, continued by the second, against the first's own run.
#   scripts/compare_solvers.sh OLD/triax NEW/triax [RESULTS_A RESULTS_B]
# With two results folders (e.g. two copies' results/smoke after
# scripts/smoke.sh with each binary), their .h5 pairs are compared too.
# Exit 0 when every pair is equal.
set -uo pipefail
old=$(realpath "$1") new=$(realpath "$2")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Attributes that name the run rather than its physics.
exclude='wall_time_s|git_commit|solver_version|command|scene_file|threads'
bad=0
same() {  # same A B WHAT
  local out rc rest
  out=$(h5diff "$1" "$2" 2>&1)
  rc=$?
  # empty datasets are "not comparable" to h5diff; an object in one file only is a difference
  rest=$(grep -Ev "^attribute: <($exclude) of |^[0-9]+ differences? found|^$|^-+$|^Some objects are not comparable$|^Not comparable: .* is an empty dataset$|^Use -c for a list of objects.$" <<<"$out" || true)
  rest+=$(h5diff -v "$1" "$2" 2>&1 | awk '$1 == "x" && substr($2, 1, 1) == "/" { print "only in one file: " $2 }')
  if ((rc == 0)) || { ((rc == 1)) && [[ -z "$rest" ]]; }; then
    echo "same: $3"
  else
    echo "DIFFERENT: $3 ($1 vs $2):"
    head -5 <<<"$rest"
    bad=1
  fi
}
for scene in "$here"/tests/data/*.yaml; do
  name=$(basename "$scene" .yaml)
  "$old" run "$scene" -o "$work/$name.old.h5" --threads 1 -q || { echo "old failed on $name"; bad=1; continue; }
  "$new" run "$scene" -o "$work/$name.new.h5" --threads 1 -q || { echo "new failed on $name"; bad=1; continue; }
  same "$work/$name.old.h5" "$work/$name.new.h5" "$name"
done
# A specimen written by the old binary, run by both.
tiny="$here/tests/data/tiny.yaml"
"$old" prepare "$tiny" -o "$work/spec.h5" --threads 1 -q
"$old" run "$tiny" --specimen "$work/spec.h5" -o "$work/spec.old.h5" --threads 1 -q
"$new" run "$tiny" --specimen "$work/spec.h5" -o "$work/spec.new.h5" --threads 1 -q
same "$work/spec.old.h5" "$work/spec.new.h5" "tiny from the old binary's specimen"
# A checkpoint written by the old binary (SIGTERM), resumed by the new one.
sed 's/^output:/output:\n  checkpoint_interval_s: 0.1/' "$tiny" >"$work/ck.yaml"
"$old" run "$work/ck.yaml" -o "$work/whole.h5" --threads 1 -q
"$old" run "$work/ck.yaml" -o "$work/resumed.h5" --threads 1 -q &
pid=$!
# SIGTERM once it has written a periodic checkpoint (it writes one more and stops)
for _ in $(seq 600); do
  [[ -f "$work/resumed.h5.checkpoint" ]] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
kill -TERM "$pid" 2>/dev/null
wait "$pid"
if [[ -f "$work/resumed.h5.checkpoint" ]]; then
  "$new" run "$work/ck.yaml" -o "$work/resumed.h5" --threads 1 -q
  same "$work/whole.h5" "$work/resumed.h5" "tiny resumed by the new binary from the old one's checkpoint"
else
  echo "no checkpoint: the old binary's run ended before the signal (a faster machine); not compared"
fi
if (($# == 4)); then
  while IFS= read -r a; do
    rel=${a#"$3"/}
    if [[ -f "$4/$rel" ]]; then same "$a" "$4/$rel" "$rel"; else echo "MISSING in $4: $rel"; bad=1; fi
  done < <(find "$3" -name '*.h5' | sort)
fi
exit $bad
