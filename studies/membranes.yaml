title: Flexible membranes instead of rigid lateral walls
base: SM
varies: the lateral boundary
figures: [fig26, fig27, fig28]
requires: membranes
cases:
  rigid: {}
  membranes: {walls: {lateral: membranes}}
smoke: [membranes]
