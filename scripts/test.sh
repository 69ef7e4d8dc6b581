#!/usr/bin/env bash
# The whole test suite: bootstrap and build if needed, then ctest (GoogleTest
# physics tests and the pytest suite), then the sanitizer and fuzzing check
# (scripts/sanitize.sh; TRIAX_SKIP_SANITIZE=1 leaves it out).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/bootstrap.sh
./scripts/build.sh
ctest --test-dir build --output-on-failure --timeout 1500 -j2 "$@"
if [[ "${TRIAX_SKIP_SANITIZE:-0}" != "1" ]]; then
  ./scripts/sanitize.sh
fi
