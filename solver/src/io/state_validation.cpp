#include "state_validation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "../boundaries/wall_box.hpp"
#include "../core/core_types.hpp"
#include "../simulation/simulation.hpp"

namespace triax {

namespace {
std::string where(const Vec3& p) {
  std::ostringstream o;
  o.precision(4);
  o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return o.str();
}
}  // namespace

void check_state_geometry(const std::string& path, const SimulationState& st, double max_overlap_fraction,
                          bool with_overlaps) {
  const std::size_t n = st.radius.size();
  const auto grain = [&](std::size_t i) {
    return st.owner.empty() || st.owner[i] < 0
               ? "sphere " + std::to_string(i)
               : "sphere " + std::to_string(i) + " (cluster " + std::to_string(st.owner[i]) + ")";
  };
  static const char* kWallName[kWallCount] = {"x min", "x max", "y min", "y max", "z min", "z max"};
  for (std::size_t i = 0; i < n; ++i)
    for (int w = 0; w < kWallCount; ++w) {
      if (st.walls[w].control == WallControl::retired) continue;
      const int a = wall_axis(w);
      const double inside =
          wall_is_min(w) ? st.position[i][a] - st.walls[w].position_m : st.walls[w].position_m - st.position[i][a];
      if (inside < 0)
        throw SceneError(path + ": " + grain(i) + " at " + where(st.position[i]) +
                         " is outside the walls: its centre is " + std::to_string(-inside) + " m beyond the " +
                         kWallName[w] + " wall");
      if (with_overlaps && st.radius[i] - inside > max_overlap_fraction * st.radius[i])
        throw SceneError(path + ": " + grain(i) + " at " + where(st.position[i]) + " overlaps the " + kWallName[w] +
                         " wall by " + std::to_string(st.radius[i] - inside) +
                         " m, beyond numerics.max_overlap_fraction of its radius");
    }
  if (n < 2 || !with_overlaps) return;
  // Pairs on a cell grid of the largest diameter: each sphere against the
  // spheres of its own and the 26 cells around.
  const double cell = 2 * *std::max_element(st.radius.begin(), st.radius.end());
  Vec3 lo = st.position[0];
  for (const Vec3& p : st.position) lo = lo.cwiseMin(p);
  const auto index = [&](const Vec3& p, int k) { return static_cast<std::int64_t>(std::floor((p[k] - lo[k]) / cell)); };
  constexpr std::int64_t kSpan = 1 << 20;  // cells per axis in the key (positions are within 1000 m)
  const auto key = [&](std::int64_t x, std::int64_t y, std::int64_t z) { return (x * kSpan + y) * kSpan + z; };
  std::vector<std::pair<std::int64_t, std::size_t>> cells(n);
  for (std::size_t i = 0; i < n; ++i)
    cells[i] = {key(index(st.position[i], 0), index(st.position[i], 1), index(st.position[i], 2)), i};
  std::sort(cells.begin(), cells.end());
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t cx = index(st.position[i], 0), cy = index(st.position[i], 1), cz = index(st.position[i], 2);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const std::int64_t k = key(cx + dx, cy + dy, cz + dz);
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(k, std::size_t{0}));
          for (; it != cells.end() && it->first == k; ++it) {
            const std::size_t j = it->second;
            if (j <= i || (!st.owner.empty() && st.owner[i] >= 0 && st.owner[i] == st.owner[j])) continue;
            const double overlap = st.radius[i] + st.radius[j] - (st.position[i] - st.position[j]).norm();
            if (overlap > max_overlap_fraction * std::min(st.radius[i], st.radius[j]))
              throw SceneError(path + ": " + grain(i) + " and " + grain(j) + " overlap by " + std::to_string(overlap) +
                               " m, beyond numerics.max_overlap_fraction of the smaller radius (radii changed or "
                               "grains moved in the file?)");
          }
        }
  }
}

}  // namespace triax
