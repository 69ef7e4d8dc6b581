# The smoke reproduction: every runnable study family at its smallest real case,
# shrunk so the whole workflow runs in minutes on 2 cores. Lengths of grains and
# specimen are scaled together (d50/h kept) and the specimen edge once more
# (fewer grains); the loading is faster and stops at 10 %.
description: CI-sized miniature of each study (about 200 grains, to 10 % strain)
cases: smoke              # run only the cases each study lists under `smoke:`
length_factor: 0.5        # grain diameters, grid spacing and specimen edge
side_factor: 0.3          # specimen edge once more
speed_factor: 20          # loading speed
target_strain: 0.10
# The smoke SM specimen is 6 d50 tall: its membrane has 7 rows of spheres, too
# few for the paper's 8 pressure parts (at most one part per row); 4 parts
# of 1-2 rows each.
case_scene:
  membranes/membranes: {membranes: {pressure_parts: 4}}
scene:                    # scene keys set for every run of this scale
  # A specimen 6 d50 wide cannot reach the paper's bulk e0 (see solver/README.md):
  # the smoke prepares with the case's fixed friction instead of the search.
  # (and keeps the solver's default void-ratio rule, which the cluster sets loosen)
  preparation: {wall_speed_m_s: 1.0, settle_kinetic_ratio: 1.0e-2, settle_void_ratio_change: 2.0e-4, friction_search: false}
  output: {interval_strain: 0.001, snapshot_strains: [0, 0.05, 0.10], checkpoint_interval_s: 0}
