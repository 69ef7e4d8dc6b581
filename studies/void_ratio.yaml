title: Initial void ratio (loose and dense six-sphere clusters)
base: C6
varies: specimen.void_ratio (reached through preparation.friction_angle_deg)
figures: [fig02, fig05, fig06, fig07, fig08, fig09, fig10, fig11, fig12]
cases:
  dense: {specimen: {void_ratio: 0.53}, preparation: {friction_angle_deg: 0}}
  loose: {specimen: {void_ratio: 0.79}, preparation: {friction_angle_deg: 60}}
smoke: [dense]
