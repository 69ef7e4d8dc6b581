#!/usr/bin/env bash
# The membranes' isotropic state on the test specimen at 6 d50 (1.5 cm, 4
# pressure parts) and 12 d50 (3 cm, 8 parts): the grains' stress (Love's
# average with their boundary contacts) against sigma_c on each axis, sigma1,
# and the rings' hoop stress (the membrane correction). Prints one
# "isotropic <side> m: ..." line per specimen. The 6 d50 one takes 2-6
# minutes on one shared core; the 12 d50 one prepares its 3 cm specimen
# first and had not reached its first look after 27 minutes on a core shared
# with four other jobs (2026-12-24: not measured yet with the latex rings).
# Usage: bench/membranes_isotropic.sh [build dir, default build]
set -euo pipefail
build=${1:-build}
exec nice -n 10 "$build/tests/triax_tests" --gtest_also_run_disabled_tests \
  --gtest_filter='Membranes.AnIsotropicStateHoldsSigma:Membranes.DISABLED_AnIsotropicStateHoldsSigmaAtTwelveGrainDiameters'
