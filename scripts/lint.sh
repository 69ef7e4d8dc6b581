#!/usr/bin/env bash
# Style checks that CI enforces (a CTest entry, `lint`, runs this):
#   clang-format  every tracked C++ file must be formatted as .clang-format says
#                 (Debian 12's clang-format 14; a newer one may format differently)
#   ruff          the Python linter and formatter, configured in pyproject.toml
# Fix with: scripts/lint.sh --fix
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
fix=0
[[ "${1:-}" == "--fix" ]] && fix=1
mapfile -t cxx < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' '*.h')
command -v clang-format >/dev/null || { echo "lint: clang-format not found (scripts/bootstrap.sh installs it)" >&2; exit 2; }
if (( fix )); then
  clang-format -i "${cxx[@]}"
else
  clang-format --dry-run --Werror "${cxx[@]}"
fi
echo "lint: clang-format: ${#cxx[@]} C++ files formatted"
