title: Contact modulus Ec
base: C6
varies: material.contact_modulus_Pa
figures: [fig03]
cases:
  Ec_3GPa: {material: {contact_modulus_Pa: 3.0e9}}
  Ec_0p3GPa: {}
  # At Ec = 0.03 GPa and 200 kPa the smallest member spheres at a platen sink
  # by more than half their radius near the peak (overlap = F / (Ec r)): the
  # paper ran it; the instability guard is widened for this case only.
  Ec_0p03GPa: {material: {contact_modulus_Pa: 3.0e7}, numerics: {max_overlap_fraction: 1.0}}
smoke: [Ec_0p03GPa]
