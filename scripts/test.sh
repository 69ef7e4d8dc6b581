#!/usr/bin/env bash
# The whole test suite: bootstrap and build if needed, then ctest (GoogleTest
# physics tests and the pytest suite), then the sanitizer and fuzzing check
# (scripts/sanitize.sh: an ASan+UBSan build, the C++ tests and an end-to-end
# run under it, each fuzz target for TRIAX_FUZZ_SECONDS). TRIAX_SANITIZE=0
# leaves that check out (a quicker local run; CI runs it).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/bootstrap.sh
./scripts/build.sh
ctest --test-dir build --output-on-failure --timeout 1500 -j2 "$@"
if [[ "${TRIAX_SANITIZE:-1}" == "1" ]]; then
  ./scripts/sanitize.sh
fi
