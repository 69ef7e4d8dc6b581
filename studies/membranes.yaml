title: Flexible membranes instead of rigid lateral walls
base: SM
varies: the lateral boundary
figures: [fig26, fig27, fig28]
requires: membranes
cases:
  rigid: {}
  membranes: {walls: {lateral: membranes}}
# The rigid case is the SM base case (the smoke run is a copy of it); both
# cases share one prepared specimen (membranes.* does not shape it).
smoke: [rigid, membranes]
