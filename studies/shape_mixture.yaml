title: Grain shape mixtures A, B, C (three cluster shapes each, 1/3 each)
base: MIX
varies: specimen.grains
figures: [fig14, table1, fig15, fig16, fig17]
cases:
  A: {specimen: {grains: mixture_A}}
  B: {specimen: {grains: mixture_B}}
  C: {specimen: {grains: mixture_C}}
smoke: [B]
