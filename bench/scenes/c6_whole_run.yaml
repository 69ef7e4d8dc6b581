# A whole C6 run for bench/whole_run.py: a 5 cm cube of six-sphere clusters
# (2.5-7.5 mm, about 1,700 clusters, 10,000 spheres), prepared with a fixed
# friction at 10x the density, loaded at 50 mm/s (masses x 10, inertial
# number 1.8e-3) to 3 % (a few minutes a run on one thread).
seed: 1
material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 30, density_kg_m3: 2600}
numerics: {local_damping: 0.08}
specimen: {grains: C6, side_m: 0.05, grid_spacing_m: 0.0078, d_min_m: 0.0025, d_max_m: 0.0075, void_ratio: 0.53}
preparation: {density_scaling: 10, wall_speed_m_s: 1.0, settle_kinetic_ratio: 3.0e-3, settle_void_ratio_change: 3.0e-3,
              friction_search: false, friction_angle_deg: 3.0, local_damping: 0.2}
test: {confining_pressure_Pa: 2.0e5}
loading: {speed_m_s: 0.05, target_strain: 0.03, density_scaling: 10}
output: {interval_strain: 0.001, snapshot_strains: []}
