# The paper's specimens and settings, unchanged: real masses at the paper's
# loading speeds (about 55 days of CPU on 2 cores for `all`, docs/benchmarks.md).
# The numerics study (`snakemake convergence`) runs here: its cases set their
# own mass scaling.
description: the paper's specimens, loading speeds and masses, unscaled
cases: all
length_factor: 1.0
side_factor: 1.0
speed_factor: 1
target_strain: 0.30
scene: {}
