# The vocabulary of data-reference/: every name that paper_numbers.csv (column
# `quantity`) and claims.yaml (operand `quantity`) may use. This file is the one
# source; README.md mirrors it as a table, and tests/python/test_data_reference.py
# checks that the two agree line by line.
#
# kind: scalar = one number per run (or per study, where the definition says so);
#       series = a curve over the vertical strain eps1 of the loading stage.
# unit: the unit every CSV row and every claim bound/tol of that quantity uses.
# definition: how triaxdem.scorecard computes it.
# source: where that definition comes from: the paper's section or figure and,
#       where the paper is silent, the class and member of YADE (the code the
#       paper ran) that computes it, or "the project's" where both are silent.
# alternative: (where the sources leave a reading open) the other reading; the
#       scorecard computes it too and shows it beside the scored value.
#
# Conventions: strains are YADE's (TriaxialStressController of the paper's
# years): the vertical strain eps1 = ln(h0/h) from the start of the triaxial
# loading, compression positive, given in percent; the volumetric strain
# epsv = ln(V/V0), dilation positive (as the paper plots it); sigma1 is the
# vertical and sigma3 the lateral principal stress (force over the current
# wall area, as YADE's), compression positive.
# Definitions use no "|" (they become Markdown table cells).
quantities:
  # ------------------------------------------------------------ strength, dilatancy
  phi_max:
    kind: scalar
    unit: deg
    definition: >-
      Peak of the mobilised friction angle φ = arcsin((σ1 − σ3)/(σ1 + σ3)), σ3 the
      mean of the two lateral wall stresses, along the loading path, φ smoothed over
      0.5 % of ε1 before the maximum is taken (triaxdem.analysis.peak_friction).
    source: >-
      sec. 3.1 (φ from Mohr's equation with the principal stresses, σ2 = σc); the 0.5
      % smoothing is the project's (the paper and YADE are silent)
  eps1_at_peak:
    kind: scalar
    unit: '%'
    definition: Vertical strain ε1 = ln(h0/h) at which phi_max is reached.
    source: >-
      sec. 3.1 (peak strain); the strain measure: YADE
      TriaxialStressController::computeStressStrain (2010-09 to 2014-11, the paper's
      years): strain[i] = log(L0/L), volumetricStrain = the sum of the three, written
      by TriaxialStateRecorder
    alternative: ε1 as the engineering strain 1 − h/h0
  phi_cr:
    kind: scalar
    unit: deg
    definition: >-
      Residual (critical-state) friction angle: mean of φ over ε1 = 25–30 % (ε1 =
      ln(h0/h)).
    source: sec. 3.1 (critical state at ε1 = 25–30 %)
  psi_max:
    kind: scalar
    unit: deg
    definition: >-
      Maximum of the dilatancy angle ψ = arctan(dεv/dε1) with εv = ln(V/V0) (dilation
      positive) and ε1 = ln(h0/h), the slope a least-squares fit over a sliding 1 %
      window of ε1 (triaxdem.analysis.dilatancy_curve).
    source: >-
      sec. 3.1 (ψ = arctan(dεv/dε1)); the strain measure: YADE
      TriaxialStressController::computeStressStrain (2010-09 to 2014-11, the paper's
      years): strain[i] = log(L0/L), volumetricStrain = the sum of the three, written
      by TriaxialStateRecorder; the 1 % window is the project's (both are silent)
    alternative: engineering strains εv = V/V0 − 1, ε1 = 1 − h/h0
  contractancy_angle:
    kind: scalar
    unit: deg
    definition: >-
      Mean contractancy of the contractant phase: the secant ψc = arctan(εv,min/ε1 at
      εv,min) from the start of loading to the point of largest contraction (εv =
      ln(V/V0), ε1 = ln(h0/h)); negative; not measurable if the specimen never
      contracts.
    source: >-
      sec. 3.1 (ψ = arctan(dεv/dε1); loose ψ = −10° with ν = 0.25): the tangent's
      minimum lies in the elastic start, where dεv/dε1 = −(1 − 2ν) = −0.5 with the
      paper's ν, i.e. −26.6°, so the paper's −10° is the phase's mean slope, not that
      minimum
    alternative: the minimum of the tangent ψ(ε1) of psi_max, engineering strains
  eps1_dilation_onset:
    kind: scalar
    unit: '%'
    definition: >-
      Strain ε1 = ln(h0/h) at which the tangent ψ(ε1) of psi_max turns from negative
      to positive after the contractant phase, i.e. the end of contraction.
    source: sec. 3.1 and 3.2 (dilatancy at ε1 > 10 % for the loose specimen); strains as in psi_max
    alternative: engineering strains
  phi_fluctuation:
    kind: scalar
    unit: deg
    definition: >-
      Standard deviation of φ about its own moving average over 2 % strain, taken over
      ε1 = 10–30 %; the measure of stress fluctuations.
    source: >-
      sec. 3.3 (fluctuations of φ at the residual state); the 2 % moving average and
      the 10–30 % window are the project's (the paper and YADE are silent)
  phi_max_spread:
    kind: scalar
    unit: deg
    definition: >-
      Largest minus smallest phi_max over all cases of the study (a study-level
      number, filed under the study's first case).
    source: sec. 3.3, fig. 18 (φmax differs by up to 2° over five realisations)
  eps1_at_peak_spread:
    kind: scalar
    unit: '%'
    definition: >-
      (largest − smallest)/mean of eps1_at_peak over all cases of the study, in
      percent (a study-level number, filed under the study's first case).
    source: sec. 3.3, fig. 18 (the strain at φmax differs by 10 %)
  # ------------------------------------------------------------ stiffness
  youngs_modulus:
    kind: scalar
    unit: MPa
    definition: >-
      Global Young's modulus of a monotonic run: least-squares slope of σ1 − σ3
      against ε1 = ln(h0/h) over ε1 = 0–0.7 % of the loading branch
      (triaxdem.analysis.youngs_modulus_loading).
    source: sec. 3.1, fig. 3A (the inclination of the initial stress–strain curve in ε1 = 0–0.7 %)
    alternative: ε1 as the engineering strain
  youngs_modulus_loading:
    kind: scalar
    unit: MPa
    definition: >-
      The same initial slope, taken on the loading branch of the run that holds an
      unload–reload cycle (study unload_reload).
    source: sec. 3.1, fig. 3A (E = 67 MPa on loading)
    alternative: ε1 as the engineering strain
  youngs_modulus_unload_reload:
    kind: scalar
    unit: MPa
    definition: >-
      Mean slope of σ1 − σ3 against ε1 = ln(h0/h) on the unload–reload loop inside ε1
      = 0–0.7 % (least squares over the loop,
      triaxdem.analysis.youngs_modulus_unload_reload).
    source: sec. 3.1, fig. 3A (the mean inclination during unloading and reloading, E = 63 MPa)
    alternative: ε1 as the engineering strain
  poisson_ratio:
    kind: scalar
    unit: '1'
    definition: >-
      ν = −dε3/dε1 = (1 + dεv/dε1)/2 (εv = ln(V/V0), dilation positive; ε1 =
      ln(h0/h)), least-squares slope over ε1 = 0–0.7 %
      (triaxdem.analysis.poisson_ratio).
    source: >-
      sec. 3.1 (ν = 0.25, the global elastic parameters with E); the strain measure:
      YADE TriaxialStressController::computeStressStrain (2010-09 to 2014-11, the
      paper's years): strain[i] = log(L0/L), volumetricStrain = the sum of the three,
      written by TriaxialStateRecorder
    alternative: engineering strains
  wave_speed:
    kind: scalar
    unit: m/s
    definition: >-
      Mean speed of an elastic compression wave crossing the prepared specimen, as
      measured in the DEM run.
    source: sec. 3.1 (vf ≈ 200 m/s from DEM)
  youngs_modulus_wave:
    kind: scalar
    unit: MPa
    definition: >-
      E = v²·ρ·(1 + ν)(1 − 2ν)/(1 − ν) with v = wave_speed, ρ = 2600 kg/m³ (the grain
      density, as the paper takes it) and ν = poisson_ratio.
    source: sec. 3.1 (E from the wave velocity, its formula)
  # ------------------------------------------------------------ fabric
  coordination:
    kind: series
    unit: '1'
    definition: >-
      Coordination number Z = 2·(grain–grain contacts)/(number of grains) along ε1;
      wall contacts are not counted and a cluster counts as one grain.
    source: >-
      sec. 3.1, fig. 7 (the average number of contacts per particle); sec. 2 (clusters
      are grains)
  coordination_start:
    kind: scalar
    unit: '1'
    definition: Z at the start of loading (ε1 = 0, after preparation and the friction switch).
    source: sec. 3.1, fig. 7 (8.5 dense, 4.5 loose at the start)
  coordination_end:
    kind: scalar
    unit: '1'
    definition: Mean Z over ε1 = 25–30 %.
    source: sec. 3.1, fig. 7 (5 at the end for both)
  coordination_mean:
    kind: scalar
    unit: '1'
    definition: Mean Z over the whole loading stage.
    source: sec. 3.4, fig. 27 (membranes against rigid walls)
  n_contacts:
    kind: series
    unit: '1'
    definition: >-
      Number of grain–grain contacts along ε1 (wall contacts excluded; see the README
      notes on how clusters touching at several spheres are counted).
    source: sec. 3.1, fig. 6 (the contact number)
  n_contacts_at_5pct:
    kind: scalar
    unit: '1'
    definition: >-
      n_contacts at ε1 = 5 % (ε1 = ln(h0/h)); a count over the whole specimen,
      compared between runs of one scale only.
    source: sec. 3.1, fig. 6
  n_contacts_at_25pct:
    kind: scalar
    unit: '1'
    definition: >-
      n_contacts at ε1 = 25 % (ε1 = ln(h0/h)); a count over the whole specimen,
      compared between runs of one scale only.
    source: sec. 3.1, fig. 6
  contacts_per_grain_at_5pct:
    kind: scalar
    unit: '1'
    definition: >-
      n_contacts at ε1 = 5 % divided by the number of grains (clusters or spheres) of
      the run; the paper's value is its count over its grain count (see the row's
      source).
    source: >-
      sec. 3.1, fig. 6 (36,751 contacts dense, 24,219 loose) over sec. 2 (about 11,000
      clusters of 66,000 spheres in the dense specimen; the loose one of the same box
      and grading holds 11,000·(1 + 0.53)/(1 + 0.79) = 9,402)
  contacts_per_grain_at_25pct:
    kind: scalar
    unit: '1'
    definition: >-
      n_contacts at ε1 = 25 % divided by the number of grains of the run (as
      contacts_per_grain_at_5pct).
    source: >-
      sec. 3.1, fig. 6 (30,323 dense, 25,713 loose) over the grain counts of
      contacts_per_grain_at_5pct
  void_ratio_midsection_min:
    kind: scalar
    unit: '1'
    definition: >-
      Smallest cell value of the void-ratio map of the vertical mid-section at ε1 = 25
      % (cells 5·d50 × 5·d50 moved by d50 over a slab of thickness d50 through the
      specimen centre, leaving out every cell that comes within d_max of a wall (the
      layering next to a flat wall, as for the interior void ratio); the snapshot at
      the stated ε1 (snapshots are taken at the solver's engineering strain);
      triaxdem.analysis.void_ratio_map).
    source: >-
      sec. 3.1, fig. 5 (cells of 5 d50 × 5 d50 moved by d50, a mid-section of
      thickness d50); leaving the wall cells out is the project's (the paper's text is
      silent on the edges)
    alternative: every cell of the map, to the walls
  void_ratio_midsection_max:
    kind: scalar
    unit: '1'
    definition: Largest cell value of the same map at ε1 = 25 %.
    source: sec. 3.1, fig. 5, as void_ratio_midsection_min
    alternative: every cell of the map, to the walls
  std_void_ratio_midsection:
    kind: series
    unit: '1'
    definition: >-
      Standard deviation of the cell values of the mid-section void-ratio map (wall
      cells left out, as void_ratio_midsection_min) at each snapshot strain
      (triaxdem.analysis.void_ratio_map_stats).
    source: sec. 3.1, fig. 5C and sec. 3.3, fig. 21
    alternative: every cell of the map, to the walls
  std_void_ratio_midsection_late:
    kind: scalar
    unit: '1'
    definition: Mean of std_void_ratio_midsection over the snapshots with ε1 ≥ 15 %.
    source: sec. 3.3, fig. 21 (the std at large strain)
    alternative: every cell of the map, to the walls
  eps1_std_void_ratio_exceeds_others:
    kind: scalar
    unit: '%'
    definition: >-
      Strain beyond which std_void_ratio_midsection of this case stays above that of
      every other case of its study (linear interpolation between snapshots).
    source: sec. 3.1, fig. 5C (stronger in the dense specimen at ε1 > 7 %)
    alternative: every cell of the map, to the walls
  e0_loosest_reachable:
    kind: scalar
    unit: '1'
    definition: >-
      Largest initial void ratio that the preparation reaches reliably (target met
      without the pore space collapsing under σc).
    source: sec. 2 and 3.1 (the assembling procedure could not produce looser specimens)
  # ------------------------------------------------------------ energy
  total_energy_end:
    kind: scalar
    unit: J
    definition: >-
      Total energy E = Ee + Ek + Dp + Dn (equal to the boundary work W) at the end of
      loading, ε1 = 30 %.
    source: >-
      sec. 3.1, fig. 9 (energies of the loading stage); the energy terms as YADE's
      energy tracker splits them (O.energy: elastic, plastic dissipation, local
      damping)
  dn_over_e:
    kind: scalar
    unit: '%'
    definition: Numerical (local damping) dissipation Dn as a share of E at the end of loading.
    source: >-
      sec. 3.1, fig. 9 (energies of the loading stage); the energy terms as YADE's
      energy tracker splits them (O.energy: elastic, plastic dissipation, local
      damping)
  dp_over_e_at_5pct:
    kind: scalar
    unit: '%'
    definition: Plastic (sliding and rolling) dissipation Dp as a share of E at ε1 = 5 %.
    source: >-
      sec. 3.1, fig. 9 (energies of the loading stage); the energy terms as YADE's
      energy tracker splits them (O.energy: elastic, plastic dissipation, local
      damping)
  dp_over_e_at_30pct:
    kind: scalar
    unit: '%'
    definition: Dp as a share of E at ε1 = 30 %.
    source: >-
      sec. 3.1, fig. 9 (energies of the loading stage); the energy terms as YADE's
      energy tracker splits them (O.energy: elastic, plastic dissipation, local
      damping)
  ee_over_e_at_1pct:
    kind: scalar
    unit: '%'
    definition: Elastic energy Ee (normal + tangential + rolling parts) as a share of E at ε1 = 1 %.
    source: >-
      sec. 3.1, fig. 9 (energies of the loading stage); the energy terms as YADE's
      energy tracker splits them (O.energy: elastic, plastic dissipation, local
      damping)
  ee_over_e_at_30pct:
    kind: scalar
    unit: '%'
    definition: Ee as a share of E at ε1 = 30 %.
    source: >-
      sec. 3.1, fig. 9 (energies of the loading stage); the energy terms as YADE's
      energy tracker splits them (O.energy: elastic, plastic dissipation, local
      damping)
  ees_over_een:
    kind: scalar
    unit: '1'
    definition: Tangential over normal elastic energy, the ratio of their means over ε1 = 1–30 %.
    source: >-
      sec. 3.1, fig. 9 (energies of the loading stage); the energy terms as YADE's
      energy tracker splits them (O.energy: elastic, plastic dissipation, local
      damping)
  total_energy_dense_over_loose:
    kind: scalar
    unit: '1'
    definition: >-
      E of void_ratio/dense over E of void_ratio/loose, each averaged over ε1 = 5–30 %
      (filed under case dense).
    source: sec. 3.1, fig. 9 (the energies are higher by a factor 2 in the dense specimen)
  plastic_dissipation_dense_over_loose:
    kind: scalar
    unit: '1'
    definition: The same ratio for Dp.
    source: sec. 3.1, fig. 9 (the energies are higher by a factor 2 in the dense specimen)
  elastic_energy_dense_over_loose:
    kind: scalar
    unit: '1'
    definition: The same ratio for Ee.
    source: sec. 3.1, fig. 9 (the energies are higher by a factor 2 in the dense specimen)
  eps1_elastic_energy_peak:
    kind: scalar
    unit: '%'
    definition: >-
      Strain at which dEe/dε1 (Ee smoothed over 1 % strain) first falls to zero, i.e.
      the strain of the largest Ee.
    source: sec. 3.1, fig. 10 (dEe/dε1 approaches zero at ε1 = 5–6 %)
  eps1_dissipation_dominant:
    kind: scalar
    unit: '%'
    definition: >-
      Smallest strain beyond which d(Dp + Dn)/dε1 stays above 0.9·dW/dε1 (rates
      smoothed over 1 % strain): from there on the input work is dissipated.
    source: >-
      sec. 3.1, fig. 10 (beyond ε1 = 6 % dense, 1 % loose, δW ≅ δD); the 0.9 share is
      the project's
  ek_mean:
    kind: scalar
    unit: J
    definition: Mean kinetic energy (translational + rotational) over ε1 = 1–30 %.
    source: sec. 3.1 and 3.3 (kinetic energies, fig. 12 and 24); the 1–30 % window is the project's
  ek_trans_mean:
    kind: scalar
    unit: J
    definition: Mean translational kinetic energy over ε1 = 1–30 %.
    source: sec. 3.1 and 3.3 (kinetic energies, fig. 12 and 24); the 1–30 % window is the project's
  ek_trans_over_rot:
    kind: scalar
    unit: '1'
    definition: ek_trans_mean over the mean rotational kinetic energy over the same range.
    source: sec. 3.1 and 3.3 (kinetic energies, fig. 12 and 24); the 1–30 % window is the project's
  ek_c6_dense_over_ek:
    kind: scalar
    unit: '1'
    definition: ek_mean of void_ratio/dense divided by ek_mean of this case.
    source: sec. 3.1 and 3.3 (kinetic energies, fig. 12 and 24); the 1–30 % window is the project's
  # ------------------------------------------------------------ grain shape (Table I)
  aspect_index:
    kind: scalar
    unit: '1'
    definition: >-
      a = largest over smallest diameter of a grain (cluster); for a mixture, the mean
      over its three shapes.
    source: sec. 3.1 (the definitions of a, c1, c2) and Table I
  convexity_c1:
    kind: scalar
    unit: '1'
    definition: >-
      c1 = volume of the smallest sphere enclosing the grain over the grain volume
      (overlaps counted once); for a mixture, the mean over its shapes.
    source: sec. 3.1 (the definitions of a, c1, c2) and Table I
  convexity_c2:
    kind: scalar
    unit: '1'
    definition: >-
      c2 = volume of the convex hull of the grain over the grain volume; for a
      mixture, the mean over its shapes.
    source: sec. 3.1 (the definitions of a, c1, c2) and Table I
  # ------------------------------------------------------------ stated thresholds
  d50_over_h_size_effect_limit:
    kind: scalar
    unit: '1'
    definition: >-
      Ratio d50/h (h = specimen height) below which the paper finds size effects
      negligible; stated, not measured.
    source: sec. 3.3 (size effects vanish for d50/h < 0.01)
  # ------------------------------------------------------------ the real sand (Wu 1992)
  grain_d50:
    kind: scalar
    unit: mm
    definition: Mean grain diameter d50 of the tested sand.
    source: sec. 2 (the index properties of Karlsruhe sand, after Wu 1992)
  grain_d_min:
    kind: scalar
    unit: mm
    definition: Smallest grain diameter of the tested sand.
    source: sec. 2 (the index properties of Karlsruhe sand, after Wu 1992)
  grain_d_max:
    kind: scalar
    unit: mm
    definition: Largest grain diameter of the tested sand.
    source: sec. 2 (the index properties of Karlsruhe sand, after Wu 1992)
  uniformity_coefficient:
    kind: scalar
    unit: '1'
    definition: U = d60/d10 of the tested sand.
    source: sec. 2 (the index properties of Karlsruhe sand, after Wu 1992)
  dry_unit_weight_max:
    kind: scalar
    unit: kN/m3
    definition: Largest dry unit weight γd of the tested sand.
    source: sec. 2 (the index properties of Karlsruhe sand, after Wu 1992)
  dry_unit_weight_min:
    kind: scalar
    unit: kN/m3
    definition: Smallest dry unit weight γd of the tested sand.
    source: sec. 2 (the index properties of Karlsruhe sand, after Wu 1992)
  void_ratio_min:
    kind: scalar
    unit: '1'
    definition: Minimum void ratio e_min of the tested sand.
    source: sec. 2 (the index properties of Karlsruhe sand, after Wu 1992)
  void_ratio_max:
    kind: scalar
    unit: '1'
    definition: Maximum void ratio e_max of the tested sand.
    source: sec. 2 (the index properties of Karlsruhe sand, after Wu 1992)
