title: Specimen size (10 cm and 5 cm cubes)
base: SM
varies: specimen.side_m
figures: [fig23, fig24]
cases:
  cube_10cm: {}
  cube_5cm: {specimen: {side_m: 0.05}}
smoke: [cube_10cm, cube_5cm]
