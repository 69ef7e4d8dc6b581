# The `fast` scale, chosen from the run-time-versus-error study (`snakemake
# convergence`, README "Speed"): half-size specimens (8x fewer grains, the
# grains unchanged) at the paper's strain rates, and masses scaled so that each
# loading runs at an inertial number up to 3.6e-3 (at most 4000x the density:
# the errors follow I, not how it is reached); a faster case keeps its own.
# In that study (5 cm SM cube, against the reference s0p1_v10) I = 3.6e-3
# moved phi_max by 0.23 deg, E by 0.8 % and epsv by 0.3-0.4 % RMS, the scatter
# between time steps of one run (it was 2e-3 until 2026-12-18: the profile
# then took longer than a sitting);
# I = 1.1e-2 moved psi by 3.2 deg and E by 14 %. The
# preparation runs at 10x the density (only the packing at rest matters; the
# overlap of a collision grows as sqrt(density): at 100x a C6 compaction
# overran the 50 % overlap limit).
description: half-size specimens at the paper's strain rates, masses scaled to inertial number 3.6e-3
cases: all
length_factor: 1.0
side_factor: 0.5          # specimen edge: 5 cm for the paper's 10 cm
speed_factor: 0.5         # the same strain rate on the half-height specimen
target_strain: 0.30
inertial_number_max: 3.6e-3
density_scaling_max: 4000
# The 1 mm/s case of the loading-speed study is 10x the steps of any other
# (it keeps 1/10 of the base case's inertial number): it stops at 10 %, past
# the peak and the largest dilatancy, which is what its figure (4) compares.
case_target_strain:
  loading_speed/v1mm_s: 0.10
# What a case needs at half size: the narrow grading cannot reach e0 = 0.53 in
# a 5 cm cube (frictionless preparation leaves its interior at 0.554, the
# densest it gets): it is prepared frictionless, at that densest state, and
# says so in its e0. So is the SM realisation of seed 4: its frictionless
# interior e0 is 0.5375 at the time step's default of 2026-12-20 (the search's
# tolerance ends at 0.535; at the earlier step it reached 0.53).
case_scene:
  grain_range/narrow: {preparation: {friction_search: false, friction_angle_deg: 0}}
  realisations/seed4: {preparation: {friction_search: false, friction_angle_deg: 0}}
  mean_grain_size/d50_10mm: {preparation: {friction_search: false, friction_angle_deg: 0}}  # frictionless interior e0 0.531
scene:
  preparation: {density_scaling: 10}
  output: {interval_strain: 0.001}
