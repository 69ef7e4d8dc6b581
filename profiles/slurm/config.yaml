# Snakemake 9 profile: the triax workflow on a SLURM cluster, each simulation
# (rules `prepare` and `run`) one SLURM job, through snakemake-executor-plugin-slurm
# (pinned in requirements.txt).
#
#   .venv/bin/snakemake --profile profiles/slurm smoke
#   .venv/bin/snakemake --profile profiles/slurm all --config scale=paper threads_per_run=8
#
# Run it from the login node, inside a tmux/screen session: snakemake stays
# in the foreground, submits with sbatch and polls sacct until all is done.
#
# Adapting it to your cluster
# ---------------------------
# * Partition and account come from the environment, so the file needs no edit:
#     TRIAX_SLURM_PARTITION=compute TRIAX_SLURM_ACCOUNT=proj123 snakemake --profile profiles/slurm ...
#   Unset, no partition is passed and the plugin takes the partition that
#   `sinfo` marks as default (`*`). Unset, no account is passed: the plugin
#   tries to guess one from your last jobs, but its guess fails in 2.8.0
#   ("sacct: invalid option -- '1'", a pipe it runs without a shell), so it
#   submits without `-A` and SLURM uses your default account. That is fine where
#   accounts are not enforced or you have a DefaultAccount (`sacctmgr show user
#   $USER`); otherwise set TRIAX_SLURM_ACCOUNT. A given account is checked
#   against `sacctmgr`/`sshare` first and the run stops if it is not yours.
# * CPUs: each simulation asks for `--cpus-per-task` = its `threads`, i.e. the
#   workflow's `threads_per_run` (config/config.yaml, default 1); raise it with
#   `--config threads_per_run=N`.
# * Memory and wall time: `prepare` and `run` declare `mem_mb` and `runtime`
#   (minutes) in rules/simulate.smk. Each job's runtime is its own cost
#   estimate (python -m triaxdem.cost: the solver's step counts for that
#   scene x the measured cost of a step, config/cost_model.yaml) x the
#   model's margin (2), at least its floor (30 min); a copy of an identical
#   scene asks for the floor. See them with a dry run (`-n`, the `resources:`
#   line of each job) and the whole profile with
#   `.venv/bin/python -m triaxdem.cost estimate --scale paper --cores N`.
#   The estimate is for this kind of machine: on slower nodes raise
#   runtime.margin in config/cost_model.yaml, or refit the rates from your own
#   finished runs (`python -m triaxdem.cost fit results/<scale> --write`).
#   Without a built solver to ask, a job asks for the flat 1 day (prepare) /
#   7 days (run) of before. If your partition allows less, override per rule
#   under `set-resources` below (uncomment and edit), e.g.
#   `run: {runtime: 2880}`. `default-resources` only fills what a rule lacks.
# * The scene and figure rules are `localrule`s: they run on the login node
#   (at most `local-cores` at once) and never go through SLURM.
# * `jobs` caps how many SLURM jobs are queued/running at once.
# * Anything sbatch takes that has no resource of its own goes into
#   `slurm_extra` (e.g. "'--qos=long --constraint=avx2'"); see the plugin's docs
#   for gres/gpu, `--slurm-qos`, `--slurm-reservation` and array jobs.
# * Logs of each SLURM job: .snakemake/slurm_logs/rule_<rule>/<wildcards>/<jobid>.log
#   (kept only for failed jobs unless `slurm-keep-successful-logs: true`).
#
# The file is a YTE template (https://yte-template-engine.github.io): keys
# starting with `?` are Python evaluated when snakemake reads the profile.
__use_yte__: true
__definitions__:
  - import os

executor: slurm
jobs: 50
local-cores: 1
# The shared file system of a cluster may show a job's output late.
latency-wait: 60
# Seconds to the first sacct poll after submission (plugin default 40).
slurm-init-seconds-before-status-checks: 20
printshellcmds: true
rerun-incomplete: true

default-resources:
  mem_mb: 2000
  runtime: 60
  ?if os.environ.get("TRIAX_SLURM_PARTITION"):
    slurm_partition: ?os.environ["TRIAX_SLURM_PARTITION"]
  ?if os.environ.get("TRIAX_SLURM_ACCOUNT"):
    slurm_account: ?os.environ["TRIAX_SLURM_ACCOUNT"]

# Per-rule overrides (they win over the rule's own resources):
# set-resources:
#   prepare:
#     runtime: 1440
#     mem_mb: 4000
#   run:
#     runtime: 2880
#     slurm_extra: "'--qos=long'"
