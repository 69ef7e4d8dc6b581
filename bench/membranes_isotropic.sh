#!/usr/bin/env bash
# The membranes' isotropic state on the test specimen at 6 d50 (1.5 cm, 4
# pressure parts) and 12 d50 (3 cm, 8 parts): the grains' stress (Love's
# average with their boundary contacts) against sigma_c on each axis, sigma1,
# and the rings' hoop stress (the membrane correction). Prints one
# "isotropic <side> m: ..." line per specimen.
# The prepared specimens are kept in the folder given as the second argument
# (TRIAX_SPECIMEN_DIR; default a new temporary folder, removed at the end):
# the first run prepares and writes them, a later run with the same folder
# starts from them (their specimen key is checked), so a rerun or another
# build only seats and measures. The 3 cm preparation is 60,400 steps.
# Usage: bench/membranes_isotropic.sh [build dir, default build] [specimen folder]
set -euo pipefail
build=${1:-build}
dir=${2:-}
if [[ -z $dir ]]; then
  dir=$(mktemp -d)
  trap 'rm -rf "$dir"' EXIT
fi
mkdir -p "$dir"
# One thread: results are the same for any count, and on a machine whose
# cores other jobs share, OpenMP's threads wait for each other at every
# parallel loop (earlier runs of the 3 cm test never reached their first look;
# with one thread it prepares as `triax prepare --threads 1` does).
OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} TRIAX_SPECIMEN_DIR=$dir nice -n 10 "$build/tests/triax_tests" --gtest_also_run_disabled_tests \
  --gtest_filter='Membranes.AnIsotropicStateHoldsSigma:Membranes.DISABLED_AnIsotropicStateHoldsSigmaAtTwelveGrainDiameters'
