# Provisional `fast` scale until the run-time-versus-error study ([performance])
# picks its settings: the paper's grains and specimens, loading 5x faster.
description: paper specimens, loading at 5x the paper's speed (provisional)
cases: all
length_factor: 1.0
side_factor: 1.0
speed_factor: 5
target_strain: 0.30
scene:
  output: {interval_strain: 0.001}
