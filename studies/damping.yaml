title: Local damping alpha
base: C6
# alpha during the loading only (loading.local_damping): the five cases load one
# prepared specimen, so they differ in nothing but the damping of the test.
varies: loading.local_damping
figures: [fig13]
cases:
  a0p01: {loading: {local_damping: 0.01}}
  a0p04: {loading: {local_damping: 0.04}}
  a0p08: {}
  a0p20: {loading: {local_damping: 0.20}}
  a0p50: {loading: {local_damping: 0.50}}
smoke: [a0p50, a0p08]
