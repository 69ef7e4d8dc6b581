# The paper's qualitative findings (sec. 3 text and the conclusions of sec. 4) as
# checks a reproduction passes or fails. The format, the kinds and the operand
# rules are described in README.md beside this file; quantities come from
# quantities.yaml, studies and cases from studies/*.yaml.
#
# Operand: {study, case, quantity}. `case` may be a list: the claim must then hold
# for every listed case. Numbers (bound, tol, value) are in the quantity's unit.
claims:
  # ------------------------------------------------------------ C6: initial void ratio
  - id: c6_phi_max_rises_as_e0_falls
    text: The dense six-sphere specimen reaches a higher peak friction angle than the loose one.
    kind: greater
    a: {study: void_ratio, case: dense, quantity: phi_max}
    b: {study: void_ratio, case: loose, quantity: phi_max}
    source: sec. 3.1, fig. 2; sec. 4
  - id: c6_psi_max_rises_as_e0_falls
    text: The dense specimen dilates more steeply than the loose one.
    kind: greater
    a: {study: void_ratio, case: dense, quantity: psi_max}
    b: {study: void_ratio, case: loose, quantity: psi_max}
    source: sec. 3.1, fig. 2B; sec. 4
  - id: c6_critical_state_independent_of_e0
    text: Dense and loose specimens end at the same residual friction angle (within 2 deg).
    kind: within
    a: {study: void_ratio, case: dense, quantity: phi_cr}
    b: {study: void_ratio, case: loose, quantity: phi_cr}
    tol: 2
    source: sec. 3.1, fig. 2; sec. 4
  - id: c6_loose_dilates_after_contracting
    text: After its strong contraction the loose specimen dilates slightly at large strain.
    kind: above
    a: {study: void_ratio, case: loose, quantity: psi_max}
    bound: 0
    source: sec. 3.1, fig. 2B
  - id: c6_coordination_falls_in_dense
    text: The coordination number drops during loading of the dense specimen.
    kind: falls_during_loading
    a: {study: void_ratio, case: dense, quantity: coordination}
    source: sec. 3.1, fig. 7; sec. 4
  - id: c6_coordination_rises_in_loose
    text: The coordination number grows during loading of the loose specimen.
    kind: rises_during_loading
    a: {study: void_ratio, case: loose, quantity: coordination}
    source: sec. 3.1, fig. 7; sec. 4
  - id: c6_more_contacts_in_dense
    text: The dense specimen carries more grain contacts than the loose one.
    kind: greater
    a: {study: void_ratio, case: dense, quantity: n_contacts_at_5pct}
    b: {study: void_ratio, case: loose, quantity: n_contacts_at_5pct}
    source: sec. 3.1, fig. 6; sec. 4
  - id: c6_density_field_more_variable_in_dense
    text: Past about 7 % strain the local void ratio scatters more in the dense specimen.
    kind: greater
    a: {study: void_ratio, case: dense, quantity: std_void_ratio_midsection_late}
    b: {study: void_ratio, case: loose, quantity: std_void_ratio_midsection_late}
    source: sec. 3.1, fig. 5C; sec. 4
  - id: c6_energy_higher_in_dense
    text: Loading the dense specimen takes about twice the work of the loose one (at least 1.5 times).
    kind: greater
    a: {study: void_ratio, case: dense, quantity: total_energy_end}
    b: {study: void_ratio, case: loose, quantity: total_energy_end}
    factor: 1.5
    source: sec. 3.1, fig. 9
  - id: c6_early_work_is_elastic
    text: At 1 % strain most of the input work is still stored elastically.
    kind: above
    a: {study: void_ratio, case: [dense, loose], quantity: ee_over_e_at_1pct}
    bound: 50
    source: sec. 3.1, fig. 9; sec. 4
  - id: c6_late_work_is_dissipated
    text: At the residual state nearly all input work has gone into plastic dissipation.
    kind: above
    a: {study: void_ratio, case: [dense, loose], quantity: dp_over_e_at_30pct}
    bound: 80
    source: sec. 3.1, fig. 9; sec. 4
  - id: c6_translational_kinetic_about_5x_rotational
    text: Translational kinetic energy is about five times the rotational one (3 to 7 times).
    kind: within
    a: {study: void_ratio, case: [dense, loose], quantity: ek_trans_over_rot}
    value: 5
    tol: 2
    source: sec. 3.1, fig. 12; sec. 4
  - id: c6_kinetic_energy_higher_in_dense
    text: Grains move faster in the dense specimen than in the loose one.
    kind: greater
    a: {study: void_ratio, case: dense, quantity: ek_trans_mean}
    b: {study: void_ratio, case: loose, quantity: ek_trans_mean}
    source: sec. 3.1, fig. 12; sec. 4
  # ------------------------------------------------------------ C6: numerics and stiffness
  - id: c6_stiffer_contacts_stiffer_specimen
    text: A larger contact modulus Ec gives a larger global Young's modulus.
    kind: monotone_increasing
    study: contact_modulus
    cases: [Ec_0p03GPa, Ec_0p3GPa, Ec_3GPa]
    quantity: youngs_modulus
    source: sec. 3.1, fig. 3B
  - id: c6_loading_speed_has_no_effect
    text: Loading at 1 or 100 mm/s changes the peak friction angle by no more than 1.5 deg from 10 mm/s.
    kind: within
    a: {study: loading_speed, case: v10mm_s, quantity: phi_max}
    b: {study: loading_speed, case: [v1mm_s, v100mm_s], quantity: phi_max}
    tol: 1.5
    source: sec. 3.1, fig. 4
  - id: c6_damping_dissipation_grows_with_alpha
    text: The energy removed by local damping grows with the damping parameter.
    kind: monotone_increasing
    study: damping
    cases: [a0p01, a0p04, a0p08, a0p20, a0p50]
    quantity: dn_over_e
    source: sec. 3.1, fig. 13
  - id: c6_damping_negligible_up_to_0p08
    text: With damping parameters up to 0.08 the damping removes less than a tenth of the input work.
    kind: below
    a: {study: damping, case: [a0p01, a0p04, a0p08], quantity: dn_over_e}
    bound: 10
    source: sec. 3.1, fig. 13
  # ------------------------------------------------------------ MIX: grain shape
  - id: mix_strength_rises_with_c2
    text: Peak friction angle grows from mixture A to B to C, the order of their convexity index c2.
    kind: monotone_increasing
    study: shape_mixture
    cases: [A, B, C]
    quantity: phi_max
    ordered_by: {study: table1, quantity: convexity_c2}
    source: sec. 3.2, fig. 15, Table I; sec. 4
  - id: mix_stiffness_rises_with_c2
    text: Young's modulus grows from mixture A to B to C.
    kind: monotone_increasing
    study: shape_mixture
    cases: [A, B, C]
    quantity: youngs_modulus
    ordered_by: {study: table1, quantity: convexity_c2}
    source: sec. 3.2, fig. 15A, Table I; sec. 4
  - id: mix_dilatancy_rises_with_c2
    text: Dilatancy angle grows from mixture A to B to C.
    kind: monotone_increasing
    study: shape_mixture
    cases: [A, B, C]
    quantity: psi_max
    ordered_by: {study: table1, quantity: convexity_c2}
    source: sec. 3.2, fig. 15B, Table I; sec. 4
  - id: mix_a_has_lowest_phi_cr
    text: Mixture A ends at a lower residual friction angle than mixtures B and C.
    kind: less
    a: {study: shape_mixture, case: A, quantity: phi_cr}
    b: {study: shape_mixture, case: [B, C], quantity: phi_cr}
    source: sec. 3.2, fig. 15
  - id: mix_c_has_most_kinetic_energy
    text: The least regular mixture C has the highest kinetic energy.
    kind: greater
    a: {study: shape_mixture, case: C, quantity: ek_mean}
    b: {study: shape_mixture, case: [A, B], quantity: ek_mean}
    source: sec. 3.2, fig. 17; sec. 4
  - id: mix_b_kinetic_below_c6
    text: Mixture B has less kinetic energy than the six-sphere clusters of the dense C6 run.
    kind: less
    a: {study: shape_mixture, case: B, quantity: ek_mean}
    b: {study: void_ratio, case: dense, quantity: ek_mean}
    source: sec. 3.2, figs 12A and 17B
  # ------------------------------------------------------------ SM: grading, size
  - id: sm_narrowest_range_highest_coordination
    text: The narrowest grading range has the highest coordination number.
    kind: greater
    a: {study: grain_range, case: narrow, quantity: coordination_mean}
    b: {study: grain_range, case: [base, wide], quantity: coordination_mean}
    source: sec. 3.3, fig. 20
  - id: sm_grading_range_small_effect
    text: Widening the grading range moves the peak friction angle by no more than the realisation scatter (2 deg).
    kind: within
    a: {study: grain_range, case: narrow, quantity: phi_max}
    b: {study: grain_range, case: wide, quantity: phi_max}
    tol: 2
    source: sec. 3.3, fig. 19
  - id: sm_density_variance_grows_with_range
    text: At large strain the local void ratio scatters more the wider the grading range.
    kind: monotone_increasing
    study: grain_range
    cases: [narrow, base, wide]
    quantity: std_void_ratio_midsection_late
    source: sec. 3.3, fig. 21; sec. 4
  - id: sm_larger_d50_higher_phi_max
    text: Coarser grains (larger d50/h) give a slightly higher peak friction angle.
    kind: monotone_increasing
    study: mean_grain_size
    cases: [d50_2p5mm, d50_5mm, d50_10mm]
    quantity: phi_max
    source: sec. 3.3, fig. 22; sec. 4
  - id: sm_larger_d50_higher_psi
    text: Coarser grains (larger d50/h) give a slightly higher dilatancy angle.
    kind: monotone_increasing
    study: mean_grain_size
    cases: [d50_2p5mm, d50_5mm, d50_10mm]
    quantity: psi_max
    source: sec. 3.3, fig. 22B; sec. 4
  - id: sm_small_cube_higher_phi_max
    text: The 5 cm cube reaches a higher peak friction angle than the 10 cm cube.
    kind: greater
    a: {study: specimen_size, case: cube_5cm, quantity: phi_max}
    b: {study: specimen_size, case: cube_10cm, quantity: phi_max}
    source: sec. 3.3, fig. 23A; sec. 4
  - id: sm_small_cube_higher_phi_cr
    text: The 5 cm cube also ends at a higher residual friction angle.
    kind: greater
    a: {study: specimen_size, case: cube_5cm, quantity: phi_cr}
    b: {study: specimen_size, case: cube_10cm, quantity: phi_cr}
    source: sec. 3.3, fig. 23A
  - id: sm_small_cube_larger_fluctuations
    text: The stress in the 5 cm cube fluctuates more.
    kind: greater
    a: {study: specimen_size, case: cube_5cm, quantity: phi_fluctuation}
    b: {study: specimen_size, case: cube_10cm, quantity: phi_fluctuation}
    source: sec. 3.3, fig. 23A
  - id: sm_specimen_size_same_volume_change
    text: Halving the cube leaves the dilatancy angle unchanged within 3 deg.
    kind: within
    a: {study: specimen_size, case: cube_5cm, quantity: psi_max}
    b: {study: specimen_size, case: cube_10cm, quantity: psi_max}
    tol: 3
    source: sec. 3.3, fig. 23B
  # ------------------------------------------------------------ SM: boundaries
  - id: sm_rough_platens_raise_phi_max
    text: Friction on the loading platens raises the peak friction angle.
    kind: greater
    a: {study: wall_roughness, case: rough, quantity: phi_max}
    b: {study: wall_roughness, case: smooth, quantity: phi_max}
    source: sec. 3.4, fig. 25; sec. 4
  - id: sm_rough_platens_raise_psi
    text: Friction on the loading platens raises the dilatancy angle.
    kind: greater
    a: {study: wall_roughness, case: rough, quantity: psi_max}
    b: {study: wall_roughness, case: smooth, quantity: psi_max}
    source: sec. 3.4; sec. 4
  - id: sm_membranes_lower_psi
    text: Flexible membranes give a smaller dilatancy angle than rigid lateral walls.
    kind: less
    a: {study: membranes, case: membranes, quantity: psi_max}
    b: {study: membranes, case: rigid, quantity: psi_max}
    source: sec. 3.4, fig. 26C
  - id: sm_membranes_same_phi_max
    text: Flexible membranes leave the peak friction angle within 1 deg of the rigid-wall value.
    kind: within
    a: {study: membranes, case: membranes, quantity: phi_max}
    b: {study: membranes, case: rigid, quantity: phi_max}
    tol: 1
    source: sec. 3.4, fig. 26B; sec. 4
  - id: sm_membranes_similar_modulus
    text: Flexible membranes leave Young's modulus within 15 MPa (about 20 %) of the rigid-wall value.
    kind: within
    a: {study: membranes, case: membranes, quantity: youngs_modulus}
    b: {study: membranes, case: rigid, quantity: youngs_modulus}
    tol: 15
    source: sec. 3.4, fig. 26A; sec. 4
  - id: sm_membranes_lower_coordination
    text: With flexible membranes the coordination number is lower than with rigid walls.
    kind: less
    a: {study: membranes, case: membranes, quantity: coordination_mean}
    b: {study: membranes, case: rigid, quantity: coordination_mean}
    source: sec. 3.4, fig. 27; sec. 4
  # ------------------------------------------------------------ across the grain models
  - id: sm_coordination_below_c6
    text: Spheres with contact moments have a lower coordination number than six-sphere clusters.
    kind: less
    a: {study: realisations, case: seed1, quantity: coordination_mean}
    b: {study: void_ratio, case: dense, quantity: coordination_mean}
    source: sec. 4
