// How big a scene's specimen will be, known before anything is allocated:
// `triax check` and every run refuse a scene beyond the cap instead of dying
// of std::bad_alloc (or swapping) after the generation.
#pragma once

#include <cstddef>
#include <string>

#include "scene.hpp"

namespace triax {

// At most this many grains (the paper's largest specimens have about 1e4;
// 5e6 spheres take some 10 GB and weeks of run time).
inline constexpr double kMaxGrainCount = 5e6;
// Rough memory of one sphere, bytes: its state (about 20 vectors), its share
// of the candidate pairs (some 8 per sphere, ~150 bytes each with history,
// flags, incidence and load slots) and of the cell grid.
inline constexpr double kBytesPerSphere = 2000;

struct SizeEstimate {
  double grains = 0;   // solid volume side^3/(1+e0) over the mean grain volume
  double spheres = 0;  // grains x members per grain (clusters)
  double bytes = 0;    // spheres x kBytesPerSphere
};
SizeEstimate estimate_size(const TriaxialScene& scene);

// The box void ratio of the grains as generated, one per cell of the cubic
// grid (spacing^3 over the mean grain volume, less 1): the loosest state the
// preparation can start from (the walls only close in on it), so a target
// at or above it is out of reach before anything runs.
double grid_void_ratio(const TriaxialScene& scene);

// "" when the scene is within the cap; else what is wrong and which keys set
// the count (for SceneError on key specimen.side_m).
std::string size_problem(const TriaxialScene& scene);

}  // namespace triax
