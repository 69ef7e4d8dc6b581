# The paper's parameter sets (spec section 3), each defined once, as scene keys
# (see solver/README.md). `common` holds what every study shares unless its
# case says otherwise (spec section 4: sigma_c = 200 kPa, e0 = 0.53, rigid
# smooth walls, 10 cm cube, d50 = 5 mm in 2.5-7.5 mm, 10 mm/s, alpha = 0.08).
common:
  seed: 1
  test: {confining_pressure_Pa: 2.0e5}
  specimen: {side_m: 0.1, d_min_m: 0.0025, d_max_m: 0.0075, void_ratio: 0.53}
  preparation: {friction_angle_deg: 0}
  loading: {speed_m_s: 0.01, target_strain: 0.30}
  numerics: {local_damping: 0.08}
  walls: {top_bottom_friction_deg: 0, lateral_friction_deg: 0}
  output: {snapshot_strains: [0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30]}

sets:
  # Sec. 3.1: symmetric clusters of six spheres, no contact moments.
  C6:
    material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 30, density_kg_m3: 2600}
    specimen: {grains: C6}
    # Frictionless cluster packings creep under sigma_c (E_kin/E_el near 0.02,
    # e still falling 3e-3 per 10 wave crossings, at the paper's size): a
    # search trial counts as settled at E_kin < 3e-3 E_el, or with e steady
    # to 3e-3 over the window and E_kin < 3e-2 E_el (solver/README.md).
    preparation: &cluster_settle {settle_kinetic_ratio: 3.0e-3, settle_void_ratio_change: 3.0e-3}
  # Sec. 3.2: three cluster shapes in equal parts (the mixture is the case).
  MIX:
    material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 30, density_kg_m3: 2600}
    specimen: {grains: mixture_B}
    preparation: *cluster_settle
  # Secs. 3.3-3.4: spheres with contact moments.
  SM:
    material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 18,
               rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4, density_kg_m3: 2600}
    specimen: {grains: spheres}
