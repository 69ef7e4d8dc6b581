// Specimen generation as in the paper: grains of random size put on a regular
// cubic grid inside the six-wall box, no gravity.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "../simulation/simulation.hpp"

namespace triax {

struct Grading {
  double d_min_m = 0.0025;  // linear (uniform in diameter) grading
  double d_max_m = 0.0075;
};

struct GridSpecimen {
  std::size_t grain_count = 0;
  int cells_per_side = 0;
  double grid_spacing_m = 0;
};

// The grain kinds of specimen.grains: empty for spheres, else the indexes
// (into ShapeLibrary::shapes()) of the cluster shapes mixed in equal parts.
std::vector<int> grain_kinds(const std::string& grains);

// Draws grain diameters uniformly in [d_min, d_max] (GSL mt19937, `seed`)
// until their solid volume reaches `solid_volume_m3`, puts the grains on a
// cubic grid of spacing `grid_spacing_m` (cell centres, x fastest), and
// places the six walls on the faces of the grid box. Velocities start at
// zero. For clusters d is the enclosing-sphere diameter, the volume is the
// union's, the shapes are dealt in equal parts (cyclically, then shuffled)
// and every cluster gets a uniformly random orientation.
GridSpecimen generate_grid_specimen(Simulation& sim, const Grading& grading, const std::vector<int>& cluster_shapes,
                                    double solid_volume_m3, double grid_spacing_m, std::uint64_t seed);

}  // namespace triax
