title: Grain size range at d50 = 5 mm
base: SM
varies: specimen.d_min_m, specimen.d_max_m
figures: [fig19, fig20, fig21, fig24]
cases:
  narrow: {specimen: {d_min_m: 0.00375, d_max_m: 0.00625}}
  base: {}
  wide: {specimen: {d_min_m: 0.0015, d_max_m: 0.0085}}
smoke: [narrow, base, wide]
