#include "grid_generator.hpp"

#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <vector>

namespace triax {

GridSpecimen generate_grid_specimen(Simulation& sim, const Grading& g, double solid_volume_m3, double spacing,
                                    std::uint64_t seed) {
  if (g.d_min_m <= 0 || g.d_max_m < g.d_min_m) throw SimulationError("grading: need 0 < d_min <= d_max");
  if (spacing < g.d_max_m) throw SimulationError("grid spacing is smaller than the largest grain");
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  std::vector<double> diameters;
  double volume = 0;
  while (volume < solid_volume_m3) {
    const double d = g.d_min_m + (g.d_max_m - g.d_min_m) * gsl_rng_uniform(rng.get());
    diameters.push_back(d);
    volume += kPi / 6.0 * d * d * d;
  }
  GridSpecimen out;
  out.grain_count = diameters.size();
  out.grid_spacing_m = spacing;
  out.cells_per_side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(diameters.size())) - 1e-9));
  const int n = out.cells_per_side;
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    const int ix = static_cast<int>(k % n), iy = static_cast<int>((k / n) % n), iz = static_cast<int>(k / (n * n));
    sim.spheres.add(Vec3((ix + 0.5) * spacing, (iy + 0.5) * spacing, (iz + 0.5) * spacing), 0.5 * diameters[k],
                    sim.material.density_kg_m3);
  }
  for (int w = 0; w < kWallCount; ++w) sim.walls.wall[w].position_m = wall_is_min(w) ? 0.0 : n * spacing;
  return out;
}

}  // namespace triax
