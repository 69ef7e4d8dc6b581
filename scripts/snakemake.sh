#!/usr/bin/env bash
# Snakemake, stoppable: runs .venv/bin/snakemake with these arguments (from the
# checkout's root) so that SIGTERM, SIGINT (Ctrl-C) or SIGHUP sent to this
# script reaches every running job, which then writes its checkpoint and
# stops; `scripts/snakemake.sh ... --rerun-incomplete` resumes them.
# Why a wrapper: SIGTERM to snakemake alone does not reach its jobs (it waits
# for them to finish); only a signal to the whole process group does.
# First it puts results/ right for the plan (python -m triaxdem.refresh:
# damaged files moved aside, stale scenes composed again; only listed for a
# dry run): the workflow changes no file while it is parsed.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.." || exit 2
.venv/bin/python -m triaxdem.refresh --root "$PWD" -- "$@" || exit $?
set -m # job control: snakemake and its jobs get a process group of their own
.venv/bin/snakemake "$@" &
pid=$!
stop() {
  echo "scripts/snakemake.sh: $1: stopping snakemake and its jobs (they write checkpoints)" >&2
  kill -TERM -- "-$pid" 2>/dev/null || true
}
trap 'stop SIGTERM' TERM
trap 'stop SIGINT' INT
trap 'stop SIGHUP' HUP
while :; do
  wait "$pid"
  rc=$?
  # wait returns early (above 128) when a trapped signal arrives
  if ((rc > 128)) && kill -0 "$pid" 2>/dev/null; then continue; fi
  exit "$rc"
done
