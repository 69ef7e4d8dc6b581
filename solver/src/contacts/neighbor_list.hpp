// Contact detection: a cell grid builds a Verlet list of candidate pairs
// (gap < skin); the list is rebuilt only when some body (or wall) has moved
// far enough that a pair outside it could have come into contact.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "../bodies/sphere_store.hpp"
#include "../boundaries/wall_box.hpp"
#include "contact_store.hpp"

namespace triax {

class NeighborList {
 public:
  explicit NeighborList(double skin_m = 0) : skin_m_(skin_m) {}

  double skin() const { return skin_m_; }
  void set_skin(double skin_m) { skin_m_ = skin_m; }
  void set_parallel_minimum(std::size_t n) { parallel_minimum_ = n; }

  // Rebuild the candidate lists, carrying over the history of pairs that stay.
  void build(const SphereStore& spheres, const WallBox& walls, PairContacts& pairs, WallContacts& wall_contacts);

  // True when the largest displacement since the last build could have let
  // an unlisted pair touch: 2 d_max > skin (two spheres approaching) or
  // d_max + wall travel > skin (a sphere and a wall).
  bool needs_rebuild(double max_body_displacement, const WallBox& walls) const;

  // Largest |x - x_at_build| over the bodies (squared), for the trigger.
  double max_displacement(const SphereStore& spheres) const;

  std::size_t build_count() const { return builds_; }

  // Incidence of pairs on bodies, in increasing pair order: entry = 2 p + (body is b).
  std::vector<std::int32_t> body_pair_offset, body_pair_entry;
  // The inverse: where entry 2 p + (body is b) sits in body_pair_entry.
  std::vector<std::int32_t> pair_entry_slot;
  // Wall contacts of sphere i are [body_wall_offset[i], body_wall_offset[i+1]).
  std::vector<std::int32_t> body_wall_offset;

 private:
  double skin_m_;
  std::size_t parallel_minimum_ = 512;  // shorter loops run on one thread
  std::size_t builds_ = 0;
  std::vector<Vec3> reference_position_;
  std::array<double, kWallCount> reference_wall_position_{};
};

}  // namespace triax
