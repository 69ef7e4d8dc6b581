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
# What a case needs at this size. The C6 specimens prepare at a fixed
# preparation friction, not by the search: at 80,040 spheres one search trial
# costs 25-60 min on one core (four to six trials, 2-4 h, more than a
# sitting), and the search's answers are known. The
# dense one at 2.83 deg, the angle the `fast` scale's search found for these
# grains (interior e0 0.5331; a paper-size search of 2026-12-14 found 3.00 deg
# -> 0.535); the loose one at 29.08 deg (`fast`: 0.7941; near 29 deg e0 jumps
# between 0.78 and 0.83 from one trial to the next). Every case that loads the
# dense C6 specimen carries the same keys, so they share it. The e0 each gets
# is in its result (and in the record), against the paper's 0.53 and 0.79.
# The mixtures likewise, at the angles the `fast` search found: A (51,973
# spheres) 5.66 deg (interior e0 0.5310), B (158,550) 6.87 deg (0.5259), C
# (156,779) 3.55 deg (0.5318); the other contact moduli, Ec 3 GPa 2.37 deg
# (0.5320) and 0.03 GPa 7.54 deg (0.5297); SM with d50 = 2.5 mm (63,995
# spheres) 0.457 deg, the angle of the SM packing at 7,982 spheres (0.5305 at
# `fast` and at `paper`).
# The narrow grading (9,401 spheres), as at `fast`: frictionless preparation
# leaves its interior at e0 0.547, the densest it gets (2026-12-24, default
# step; the search refuses 0.53 as out of reach): it is prepared frictionless.
# The unload-reload cycle loads with masses x 100, not the x 3990 the
# inertial number gives: at x 3990 the platen's reversal at 0.4 % dropped q
# from 313 to 116 kPa within 0.015 % strain and q rose again while still
# unloading (E_ur -103 MPa, an artefact); at x 100, 12,929 loading steps, the
# loop is clean: E_ur 81 MPa (2026-12-22).
case_scene:
  grain_range/narrow: {preparation: {friction_search: false, friction_angle_deg: 0}}
  void_ratio/dense: &c6_dense {preparation: {friction_search: false, friction_angle_deg: 2.83}}
  contact_modulus/Ec_0p3GPa: *c6_dense
  damping/a0p01: *c6_dense
  damping/a0p04: *c6_dense
  damping/a0p08: *c6_dense
  damping/a0p20: *c6_dense
  damping/a0p50: *c6_dense
  loading_speed/v100mm_s: *c6_dense
  loading_speed/v10mm_s: *c6_dense
  loading_speed/v1mm_s: *c6_dense
  unload_reload/cycle: {<<: *c6_dense, loading: {density_scaling: 100}}  # the dense specimen, its own masses
  shape_mixture/A: {preparation: {friction_search: false, friction_angle_deg: 5.66}}
  shape_mixture/B: {preparation: {friction_search: false, friction_angle_deg: 6.87}}
  shape_mixture/C: {preparation: {friction_search: false, friction_angle_deg: 3.55}}
  contact_modulus/Ec_3GPa: {preparation: {friction_search: false, friction_angle_deg: 2.37}}
  contact_modulus/Ec_0p03GPa: {preparation: {friction_search: false, friction_angle_deg: 7.54}}
  mean_grain_size/d50_2p5mm: {preparation: {friction_search: false, friction_angle_deg: 0.457}}
  void_ratio/loose: {preparation: {friction_search: false, friction_angle_deg: 29.08}}
