#include "scene_limits.hpp"

#include <cmath>
#include <cstdio>

#include "../bodies/cluster_shape.hpp"
#include "../preparation/grid_generator.hpp"

namespace triax {

namespace {
// Diameters uniform in [d_min, d_max]: E[d^3] = (d_max^4 - d_min^4) / (4 (d_max - d_min)).
double mean_cubed_diameter(const TriaxialScene& s) {
  const double a = s.d_min_m, b = s.d_max_m;
  return b > a ? (b * b * b * b - a * a * a * a) / (4 * (b - a)) : a * a * a;
}
}  // namespace

SizeEstimate estimate_size(const TriaxialScene& s) {
  const double mean_d3 = mean_cubed_diameter(s);
  // Volume of a grain of unit diameter: a sphere, or the mean union volume of
  // the cluster shapes dealt in equal parts (their enclosing diameter is d).
  double unit_volume = kPi / 6.0, members = 1;
  if (s.grains != "spheres") {
    const std::vector<int> kinds = grain_kinds(s.grains);
    unit_volume = members = 0;
    for (int k : kinds) {
      const ClusterShape& shape = ShapeLibrary::instance().shapes()[static_cast<std::size_t>(k)];
      unit_volume += shape.mass().volume / static_cast<double>(kinds.size());
      members += static_cast<double>(shape.members.size()) / static_cast<double>(kinds.size());
    }
  }
  SizeEstimate e;
  e.grains = s.side_m * s.side_m * s.side_m / (1 + s.void_ratio) / (unit_volume * mean_d3);
  e.spheres = e.grains * members;
  e.bytes = e.spheres * kBytesPerSphere;
  return e;
}

double grid_void_ratio(const TriaxialScene& s) {
  const double spacing = s.grid_spacing_m > 0 ? s.grid_spacing_m : s.d_min_m + s.d_max_m;
  const SizeEstimate e = estimate_size(s);  // grains = solid volume / mean grain volume
  const double mean_grain_volume = s.side_m * s.side_m * s.side_m / (1 + s.void_ratio) / e.grains;
  return spacing * spacing * spacing / mean_grain_volume - 1;
}

std::string size_problem(const TriaxialScene& s) {
  const SizeEstimate e = estimate_size(s);
  if (e.grains <= kMaxGrainCount) return "";
  char b[512];
  std::snprintf(b, sizeof b,
                "about %.3g grains (%.3g GB of memory) from specimen.side_m = %g, specimen.d_min_m = %g, "
                "specimen.d_max_m = %g and specimen.void_ratio = %g; at most %.0e grains are allowed: use a smaller "
                "side or larger grains",
                e.grains, e.bytes / 1e9, s.side_m, s.d_min_m, s.d_max_m, s.void_ratio, kMaxGrainCount);
  return b;
}

}  // namespace triax
