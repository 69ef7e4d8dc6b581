# The rigid-wall pair of membranes_3cm_membranes.yaml (one specimen for both).
seed: 5
material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 18,
           rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4}
specimen: {side_m: 0.030000, d_min_m: 0.00125, d_max_m: 0.00375, void_ratio: 0.53}
preparation: {friction_angle_deg: 0, friction_search: false, wall_speed_m_s: 1.0,
              settle_kinetic_ratio: 1.0e-2}
numerics: {max_overlap_fraction: 3}
loading: {speed_m_s: 0.2, target_strain: 0.1}
output: {interval_strain: 0.001, snapshot_strains: [0, 0.02, 0.05, 0.1]}
