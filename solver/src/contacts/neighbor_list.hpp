// Contact detection: a cell grid builds a Verlet list of candidate pairs
// (gap < skin); the list is rebuilt only when some body has moved far enough
// that a pair outside it could have come into contact (the boundaries keep
// their own candidates and triggers: boundaries/boundary.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "../bodies/sphere_store.hpp"
#include "contact_store.hpp"

namespace triax {

class NeighborList {
 public:
  explicit NeighborList(double skin_m = 0) : skin_m_(skin_m) {}

  double skin_m() const { return skin_m_; }
  void set_skin(double skin_m) { skin_m_ = skin_m; }
  void set_parallel_minimum(std::size_t n) { parallel_minimum_ = n; }

  // Rebuild the candidate lists, carrying over the history of pairs that stay.
  void build(const SphereStore& spheres, PairContacts& pairs);

  // True when the largest displacement since the last build could have let
  // an unlisted pair touch: 2 d_max > skin (two spheres approaching).
  bool needs_rebuild(double max_body_displacement) const;

  // Largest |x - x_at_build| over the bodies, for the triggers.
  double max_displacement(const SphereStore& spheres) const;

  std::size_t build_count() const { return builds_; }

  // Incidence of pairs on bodies, in increasing pair order: entry = 2 p + (body is b).
  std::vector<std::int32_t> body_pair_offset, body_pair_entry;
  // The inverse: where entry 2 p + (body is b) sits in body_pair_entry.
  std::vector<std::int32_t> pair_entry_slot;

 private:
  double skin_m_;
  std::size_t parallel_minimum_ = 512;  // shorter loops run on one thread
  std::size_t builds_ = 0;
  std::vector<Vec3> reference_position_;
};

}  // namespace triax
