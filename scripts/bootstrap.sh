#!/usr/bin/env bash
# Bootstrap the build/run environment for triax-dem.
#
#   1. Debian packages needed to build the C++ solver (apt, only if missing).
#      (also clang, its runtimes and libomp for scripts/sanitize.sh, unless TRIAX_SANITIZE=0)
#   2. A Python virtual environment at <repo>/.venv built from
#      <repo>/requirements.txt, a lock with hashes compiled from
#      requirements.in (pip runs only when requirements.txt changed).
#   3. The `triaxdem` package (python/triaxdem, pyproject.toml) installed
#      editable into that venv, without dependencies (requirements.txt holds
#      them); pip runs only when pyproject.toml changed or the venv's triaxdem
#      is not this checkout's.
#
# Idempotent; a second run with nothing to do takes well under a second.
# Works from any cwd.
#
# Environment:
#   TRIAX_SKIP_APT=1   skip the Debian package step entirely
#   TRIAX_PYTHON=...   interpreter used to create the venv (default: python3)
#   TRIAX_WITH_YADE=1  also Debian's `yade` (the paper's code), for
#                      bench/yade_vs_triax.py only; nothing else needs it
#
# To force a clean rebuild of the venv: rm -rf .venv && scripts/bootstrap.sh
set -euo pipefail

REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$REPO_ROOT/.venv"
REQS="$REPO_ROOT/requirements.txt"
STAMP="$VENV/.requirements.sha256"
PKG_STAMP="$VENV/.triaxdem.sha256"
PYTHON="${TRIAX_PYTHON:-python3}"

APT_PACKAGES=(
  build-essential cmake g++ pkg-config
  libeigen3-dev libhdf5-dev hdf5-tools libgsl-dev libyaml-cpp-dev libqhull-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev clang-format
  git
)
# The sanitizer and fuzzing build (scripts/sanitize.sh, part of
# scripts/test.sh) needs clang, its runtimes and libomp; TRIAX_SANITIZE=0
# leaves them out.
if [[ "${TRIAX_SANITIZE:-1}" == "1" ]]; then
  APT_PACKAGES+=(clang libclang-rt-dev libomp-dev)
fi
if [[ "${TRIAX_WITH_YADE:-0}" == "1" ]]; then
  APT_PACKAGES+=(yade)
fi

log() { printf 'bootstrap: %s\n' "$*"; }
die() { printf 'bootstrap: ERROR: %s\n' "$*" >&2; exit 1; }

# Print the subset of the given Debian packages that are not installed.
missing_debs() {
  local pkg status
  for pkg in "$@"; do
    status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
    if [[ "$status" != "install ok installed" ]]; then
      printf '%s\n' "$pkg"
    fi
  done
}

# Install the given Debian packages (root only; otherwise explain and exit 1).
apt_install() {
  local cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $*"
  if [[ "${TRIAX_SKIP_APT:-0}" == "1" ]]; then
    die "missing Debian packages: $* (TRIAX_SKIP_APT=1 is set); install them with: sudo sh -c '$cmd'"
  fi
  if [[ "$(id -u)" -ne 0 ]]; then
    die "missing Debian packages: $* -- install them with: sudo sh -c '$cmd'"
  fi
  log "installing Debian packages: $*"
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$@"
}

# ---------------------------------------------------------------- 1. apt ----
if [[ "${TRIAX_SKIP_APT:-0}" == "1" ]]; then
  log "TRIAX_SKIP_APT=1: skipping Debian package check"
elif ! command -v dpkg-query >/dev/null 2>&1; then
  log "dpkg-query not found (not a Debian system?): skipping Debian package check"
else
  mapfile -t MISSING < <(missing_debs "${APT_PACKAGES[@]}")
  if (( ${#MISSING[@]} > 0 )); then
    apt_install "${MISSING[@]}"
  else
    log "Debian packages: all ${#APT_PACKAGES[@]} present"
  fi
fi

# ---------------------------------------------------------------- 2. venv ---
[[ -f "$REQS" ]] || die "requirements.txt not found at $REQS"
command -v "$PYTHON" >/dev/null 2>&1 || die "'$PYTHON' not found on PATH"

REQS_SHA="$(sha256sum "$REQS" | cut -d' ' -f1)"

# A venv whose interpreter no longer runs (e.g. the base python was removed or
# upgraded) is rebuilt from scratch.
if [[ -e "$VENV" ]] && ! "$VENV/bin/python" -c 'import sys' >/dev/null 2>&1; then
  log "existing $VENV is broken; recreating it"
  rm -rf "$VENV"
fi

if [[ -x "$VENV/bin/python" && -f "$STAMP" && "$(cat "$STAMP")" == "$REQS_SHA" ]]; then
  log "venv up to date ($VENV, requirements sha256 ${REQS_SHA:0:12})"
else
  if [[ ! -x "$VENV/bin/python" ]]; then
    # Debian's system python ships venv/ensurepip separately (python3-venv).
    if ! "$PYTHON" -c 'import venv, ensurepip' >/dev/null 2>&1; then
      log "'$PYTHON -m venv' is unavailable; python3-venv is needed"
      apt_install python3-venv
    fi
    log "creating venv at $VENV with $("$PYTHON" --version 2>&1)"
    if ! "$PYTHON" -m venv "$VENV"; then
      rm -rf "$VENV"
      if [[ "$(missing_debs python3-venv)" == "python3-venv" ]]; then
        apt_install python3-venv
        "$PYTHON" -m venv "$VENV" || { rm -rf "$VENV"; die "'$PYTHON -m venv' failed"; }
      else
        die "'$PYTHON -m venv $VENV' failed"
      fi
    fi
  fi
  log "installing Python requirements (requirements.txt changed or new venv)"
  rm -f "$STAMP" "$PKG_STAMP"
  # requirements.txt is a lock (pip-compile from requirements.in): every
  # package, pip and setuptools included, pinned with its hashes.
  "$VENV/bin/python" -m pip install --no-input --require-hashes -r "$REQS"
  printf '%s\n' "$REQS_SHA" > "$STAMP"
  log "venv ready: $("$VENV/bin/python" --version 2>&1), snakemake $("$VENV/bin/snakemake" --version 2>/dev/null || echo '?')"
fi

# ------------------------------------------------------------ 3. triaxdem ---
# Editable: the venv's triaxdem is python/triaxdem of this checkout, so a
# change to its code needs no reinstall; only pyproject.toml (its metadata)
# does. Checked from / with no PYTHONPATH, so that only the install counts.
PKG_SHA="$(sha256sum "$REPO_ROOT/pyproject.toml" | cut -d' ' -f1)"
installed_at() {
  (cd / && env -u PYTHONPATH "$VENV/bin/python" -c 'import triaxdem; print(triaxdem.__file__)' 2>/dev/null) || true
}
if [[ -f "$PKG_STAMP" && "$(cat "$PKG_STAMP")" == "$PKG_SHA" \
      && "$(installed_at)" == "$REPO_ROOT/python/triaxdem/__init__.py" ]]; then
  log "triaxdem up to date (editable from $REPO_ROOT/python)"
else
  log "installing triaxdem (editable, from $REPO_ROOT)"
  rm -f "$PKG_STAMP"
  "$VENV/bin/python" -m pip install --no-input --quiet --no-deps --no-build-isolation -e "$REPO_ROOT"
  [[ "$(installed_at)" == "$REPO_ROOT/python/triaxdem/__init__.py" ]] \
    || die "triaxdem does not import from $REPO_ROOT/python after the install"
  printf '%s\n' "$PKG_SHA" > "$PKG_STAMP"
  log "triaxdem installed: $(installed_at)"
fi
