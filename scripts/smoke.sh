#!/usr/bin/env bash
# The main job: bootstrap, build, and run the smoke reproduction through
# Snakemake on 2 cores. Results and figures land under results/smoke/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/bootstrap.sh
./scripts/build.sh
# through the wrapper, so that SIGTERM or Ctrl-C stops the jobs with checkpoints
scripts/snakemake.sh --cores 2 smoke "$@"
echo "smoke: HDF5 results in results/smoke/<study>/<case>/result.h5, figures in results/smoke/figures/"
# the report and its scorecard line
echo "smoke: report results/smoke/report.md: $(grep -m1 -o '[0-9]* of [0-9]* pass marks within tolerance.*claims hold[^*]*' results/smoke/report.md || echo 'no scorecard line')"
