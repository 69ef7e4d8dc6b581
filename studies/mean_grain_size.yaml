title: Mean grain size d50 (range d50/2 to 3 d50/2)
base: SM
varies: specimen.d_min_m, specimen.d_max_m
figures: [fig22, fig24]
cases:
  d50_2p5mm: {specimen: {d_min_m: 0.00125, d_max_m: 0.00375}}
  d50_5mm: {}
  d50_10mm: {specimen: {d_min_m: 0.005, d_max_m: 0.015}}
smoke: [d50_5mm, d50_10mm]
