#include "grid_generator.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <vector>

namespace triax {

std::vector<int> grain_kinds(const std::string& grains) {
  if (grains == "spheres") return {};  // no library needed
  const ShapeLibrary& lib = ShapeLibrary::instance();
  auto index_of = [&](const std::string& name) {
    const ClusterShape& shape = lib.shape(name);
    for (std::size_t k = 0; k < lib.shapes().size(); ++k)
      if (&lib.shapes()[k] == &shape) return static_cast<int>(k);
    throw SceneError("cluster shape '" + name + "' is not in the library");
  };
  if (grains == "C6") return {index_of("C6")};
  if (grains.rfind("shape_", 0) == 0) return {index_of(grains.substr(6))};
  if (grains.rfind("mixture_", 0) == 0) {
    std::vector<int> kinds;
    for (const std::string& name : lib.mixture(grains.substr(8)).shapes) kinds.push_back(index_of(name));
    return kinds;
  }
  throw SceneError("specimen.grains: unknown grain model '" + grains + "'");
}

GridSpecimen generate_grid_specimen(Simulation& sim, const Grading& g, const std::vector<int>& shapes,
                                    double solid_volume_m3, double spacing, std::uint64_t seed) {
  if (g.d_min_m <= 0 || g.d_max_m < g.d_min_m) throw SimulationError("grading: need 0 < d_min <= d_max");
  if (spacing < g.d_max_m) throw SimulationError("grid spacing is smaller than the largest grain");
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  std::vector<double> diameters;
  std::vector<int> kind;
  double volume = 0;
  while (volume < solid_volume_m3) {
    const double d = g.d_min_m + (g.d_max_m - g.d_min_m) * gsl_rng_uniform(rng.get());
    const int k = shapes.empty() ? -1 : shapes[diameters.size() % shapes.size()];
    diameters.push_back(d);
    kind.push_back(k);
    volume +=
        (k < 0 ? kPi / 6.0 : ShapeLibrary::instance().shapes()[static_cast<std::size_t>(k)].mass().volume) * d * d * d;
  }
  // Equal parts, in random order (the sizes stay independent of the shapes).
  if (shapes.size() > 1) gsl_ran_shuffle(rng.get(), kind.data(), kind.size(), sizeof(int));
  GridSpecimen out;
  out.grain_count = diameters.size();
  out.grid_spacing_m = spacing;
  out.cells_per_side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(diameters.size())) - 1e-9));
  const int n = out.cells_per_side;
  auto cell_centre = [&](std::size_t k) {
    const int ix = static_cast<int>(k % n), iy = static_cast<int>((k / n) % n), iz = static_cast<int>(k / (n * n));
    return Vec3((ix + 0.5) * spacing, (iy + 0.5) * spacing, (iz + 0.5) * spacing);
  };
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    if (kind[k] >= 0) continue;
    sim.spheres.add(cell_centre(k), 0.5 * diameters[k], sim.material.density_kg_m3);
  }
  // The cluster's enclosing sphere goes on the cell centre (so that no two
  // grains overlap on the grid): its offset from the centre of mass in the
  // principal frame, per shape at unit diameter.
  std::vector<Vec3> enclosing_offset(shapes.empty() ? 0 : ShapeLibrary::instance().shapes().size(), Vec3::Zero());
  for (int k : shapes) {
    const ClusterShape& shape = ShapeLibrary::instance().shapes()[static_cast<std::size_t>(k)];
    enclosing_offset[k] = shape.mass().principal_axes.transpose() *
                          (enclosing_sphere(shape.members).centre - shape.mass().centre_of_mass);
  }
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    if (kind[k] < 0) continue;
    // Uniform random orientation: a normalised 4D Gaussian.
    Quat q(gsl_ran_ugaussian(rng.get()), gsl_ran_ugaussian(rng.get()), gsl_ran_ugaussian(rng.get()),
           gsl_ran_ugaussian(rng.get()));
    q.normalize();
    sim.add_cluster(kind[k], diameters[k], cell_centre(k) - q * (diameters[k] * enclosing_offset[kind[k]]), q);
  }
  for (int w = 0; w < kWallCount; ++w) sim.walls.wall[w].position_m = wall_is_min(w) ? 0.0 : n * spacing;
  return out;
}

}  // namespace triax
