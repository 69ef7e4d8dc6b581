# The paper's specimens (10 cm cubes, the paper's grains) at the paper's
# strain rates, with masses scaled so that each loading runs at an inertial
# number up to 3.6e-3 (at most 4000x the density), as the `fast` scale does
# at half size: the convergence study (5 cm SM cube against its unscaled
# reference) found I = 3.6e-3 within the scatter between time steps of one run
# (phi_max +0.23 deg, E +0.8 %, epsv 0.3-0.4 % RMS; docs/benchmarks.md). The
# preparation runs at 10x the density (only the packing at rest matters).
# `exact` keeps the real masses.
description: the paper's specimens and strain rates, masses scaled to inertial number 3.6e-3
cases: all
length_factor: 1.0
side_factor: 1.0
speed_factor: 1
target_strain: 0.30
inertial_number_max: 3.6e-3
density_scaling_max: 4000
scene:
  preparation: {density_scaling: 10}
# What a case needs at this size. The 10 mm grains in the 10 cm box (997
# spheres, the `fast` scale's SM cube at twice its size): at the default step
# (0.8 of the critical estimate) the preparation stopped on the energy ledger
# at step 1019 (closure 5.4e-3 of the energy scale, above its 5e-3); at 0.5 it
# prepares (interior e0 0.5326, 78,600 steps; 2026-12-22).
case_scene:
  mean_grain_size/d50_10mm: {numerics: {time_step_safety_factor: 0.5}}
