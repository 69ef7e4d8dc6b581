title: Run time against error (the numerics, not a study of the paper)
base: SM
paper: false          # not part of `all`; its own target `convergence`, always at scale `exact`
varies: loading.time_step_safety_factor, loading.speed_m_s, loading.density_scaling
figures: []           # its product is results/exact/figures/convergence_pareto.{png,pdf,csv}
# One prepared specimen for every case: a 5 cm cube of the SM grains (about
# 1,000 spheres), prepared once with a fixed friction (no search); the cases
# change only the loading stage, so the specimen rule shares it.
common:
  specimen: {side_m: 0.05}
  preparation: {friction_search: false, friction_angle_deg: 0.3}
  output: {snapshot_strains: [0, 0.30], interval_strain: 0.0005}
# The tightest setting is the reference every other case is compared with.
reference: s0p1_v10
cases:
  s0p1_v10: {loading: {time_step_safety_factor: 0.1}}
  s0p2_v10: {loading: {time_step_safety_factor: 0.2}}
  s0p3_v10: {loading: {time_step_safety_factor: 0.3}}
  s0p5_v10: {loading: {time_step_safety_factor: 0.5}}
  s0p8_v10: {loading: {time_step_safety_factor: 0.8}}
  s0p3_v30: {loading: {time_step_safety_factor: 0.3, speed_m_s: 0.03}}
  s0p3_v100: {loading: {time_step_safety_factor: 0.3, speed_m_s: 0.1}}
  s0p3_v300: {loading: {time_step_safety_factor: 0.3, speed_m_s: 0.3}}
  s0p3_v1000: {loading: {time_step_safety_factor: 0.3, speed_m_s: 1.0}}
  s0p3_v10_m10: {loading: {time_step_safety_factor: 0.3, density_scaling: 10}}
  s0p3_v10_m100: {loading: {time_step_safety_factor: 0.3, density_scaling: 100}}
  s0p3_v10_m1000: {loading: {time_step_safety_factor: 0.3, density_scaling: 1000}}
  s0p3_v100_m100: {loading: {time_step_safety_factor: 0.3, speed_m_s: 0.1, density_scaling: 100}}
smoke: []
