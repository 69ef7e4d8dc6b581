# C6 (sec. 3.1) dense at the paper's size: 10 cm cube, 2.5-7.5 mm clusters
# (grain diameter = enclosing-sphere diameter), interior e0 = 0.53 by the
# friction search in [0, 10] deg, stage-0 damping 0.2, preparation at 100x the
# density (stages 0 and 1 only; the loading is at the true density); loaded at
# 100 mm/s (the paper saw no effect of the speed from 1 to 100 mm/s) to 15 %;
# generation grid 7.8 mm (just above d_max) so the walls have less empty box
# to close. Settled at E_kin < 3e-3 E_el, or a box e steady to 3e-3 over 10
# wave crossings with E_kin < 3e-2 E_el: the frictionless first trial creeps
# with E_kin/E_el near 0.02 for a long time (its e still falling 3e-3 per 10
# crossings); the search needs only to know it is denser than the target.
# Loaded with masses x10 (inertial number 1.8e-3 instead of 5.7e-4; the
# convergence study puts I <= 3.6e-3 within 0.24 deg of phi_max and 1 % of E):
# the loading takes a third of the steps.
seed: 1
material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 30, density_kg_m3: 2600}
numerics: {local_damping: 0.08}
specimen: {grains: C6, side_m: 0.1, grid_spacing_m: 0.0078, d_min_m: 0.0025, d_max_m: 0.0075, void_ratio: 0.53}
preparation: {density_scaling: 100, wall_speed_m_s: 1.0, settle_kinetic_ratio: 3.0e-3, settle_void_ratio_change: 3.0e-3,
              search_max_friction_deg: 10, local_damping: 0.2}
test: {confining_pressure_Pa: 2.0e5}
loading: {speed_m_s: 0.1, target_strain: 0.15, density_scaling: 10}
output: {checkpoint_interval_s: 300, snapshot_strains: [0, 0.05, 0.10, 0.15]}
