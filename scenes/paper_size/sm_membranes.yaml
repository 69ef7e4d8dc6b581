# Figure 26-28's membrane run at the paper's size: the SM baseline
# (sm_baseline.yaml, its rigid-wall twin: the same keys but walls.lateral)
# with the paper's flexible membranes (1.1 d50 spheres on a d50 triangular
# grid, 0.01 of the grains' stiffness, 8 pressure parts), loaded to 30 %.
# The two share one prepared specimen (membranes.* and walls.lateral do not
# shape it): `triax prepare sm_baseline.yaml -o sm_specimen.h5`, then
# `triax run <scene> --specimen sm_specimen.h5` for each.
seed: 1
material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 18,
           rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4, density_kg_m3: 2600}
numerics: {local_damping: 0.08}
specimen: {side_m: 0.1, d_min_m: 0.0025, d_max_m: 0.0075, void_ratio: 0.53}
preparation: {wall_speed_m_s: 1.0, settle_kinetic_ratio: 1.0e-3, search_max_friction_deg: 5, local_damping: 0.2}
test: {confining_pressure_Pa: 2.0e5}
loading: {speed_m_s: 0.1, target_strain: 0.30}
walls: {lateral: membranes}
membranes: {sphere_diameter_ratio: 1.1, spacing_ratio: 1.0, stiffness_ratio: 0.01, pressure_parts: 8}
output: {checkpoint_interval_s: 120, snapshot_strains: [0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30]}
