# A small dense specimen of six-sphere clusters (C6, model 1: no contact
# moments), about 400 clusters of 1.25-3.75 mm in a 16 mm cube, prepared
# frictionless (the densest this box allows) and loaded to 10 %: the CI check
# of rigid clusters (tests/python/test_clusters.py).
seed: 5
material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 30, density_kg_m3: 2600}
numerics: {local_damping: 0.08}
specimen: {grains: C6, side_m: 0.016, d_min_m: 0.00125, d_max_m: 0.00375, void_ratio: 0.60}
preparation: {wall_speed_m_s: 1.0, settle_kinetic_ratio: 1.0e-3, friction_search: false, friction_angle_deg: 0}
test: {confining_pressure_Pa: 2.0e5}
loading: {speed_m_s: 0.2, target_strain: 0.10}
output: {interval_strain: 0.0005, snapshot_strains: [0, 0.10]}
