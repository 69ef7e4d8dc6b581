title: Roughness of the loading platens
base: SM
varies: walls.top_bottom_friction_deg
figures: [fig25]
cases:
  smooth: {}
  rough: {walls: {top_bottom_friction_deg: 18}}
smoke: [rough, smooth]
