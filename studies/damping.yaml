title: Local damping alpha
base: C6
varies: numerics.local_damping
figures: [fig13]
cases:
  a0p01: {numerics: {local_damping: 0.01}}
  a0p04: {numerics: {local_damping: 0.04}}
  a0p08: {}
  a0p20: {numerics: {local_damping: 0.20}}
  a0p50: {numerics: {local_damping: 0.50}}
smoke: [a0p50]
