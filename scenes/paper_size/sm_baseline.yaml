# The paper's SM baseline at the paper's size with the preparation friction
# searched so that the interior e0 = 0.53; the search bracket is [0, 5] deg
# (frictionless gives about 0.52, 3.5 deg about 0.59); stage-0 damping 0.2
# only to bring each trial to rest sooner; loaded at 100 mm/s to 30 %.
seed: 1
material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 18,
           rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4, density_kg_m3: 2600}
numerics: {local_damping: 0.08}
specimen: {side_m: 0.1, d_min_m: 0.0025, d_max_m: 0.0075, void_ratio: 0.53}
preparation: {wall_speed_m_s: 1.0, settle_kinetic_ratio: 1.0e-3, search_max_friction_deg: 5, local_damping: 0.2}
test: {confining_pressure_Pa: 2.0e5}
loading: {speed_m_s: 0.1, target_strain: 0.30}
output: {checkpoint_interval_s: 120, snapshot_strains: [0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30]}
