#!/usr/bin/env bash
# The whole test suite: bootstrap and build if needed, then ctest (GoogleTest
# physics tests and the pytest suite); with TRIAX_SANITIZE=1 also the
# sanitizer and fuzzing check (scripts/sanitize.sh: about 20 min on 2 cores
# today, and one fuzz input still times out, so CI does not run it yet).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/bootstrap.sh
./scripts/build.sh
ctest --test-dir build --output-on-failure --timeout 1500 -j2 "$@"
if [[ "${TRIAX_SANITIZE:-0}" == "1" ]]; then
  ./scripts/sanitize.sh
fi
