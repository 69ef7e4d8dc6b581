# The paper's specimens and settings, unchanged: real masses at the paper's
# loading speeds (`all`: estimated 47 days on 2 cores, 2,270 CPU hours:
# `python -m triaxdem.cost estimate --scale exact --cores 2`, docs/running.md).
# The numerics study (`snakemake convergence`) runs here: its cases set their
# own mass scaling.
description: the paper's specimens, loading speeds and masses, unscaled
cases: all
length_factor: 1.0
side_factor: 1.0
speed_factor: 1
target_strain: 0.30
scene: {}
