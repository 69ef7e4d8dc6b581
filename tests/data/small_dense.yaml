# A small dense specimen of spheres with moments (about 500 grains), prepared
# to the target e0 by the friction search and loaded to 10 %: the CI check of
# the triaxial test (tests/python/test_triaxial.py). e0 = 0.60 because in a
# specimen 8 d50 wide even frictionless preparation leaves the interior at
# e = 0.557; the paper's 0.53 needs the paper's 20 d50.
seed: 11
material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 18,
           rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4, density_kg_m3: 2600}
numerics: {local_damping: 0.08}
specimen: {side_m: 0.02, d_min_m: 0.00125, d_max_m: 0.00375, void_ratio: 0.60}
preparation: {wall_speed_m_s: 1.0, settle_kinetic_ratio: 1.0e-3}
test: {confining_pressure_Pa: 2.0e5}
# servo_gain: the default since the feed-forward servo, written out for the
# servo-accuracy test (test_triaxial.py)
loading: {speed_m_s: 0.2, target_strain: 0.10, servo_gain: 1.0}
output: {interval_strain: 0.0005, snapshot_strains: [0, 0.05, 0.10]}
