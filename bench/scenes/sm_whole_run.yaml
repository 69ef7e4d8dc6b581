# A whole SM run for bench/whole_run.py: a 5 cm cube of the paper's SM grains
# (2.5-7.5 mm, about 1,000 spheres), prepared with a fixed friction, loaded at
# 100 mm/s to 5 % (about a minute a run on one thread).
seed: 3
material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 18,
           rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4, density_kg_m3: 2600}
numerics: {local_damping: 0.08}
specimen: {side_m: 0.05, d_min_m: 0.0025, d_max_m: 0.0075, void_ratio: 0.53}
preparation: {friction_search: false, friction_angle_deg: 0.3, wall_speed_m_s: 1.0, settle_kinetic_ratio: 1.0e-2}
test: {confining_pressure_Pa: 2.0e5}
loading: {speed_m_s: 0.1, target_strain: 0.05}
output: {interval_strain: 0.001, snapshot_strains: []}
