seed: 5
material:
  friction_angle_deg: 18
specimen:
  side_m: 0.015
  grains: C6
