# Probe: C6 5 cm prepared looser (mu_prep 10 deg, e0 about 0.63): does psi fall toward the paper 40 deg?
seed: 1
material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 30, density_kg_m3: 2600}
numerics: {local_damping: 0.08}
specimen: {grains: C6, side_m: 0.05, grid_spacing_m: 0.0078, d_min_m: 0.0025, d_max_m: 0.0075, void_ratio: 0.63}
preparation: {density_scaling: 10, wall_speed_m_s: 1.0, settle_kinetic_ratio: 3.0e-3, settle_void_ratio_change: 3.0e-3,
              friction_search: false, friction_angle_deg: 10.0, local_damping: 0.2}
test: {confining_pressure_Pa: 2.0e5}
loading: {speed_m_s: 0.05, target_strain: 0.10, density_scaling: 10}
output: {checkpoint_interval_s: 300, snapshot_strains: [0, 0.10]}
