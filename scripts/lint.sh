#!/usr/bin/env bash
# Style checks that CI enforces (a CTest entry, `lint`, runs this):
#   clang-format  every tracked C++ file must be formatted as .clang-format says
#                 (Debian 12's clang-format 14; a newer one may format differently)
#   ruff          every tracked Python file must pass `ruff check` and `ruff format --check`
#                 (the venv's ruff, pinned in requirements.txt; configured in pyproject.toml;
#                 Snakefile and rules/*.smk are Snakemake, which ruff cannot parse)
#   layers        no file of solver/src includes one from a folder above its own, in
#                 this order, lowest first (scripts/check_layers.py; ARCHITECTURE.md):
# Fix with: scripts/lint.sh --fix
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
solver_layers=(core laws bodies contacts integration measurements boundaries simulation preparation scene triaxial io
  search app)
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
mapfile -t py < <(git ls-files --cached --others --exclude-standard '*.py')
ruff=.venv/bin/ruff
[[ -x "$ruff" ]] || { echo "lint: $ruff not found (scripts/bootstrap.sh installs it from requirements.txt)" >&2; exit 2; }
if (( fix )); then
  "$ruff" check --fix "${py[@]}"
  "$ruff" format "${py[@]}"
else
  "$ruff" check "${py[@]}"
  "$ruff" format --check "${py[@]}"
fi
echo "lint: ruff: ${#py[@]} Python files checked and formatted"
python3 scripts/check_layers.py solver/src "${solver_layers[@]}"
echo "lint: layers: no include runs up the ${#solver_layers[@]} layers of solver/src"
