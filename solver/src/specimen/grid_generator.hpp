// Specimen generation as in the paper: grains of random size put on a regular
// cubic grid inside the six-wall box, no gravity.
#pragma once

#include <cstdint>

#include "../simulation.hpp"

namespace triax {

struct Grading {
  double d_min_m = 0.0025;  // linear (uniform in diameter) grading
  double d_max_m = 0.0075;
  double d50() const { return 0.5 * (d_min_m + d_max_m); }
};

struct GridSpecimen {
  std::size_t grain_count = 0;
  int cells_per_side = 0;
  double grid_spacing_m = 0;
};

// Draws diameters uniformly in [d_min, d_max] (GSL mt19937, `seed`) until
// their volume reaches `solid_volume_m3`, puts the grains on a cubic grid of
// spacing `grid_spacing_m` (cell centres, x fastest), and places the six walls
// on the faces of the grid box. Velocities start at zero.
GridSpecimen generate_grid_specimen(Simulation& sim, const Grading& grading, double solid_volume_m3,
                                    double grid_spacing_m, std::uint64_t seed);

}  // namespace triax
