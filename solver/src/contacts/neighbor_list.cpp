#include "neighbor_list.hpp"

#include <algorithm>
#include <cmath>

#include "merge_history.hpp"

namespace triax {

double NeighborList::max_displacement(const SphereStore& s) const {
  if (reference_position_.size() != s.size()) return 1e300;
  double d2 = 0;
  const std::size_t n = s.size();
#pragma omp parallel for reduction(max : d2) schedule(static) if (n >= parallel_minimum_)
  for (std::size_t i = 0; i < n; ++i) d2 = std::max(d2, (s.position[i] - reference_position_[i]).squaredNorm());
  return std::sqrt(d2);
}

bool NeighborList::needs_rebuild(double d_max) const { return builds_ == 0 || 2.0 * d_max > skin_m_; }

void NeighborList::build(const SphereStore& s, PairContacts& pairs) {
  const std::size_t n = s.size();
  ++builds_;
  reference_position_ = s.position;

  // --- cell grid over the bounding box of the spheres
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < n; ++i) {
    lo = lo.cwiseMin(s.position[i]);
    hi = hi.cwiseMax(s.position[i]);
  }
  const double r_max = s.max_radius();
  double cell = 2.0 * r_max + skin_m_;
  std::array<int, 3> dims{1, 1, 1};
  if (n > 0) {
    for (int k = 0; k < 3; ++k) {
      // Cap the grid size (a blown-up scene must not allocate without bound).
      const double extent = hi[k] - lo[k];
      cell = std::max(cell, extent / 200.0);
    }
    for (int k = 0; k < 3; ++k) dims[k] = std::max(1, static_cast<int>((hi[k] - lo[k]) / cell) + 1);
  }
  const std::size_t n_cells = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<std::int32_t> cell_of(n), cell_start(n_cells + 1, 0), cell_members(n);
  auto cell_coord = [&](const Vec3& x, int k) {
    return std::min(dims[k] - 1, std::max(0, static_cast<int>((x[k] - lo[k]) / cell)));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = s.position[i];
    cell_of[i] = (cell_coord(x, 2) * dims[1] + cell_coord(x, 1)) * dims[0] + cell_coord(x, 0);
    ++cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start[c + 1] += cell_start[c];
  {
    std::vector<std::int32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_members[fill[cell_of[i]]++] = static_cast<std::int32_t>(i);
  }

  // --- candidate partners j > i of each sphere, counted then filled
  auto for_each_candidate = [&](std::size_t i, auto&& visit) {
    const Vec3& xi = s.position[i];
    const int cx = cell_coord(xi, 0), cy = cell_coord(xi, 1), cz = cell_coord(xi, 2);
    for (int z = std::max(0, cz - 1); z <= std::min(dims[2] - 1, cz + 1); ++z)
      for (int y = std::max(0, cy - 1); y <= std::min(dims[1] - 1, cy + 1); ++y)
        for (int x = std::max(0, cx - 1); x <= std::min(dims[0] - 1, cx + 1); ++x) {
          const int c = (z * dims[1] + y) * dims[0] + x;
          for (int m = cell_start[c]; m < cell_start[c + 1]; ++m) {
            const std::int32_t j = cell_members[m];
            if (static_cast<std::size_t>(j) <= i) continue;
            if (s.owner[i] >= 0 && s.owner[i] == s.owner[j]) continue;  // members of one cluster never touch
            const double reach = s.radius[i] + s.radius[j] + skin_m_;
            if ((s.position[j] - xi).squaredNorm() < reach * reach) visit(j);
          }
        }
  };
  std::vector<std::int64_t> start(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 256) if (n >= parallel_minimum_)
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t count = 0;
    for_each_candidate(i, [&](std::int32_t) { ++count; });
    start[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];

  PairContacts fresh;
  fresh.resize(static_cast<std::size_t>(start[n]));
#pragma omp parallel for schedule(dynamic, 256) if (n >= parallel_minimum_)
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t p = start[i];
    for_each_candidate(i, [&](std::int32_t j) {
      fresh.a[p] = static_cast<BodyId>(i);
      fresh.b[p++] = j;
    });
    std::sort(fresh.b.begin() + start[i], fresh.b.begin() + start[i + 1]);
  }
  const auto key = [](const PairContacts& c, std::size_t p) {
    return (static_cast<std::uint64_t>(c.a[p]) << 32) | static_cast<std::uint32_t>(c.b[p]);
  };
  merge_history(
      pairs.size(), fresh.size(), [&](std::size_t i) { return key(pairs, i); },
      [&](std::size_t p) { return key(fresh, p); },
      [&](std::size_t i, std::size_t p) {
        fresh.history[p] = pairs.history[i];
        fresh.active[p] = pairs.active[i];
      });
  pairs = std::move(fresh);

  // --- incidence of pairs on bodies (increasing pair index per body)
  body_pair_offset.assign(n + 1, 0);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    ++body_pair_offset[pairs.a[p] + 1];
    ++body_pair_offset[pairs.b[p] + 1];
  }
  for (std::size_t i = 0; i < n; ++i) body_pair_offset[i + 1] += body_pair_offset[i];
  body_pair_entry.resize(static_cast<std::size_t>(body_pair_offset[n]));
  std::vector<std::int32_t> fill(body_pair_offset.begin(), body_pair_offset.end() - 1);
  pair_entry_slot.resize(2 * pairs.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    pair_entry_slot[2 * p] = fill[pairs.a[p]];
    body_pair_entry[fill[pairs.a[p]]++] = static_cast<std::int32_t>(2 * p);
    pair_entry_slot[2 * p + 1] = fill[pairs.b[p]];
    body_pair_entry[fill[pairs.b[p]]++] = static_cast<std::int32_t>(2 * p + 1);
  }
}

}  // namespace triax
