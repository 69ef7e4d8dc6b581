# The vocabulary of data-reference/: every name that paper_numbers.csv (column
# `quantity`) and claims.yaml (operand `quantity`) may use. This file is the one
# source; README.md mirrors it as a table, and tests/python/test_data_reference.py
# checks that the two agree line by line.
#
# kind: scalar = one number per run (or per study, where the definition says so);
#       series = a curve over the vertical strain eps1 of the loading stage.
# unit: the unit every CSV row and every claim bound/tol of that quantity uses.
#
# Conventions: eps1 is the vertical strain measured from the start of the
# triaxial loading, compression positive, given in percent; epsv is the
# volumetric strain, dilation positive (as the paper plots it); sigma1 is the
# vertical and sigma3 the lateral principal stress, compression positive.
# Definitions use no "|" (they become Markdown table cells).
quantities:
  # ------------------------------------------------------------ strength, dilatancy
  phi_max:
    kind: scalar
    unit: deg
    definition: >-
      Peak of the mobilised friction angle φ = arcsin((σ1 − σ3)/(σ1 + σ3)) along the
      loading path; the project smooths φ over 0.5 % strain before taking the maximum
      (triaxdem.analysis.peak_friction).
  eps1_at_peak:
    kind: scalar
    unit: "%"
    definition: Vertical strain ε1 at which phi_max is reached.
  phi_cr:
    kind: scalar
    unit: deg
    definition: >-
      Residual (critical-state) friction angle: mean of φ over ε1 = 25–30 %.
  psi_max:
    kind: scalar
    unit: deg
    definition: >-
      Maximum of the dilatancy angle ψ = arctan(dεv/dε1), εv dilation positive, the
      slope being a least-squares fit over a sliding 1 % strain window
      (triaxdem.analysis.dilatancy_angle).
  contractancy_angle:
    kind: scalar
    unit: deg
    definition: >-
      Minimum of the same ψ(ε1) curve; negative while the specimen contracts
      (triaxdem.analysis.contractancy_angle).
  eps1_dilation_onset:
    kind: scalar
    unit: "%"
    definition: >-
      Strain at which ψ(ε1) turns from negative to positive after the contractant
      phase, i.e. the end of contraction.
  phi_fluctuation:
    kind: scalar
    unit: deg
    definition: >-
      Standard deviation of φ about its own moving average over 2 % strain, taken over
      ε1 = 10–30 %; the measure of stress fluctuations.
  phi_max_spread:
    kind: scalar
    unit: deg
    definition: >-
      Largest minus smallest phi_max over all cases of the study (a study-level
      number, filed under the study's first case).
  eps1_at_peak_spread:
    kind: scalar
    unit: "%"
    definition: >-
      (largest − smallest)/mean of eps1_at_peak over all cases of the study, in
      percent (a study-level number, filed under the study's first case).
  # ------------------------------------------------------------ stiffness
  youngs_modulus:
    kind: scalar
    unit: MPa
    definition: >-
      Global Young's modulus of a monotonic run: least-squares slope of σ1 − σ3 against
      ε1 over ε1 = 0–0.7 % of the loading branch (triaxdem.analysis.youngs_modulus_loading).
  youngs_modulus_loading:
    kind: scalar
    unit: MPa
    definition: >-
      The same initial slope, taken on the loading branch of the run that holds an
      unload–reload cycle (study unload_reload).
  youngs_modulus_unload_reload:
    kind: scalar
    unit: MPa
    definition: >-
      Mean slope of σ1 − σ3 against ε1 on the unload–reload loop inside ε1 = 0–0.7 %
      (least squares over the loop, triaxdem.analysis.youngs_modulus_unload_reload).
  poisson_ratio:
    kind: scalar
    unit: "1"
    definition: >-
      ν = −dε3/dε1 = (1 + dεv/dε1)/2 (εv dilation positive), least-squares slope over
      ε1 = 0–0.7 % (triaxdem.analysis.poisson_ratio).
  wave_speed:
    kind: scalar
    unit: m/s
    definition: >-
      Mean speed of an elastic compression wave crossing the prepared specimen, as
      measured in the DEM run.
  youngs_modulus_wave:
    kind: scalar
    unit: MPa
    definition: >-
      E = v²·ρ·(1 + ν)(1 − 2ν)/(1 − ν) with v = wave_speed, ρ = 2600 kg/m³ (the grain
      density, as the paper takes it) and ν = poisson_ratio.
  # ------------------------------------------------------------ fabric
  coordination:
    kind: series
    unit: "1"
    definition: >-
      Coordination number Z = 2·(grain–grain contacts)/(number of grains) along ε1;
      wall contacts are not counted and a cluster counts as one grain.
  coordination_start:
    kind: scalar
    unit: "1"
    definition: >-
      Z at the start of loading (ε1 = 0, after preparation and the friction switch).
  coordination_end:
    kind: scalar
    unit: "1"
    definition: Mean Z over ε1 = 25–30 %.
  coordination_mean:
    kind: scalar
    unit: "1"
    definition: Mean Z over the whole loading stage.
  n_contacts:
    kind: series
    unit: "1"
    definition: >-
      Number of grain–grain contacts along ε1 (wall contacts excluded; see the README
      notes on how clusters touching at several spheres are counted).
  n_contacts_at_5pct:
    kind: scalar
    unit: "1"
    definition: n_contacts at ε1 = 5 %.
  n_contacts_at_25pct:
    kind: scalar
    unit: "1"
    definition: n_contacts at ε1 = 25 %.
  void_ratio_midsection_min:
    kind: scalar
    unit: "1"
    definition: >-
      Smallest cell value of the void-ratio map of the vertical mid-section at
      ε1 = 25 % (slab thickness d50, cells 5·d50 × 5·d50 moved by d50;
      triaxdem.analysis.void_ratio_map).
  void_ratio_midsection_max:
    kind: scalar
    unit: "1"
    definition: Largest cell value of the same map at ε1 = 25 %.
  std_void_ratio_midsection:
    kind: series
    unit: "1"
    definition: >-
      Standard deviation of the cell values of the mid-section void-ratio map at each
      snapshot strain (triaxdem.analysis.void_ratio_map_stats).
  std_void_ratio_midsection_late:
    kind: scalar
    unit: "1"
    definition: Mean of std_void_ratio_midsection over the snapshots with ε1 ≥ 15 %.
  eps1_std_void_ratio_exceeds_others:
    kind: scalar
    unit: "%"
    definition: >-
      Strain beyond which std_void_ratio_midsection of this case stays above that of
      every other case of its study (linear interpolation between snapshots).
  e0_loosest_reachable:
    kind: scalar
    unit: "1"
    definition: >-
      Largest initial void ratio that the preparation reaches reliably (target met
      without the pore space collapsing under σc).
  # ------------------------------------------------------------ energy
  total_energy_end:
    kind: scalar
    unit: J
    definition: >-
      Total energy E = Ee + Ek + Dp + Dn (equal to the boundary work W) at the end of
      loading, ε1 = 30 %.
  dn_over_e:
    kind: scalar
    unit: "%"
    definition: >-
      Numerical (local damping) dissipation Dn as a share of E at the end of loading.
  dp_over_e_at_5pct:
    kind: scalar
    unit: "%"
    definition: Plastic (sliding and rolling) dissipation Dp as a share of E at ε1 = 5 %.
  dp_over_e_at_30pct:
    kind: scalar
    unit: "%"
    definition: Dp as a share of E at ε1 = 30 %.
  ee_over_e_at_1pct:
    kind: scalar
    unit: "%"
    definition: >-
      Elastic energy Ee (normal + tangential + rolling parts) as a share of E at
      ε1 = 1 %.
  ee_over_e_at_30pct:
    kind: scalar
    unit: "%"
    definition: Ee as a share of E at ε1 = 30 %.
  ees_over_een:
    kind: scalar
    unit: "1"
    definition: >-
      Tangential over normal elastic energy, the ratio of their means over
      ε1 = 1–30 %.
  total_energy_dense_over_loose:
    kind: scalar
    unit: "1"
    definition: >-
      E of void_ratio/dense over E of void_ratio/loose, each averaged over
      ε1 = 5–30 % (filed under case dense).
  plastic_dissipation_dense_over_loose:
    kind: scalar
    unit: "1"
    definition: The same ratio for Dp.
  elastic_energy_dense_over_loose:
    kind: scalar
    unit: "1"
    definition: The same ratio for Ee.
  eps1_elastic_energy_peak:
    kind: scalar
    unit: "%"
    definition: >-
      Strain at which dEe/dε1 (Ee smoothed over 1 % strain) first falls to zero, i.e.
      the strain of the largest Ee.
  eps1_dissipation_dominant:
    kind: scalar
    unit: "%"
    definition: >-
      Smallest strain beyond which d(Dp + Dn)/dε1 stays above 0.9·dW/dε1 (rates
      smoothed over 1 % strain): from there on the input work is dissipated.
  ek_mean:
    kind: scalar
    unit: J
    definition: >-
      Mean kinetic energy (translational + rotational) over ε1 = 1–30 %.
  ek_trans_mean:
    kind: scalar
    unit: J
    definition: Mean translational kinetic energy over ε1 = 1–30 %.
  ek_trans_over_rot:
    kind: scalar
    unit: "1"
    definition: >-
      ek_trans_mean over the mean rotational kinetic energy over the same range.
  ek_c6_dense_over_ek:
    kind: scalar
    unit: "1"
    definition: ek_mean of void_ratio/dense divided by ek_mean of this case.
  # ------------------------------------------------------------ grain shape (Table I)
  aspect_index:
    kind: scalar
    unit: "1"
    definition: >-
      a = largest over smallest diameter of a grain (cluster); for a mixture, the mean
      over its three shapes.
  convexity_c1:
    kind: scalar
    unit: "1"
    definition: >-
      c1 = volume of the smallest sphere enclosing the grain over the grain volume
      (overlaps counted once); for a mixture, the mean over its shapes.
  convexity_c2:
    kind: scalar
    unit: "1"
    definition: >-
      c2 = volume of the convex hull of the grain over the grain volume; for a mixture,
      the mean over its shapes.
  # ------------------------------------------------------------ stated thresholds
  d50_over_h_size_effect_limit:
    kind: scalar
    unit: "1"
    definition: >-
      Ratio d50/h (h = specimen height) below which the paper finds size effects
      negligible; stated, not measured.
  # ------------------------------------------------------------ the real sand (Wu 1992)
  grain_d50:
    kind: scalar
    unit: mm
    definition: Mean grain diameter d50 of the tested sand.
  grain_d_min:
    kind: scalar
    unit: mm
    definition: Smallest grain diameter of the tested sand.
  grain_d_max:
    kind: scalar
    unit: mm
    definition: Largest grain diameter of the tested sand.
  uniformity_coefficient:
    kind: scalar
    unit: "1"
    definition: U = d60/d10 of the tested sand.
  dry_unit_weight_max:
    kind: scalar
    unit: kN/m3
    definition: Largest dry unit weight γd of the tested sand.
  dry_unit_weight_min:
    kind: scalar
    unit: kN/m3
    definition: Smallest dry unit weight γd of the tested sand.
  void_ratio_min:
    kind: scalar
    unit: "1"
    definition: Minimum void ratio e_min of the tested sand.
  void_ratio_max:
    kind: scalar
    unit: "1"
    definition: Maximum void ratio e_max of the tested sand.
