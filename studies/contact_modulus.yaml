title: Contact modulus Ec
base: C6
varies: material.contact_modulus_Pa
figures: [fig03]
cases:
  Ec_3GPa: {material: {contact_modulus_Pa: 3.0e9}}
  Ec_0p3GPa: {}
  # At Ec = 0.03 GPa and 200 kPa the smallest member spheres at a platen sink
  # by more than half their radius near the peak (overlap = F / (Ec r)), and
  # on the way to 30 % by more than their radius (a 5 cm run: one member at
  # the top platen at 13 % and 19 % strain with masses x 3990 and x 100, a
  # member pair at 27 % with x 1000: the same overlaps whatever the masses, so
  # physical, not an instability). The paper ran it; the instability guard is
  # widened for this case only.
  Ec_0p03GPa: {material: {contact_modulus_Pa: 3.0e7}, numerics: {max_overlap_fraction: 2.0}}
smoke: [Ec_0p03GPa, Ec_0p3GPa]
