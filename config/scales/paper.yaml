# The paper's grain counts and settings, unchanged.
description: the paper's specimens and loading speeds
cases: all
length_factor: 1.0
side_factor: 1.0
speed_factor: 1
target_strain: 0.30
scene: {}
