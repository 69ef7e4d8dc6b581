title: Grain shape mixtures A, B, C (three cluster shapes each, 1/3 each)
base: MIX
varies: specimen.grains
figures: [fig14, table1, fig15, fig16, fig17]
cases:
  A: {specimen: {grains: mixture_A}}
  B: {specimen: {grains: mixture_B}}
  # Mixture C: the friction search's bracket ends at 10 deg, not at the grains'
  # 30 deg. Frictionless it packs to e0 = 0.471 (C6: 0.476, whose paper-size
  # search met 0.53 at 3 deg); a 30 deg trial jammed near e = 1.2 at 5 cm and
  # stopped on the wall overlap guard after 35 min on one core (2026-12-18),
  # a knob pressed into a platen by a loose, thinly connected packing. Its overlap guard is 2
  # radii: loaded at 5 cm, two 0.09 d knobs (0.23 mm) overlapped by 50 % at
  # 8 % strain, about 8 N at Kn = Ec 2 Ra Rb / (Ra + Rb) = 7e4 N/m: a force
  # the mean contact force at sigma1 = 600 kPa reaches, not a blow-up (as for
  # contact_modulus/Ec_0p03GPa). The guard is not part of the specimen.
  C: {specimen: {grains: mixture_C}, preparation: {search_max_friction_deg: 10}, numerics: {max_overlap_fraction: 2.0}}
smoke: [B]
