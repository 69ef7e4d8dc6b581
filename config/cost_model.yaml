# The cost model of python -m triaxdem.cost (estimate, and the SLURM runtime
# of each prepare and run job, rules/simulate.smk). Every number says where it
# came from; `python -m triaxdem.cost fit results/<scale> --write` replaces
# the rates whose source starts with "fit:" and the preparation ratio by
# those measured in the given results folders, and keeps the others.
#
# rates: sphere-steps per second of one job (a cluster's member spheres
#   count), by grain kind (spheres: set SM; clusters: C6 and the mixtures),
#   OpenMP threads and specimen size (spheres); interpolated in log-log
#   between sizes, the nearest kept beyond them.
# preparation: stage 0 settles, so its steps are modelled: the steps to
#   close the grid box onto the specimen at the wall speed (the solver
#   reports them) x steps_per_compression_step, x search_trials when the
#   preparation friction is searched; stage 1 (in the run job) its minimum,
#   three wave crossings (the solver reports it), x friction_switch_per_min_step.
#   A preparation's rate is rate_factor x the loading's at its size (rates
#   are the loading's: dense packings, as the benchmarks step).
# runtime: a SLURM job asks for margin x its estimate, at least floor_minutes.
rates:
- kind: spheres
  threads: 1
  spheres: 5070
  sphere_steps_per_s: 3390000.0
  source: 'docs/benchmarks.md 2026-12-14 (after that day''s step changes): triax_bench DenseStep/5000/1,
    1,497 us a step'
- kind: spheres
  threads: 2
  spheres: 5070
  sphere_steps_per_s: 5600000.0
  source: 'docs/benchmarks.md 2026-12-14: triax_bench DenseStep/5000/2, 905 us a step'
- kind: spheres
  threads: 1
  spheres: 8085
  sphere_steps_per_s: 3100000.0
  source: 'docs/benchmarks.md 2026-12-14 02:40, paper-size SM 10 cm: triax_bench DenseStep/8000/1, 3.10-3.45e6
    (the lower)'
- kind: spheres
  threads: 2
  spheres: 8085
  sphere_steps_per_s: 5970000.0
  source: 'docs/benchmarks.md 2026-12-14 02:40, paper-size SM 10 cm: triax_bench DenseStep/8000/2'
- kind: clusters
  threads: 1
  spheres: 6000
  sphere_steps_per_s: 5710000.0
  source: 'docs/benchmarks.md 2026-12-14: triax_bench DenseStepC6/1000/1, 1,051 us a step'
- kind: clusters
  threads: 2
  spheres: 6000
  sphere_steps_per_s: 10500000.0
  source: 'docs/benchmarks.md 2026-12-14: triax_bench DenseStepC6/1000/2, 574 us a step'
- kind: clusters
  threads: 1
  spheres: 66150
  sphere_steps_per_s: 4480000.0
  source: 'docs/benchmarks.md 2026-12-14 02:40, paper-size C6 (11,025 clusters): triax_bench DenseStepC6/11000/1,
    4.48-4.68e6 (the lower)'
- kind: clusters
  threads: 2
  spheres: 66150
  sphere_steps_per_s: 7500000.0
  source: 'docs/benchmarks.md 2026-12-14 02:40, paper-size C6: triax_bench DenseStepC6/11000/2, 7.50-7.58e6
    (the lower)'
- kind: clusters
  threads: 1
  spheres: 2268
  sphere_steps_per_s: 8800000.0
  source: 'fit: results/smoke (2026-12-18, main a98aac99929f): median of 5 jobs (contact_modulus/Ec_0p03GPa, contact_modulus/Ec_0p3GPa,
    damping/a0p50, loading_speed/v100mm_s, unload_reload/cycle); CPU time of the benchmark file with its
    unsampled tail (one thread), else the solver''s wall_time_s'
- kind: clusters
  threads: 1
  spheres: 4380
  sphere_steps_per_s: 7720000.0
  source: 'fit: results/smoke (2026-12-18, main a98aac99929f): median of 1 jobs (shape_mixture/B); CPU time of the benchmark file with
    its unsampled tail (one thread), else the solver''s wall_time_s'
- kind: spheres
  threads: 1
  spheres: 90
  sphere_steps_per_s: 4820000.0
  source: 'fit: results/smoke (2026-12-18, main a98aac99929f): median of 2 jobs (mean_grain_size/d50_10mm, specimen_size/cube_5cm);
    CPU time of the benchmark file with its unsampled tail (one thread), else the solver''s wall_time_s'
- kind: spheres
  threads: 1
  spheres: 179
  sphere_steps_per_s: 5310000.0
  source: 'fit: results/smoke (2026-12-18, main a98aac99929f): median of 1 jobs (grain_range/wide); CPU time of the benchmark file with
    its unsampled tail (one thread), else the solver''s wall_time_s'
- kind: spheres
  threads: 1
  spheres: 215
  sphere_steps_per_s: 4220000.0
  source: 'fit: results/smoke (2026-12-18, main a98aac99929f): median of 3 jobs (grain_range/base, realisations/seed2, wall_roughness/rough);
    CPU time of the benchmark file with its unsampled tail (one thread), else the solver''s wall_time_s'
- kind: spheres
  threads: 1
  spheres: 256
  sphere_steps_per_s: 4880000.0
  source: 'fit: results/smoke (2026-12-18, main a98aac99929f): median of 1 jobs (grain_range/narrow); CPU time of the benchmark file
    with its unsampled tail (one thread), else the solver''s wall_time_s'
preparation:
  steps_per_compression_step:
    value: 0.825
    source: 'fit: results/smoke (2026-12-18, main a98aac99929f): median over the specimens without a search'
  friction_switch_per_min_step:
    value: 1.0
    source: 'fit: results/smoke (2026-12-18, main a98aac99929f): median over the runs (stage 1; copies left out)'
  rate_factor:
    value: 1.39
    source: 'fit: results/smoke (2026-12-18, main a98aac99929f): median over the specimens: their rate over the loading''s at their
      size'
  search_trials:
    value: 4
    source: 'docs/benchmarks.md: both paper-size runs searched the preparation friction in 4 trials (SM
      baseline, C6 dense)'
runtime:
  margin: 2
  floor_minutes: 30
