// Contact history and per-contact results, as arrays indexed by pair.
//
// The candidate pairs come from the neighbour list (pairs closer than the
// skin); only pairs that overlap are "active" and carry a force. Pairs are
// kept sorted by (a, b) so that the order in which forces are summed onto a
// body does not depend on the skin or on the thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "../laws/contact_types.hpp"

namespace triax {

// What one pair hands to one of its two bodies in a step, stored at that
// body's entry of the incidence list (NeighborList::body_pair_entry): the
// force assembly then reads each body's loads as one contiguous run, with no
// branch on whether the pair touches and no scattered read. A pair that is
// not touching holds zeros there (set once, when it opens).
struct alignas(64) BodyLoad {
  Vec3 force = Vec3::Zero();   // N, on this body
  Vec3 torque = Vec3::Zero();  // N m, about its centre
  double plastic_slide = 0;    // J, this body's half of the contact's dissipation
  double plastic_roll = 0;     //   in the step (with energy tracking)
};

// Sphere-sphere candidates.
struct PairContacts {
  std::vector<BodyId> a, b;  // a < b
  std::vector<ContactHistory> history;
  std::vector<std::uint8_t> active;  // 1 while overlapping

  std::size_t size() const { return a.size(); }
  void resize(std::size_t n) {
    a.resize(n);
    b.resize(n);
    history.resize(n);
    active.resize(n);
  }
};

// What one touching boundary contact (boundaries/boundary.hpp) hands to its
// sphere in a step.
struct BoundaryLoad {
  Vec3 force_on_sphere = Vec3::Zero();   // N; minus the force on the boundary
  Vec3 torque_on_sphere = Vec3::Zero();  // N m
  double dissipation_slide = 0;          // J in the last step (with energy tracking)
};

}  // namespace triax
