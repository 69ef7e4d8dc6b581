#!/usr/bin/env bash
# Sanitizer check (scripts/test.sh runs it after the suite; CI therefore too):
# an AddressSanitizer + UndefinedBehaviorSanitizer build with clang in
# build-asan (RelWithDebInfo at -O1, -fno-omit-frame-pointer; only triax, triax_tests and the
# two fuzz targets are built), then
#   1. the GoogleTest suite (triax_tests),
#   2. a small end-to-end run of tests/data/tiny.yaml: prepare, run from the
#      specimen, a run killed with SIGTERM and resumed from its checkpoint,
#   3. each libFuzzer target (tests/fuzz) for TRIAX_FUZZ_SECONDS (default 30)
#      over a copy of its committed corpus.
# Any sanitizer report aborts (halt_on_error) and fails the script. No
# suppressions are used. Measured 2026-12-19 on a 2-core machine shared with
# other builds (load 4-8, 2026-12-19): the build 13 min on one core, the
# tests 8.5 min without the two slowest, the end-to-end run and the fuzzing
# 3 min; in a clean clone's CI run on a quiet 2-core machine, with -g and the
# tests in one process: 18.5 min of its 34 (now: line tables only, six tests
# left out, two test shards and the two fuzzers side by side).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
fuzz_seconds=${TRIAX_FUZZ_SECONDS:-30}
b=build-asan
if [[ ! -f $b/CMakeCache.txt ]]; then
  # RelWithDebInfo at -O1 (quicker to build than -O2), line tables only: the
  # stack traces name file and line, and the build is quicker than with -g.
  # NDEBUG as in every RelWithDebInfo build: Eigen 3.4's JacobiSVD of a
  # 3 x 1 matrix (principal_frame of a one-member shape) asserts on resizing
  # its fixed 3-vector workspace to 1, which it then does not need beyond
  # element 0 (no memory error; ASan would see one).
  cmake -S . -B $b -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    -DTRIAX_SANITIZE=ON -DTRIAX_FUZZ=ON -DTRIAX_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build $b -j "$(nproc)" --target triax triax_tests fuzz_scene fuzz_state
export ASAN_OPTIONS=abort_on_error=1:halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export OMP_WAIT_POLICY=PASSIVE

# The seven slowest tests (68 % of the suite's 26 s in Release before the
# membranes' isotropic test joined, some 35x that here) run in the Release
# suite only: they step the same loops longer (damping and energy ledgers,
# the skin and thread-count determinism, a momentum check, a membrane
# specimen loaded to 15 % and one held isotropic) than the shorter tests that
# run here do (the membranes' energy balance and resume among them).
gtest_filter=${TRIAX_SANITIZE_GTEST_FILTER:--Damping.RemovedEnergyEqualsDampingDissipation:EnergyBalance.CompressedPackingClosesWithinOnePerMille:Determinism.ResultsDoNotDependOnTheSkin:Momentum.WallFreeCloudConservesLinearMomentum:Determinism.ResultsDoNotDependOnTheThreadCount:Membranes.LoadedToFifteenPercentNoGrainEscapes:Membranes.AnIsotropicStateHoldsSigma}
echo "sanitize: 1/3 triax_tests ($gtest_filter), in $(nproc) shards side by side"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
shards=$(nproc)
pids=()
for ((k = 0; k < shards; ++k)); do
  GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$k $b/tests/triax_tests --gtest_brief=1 --gtest_filter="$gtest_filter" \
    >"$work/gtest_$k.log" 2>&1 &
  pids+=($!)
done
failed=0
for ((k = 0; k < shards; ++k)); do
  if ! wait "${pids[$k]}"; then failed=1; fi
  grep -E "^\[(==========|  PASSED  |  FAILED  )\]" "$work/gtest_$k.log" | sed "s/^/  shard $k: /" || true
done
if ((failed)); then
  cat "$work"/gtest_*.log >&2
  echo "sanitize: a GoogleTest failed under the sanitizers" >&2
  exit 1
fi

echo "sanitize: 2/3 end-to-end (prepare, run from the specimen, kill and resume)"
triax=$b/solver/triax
scene=tests/data/tiny.yaml
$triax check $scene
$triax prepare $scene -o "$work/spec.h5" -q --threads 2
$triax run $scene -o "$work/from_spec.h5" --specimen "$work/spec.h5" -q --threads 2
# Checkpoints every 0 s of wall time are off; SIGTERM writes one.
$triax run $scene -o "$work/killed.h5" -q --threads 2 &
pid=$!
sleep "${TRIAX_KILL_AFTER_S:-4}"
kill -TERM $pid 2>/dev/null || true
rc=0
wait $pid || rc=$?
if [[ $rc -eq 143 ]]; then
  [[ -f $work/killed.h5.checkpoint ]] || { echo "sanitize: no checkpoint after SIGTERM" >&2; exit 1; }
  $triax run $scene -o "$work/killed.h5" -q --threads 2
  echo "sanitize: killed at SIGTERM and resumed"
elif [[ $rc -ne 0 ]]; then
  echo "sanitize: the run to be killed failed with $rc" >&2
  exit 1
else
  echo "sanitize: the run finished before SIGTERM (raise TRIAX_KILL_AFTER_S? no: lower it)" >&2
  exit 1
fi
[[ -f $work/killed.h5 && -f $work/from_spec.h5 ]]

echo "sanitize: 3/3 fuzzing, ${fuzz_seconds} s per target, side by side"
pids=()
for t in scene state; do
  cp -r tests/fuzz/corpus/$t "$work/corpus_$t"
  mkdir -p "$work/found_$t"
  # -timeout: the first cluster scene computes the shape library (seconds in
  # Release, tens of seconds under the sanitizers on a loaded machine).
  $b/tests/fuzz/fuzz_$t -max_total_time="$fuzz_seconds" -timeout=120 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$work/found_$t/" "$work/corpus_$t" >"$work/fuzz_$t.log" 2>&1 &
  pids+=($!)
done
wait "${pids[@]}" || true # a finding shows as a file below
for t in scene state; do
  echo "  fuzz_$t:"
  grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::new_units_added|==[0-9]+==ERROR|SUMMARY)" \
    "$work/fuzz_$t.log" | sed 's/^/    /' || true
  # libFuzzer exits non-zero on a finding and leaves a crash-* (leak-,
  # timeout-, oom-) file.
  if compgen -G "$work/found_$t/*" >/dev/null; then
    echo "sanitize: fuzz_$t found an input that fails; kept in build-asan/fuzz-findings/" >&2
    mkdir -p $b/fuzz-findings
    cp "$work/found_$t"/* $b/fuzz-findings/
    tail -40 "$work/fuzz_$t.log" >&2
    exit 1
  fi
done
echo "sanitize: no sanitizer reports"
