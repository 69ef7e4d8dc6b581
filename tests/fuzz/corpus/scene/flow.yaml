material: {friction_angle_deg: 30, density_kg_m3: 2600}
output:
  snapshot_strains: [0, 0.1]
