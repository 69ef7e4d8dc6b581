// Contact history and per-contact results, as arrays indexed by pair.
//
// The candidate pairs come from the neighbour list (pairs closer than the
// skin); only pairs that overlap are "active" and carry a force. Pairs are
// kept sorted by (a, b) so that the order in which forces are summed onto a
// body does not depend on the skin or on the thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "../laws/linear_contact_law.hpp"

namespace triax {

// Sphere-sphere candidates.
struct PairContacts {
  std::vector<BodyId> a, b;                 // a < b
  std::vector<ContactHistory> history;
  std::vector<std::uint8_t> active;         // 1 while overlapping
  // Results of the last force evaluation (zero when inactive).
  std::vector<Vec3> force_on_b;
  std::vector<Vec3> torque_on_a, torque_on_b;
  std::vector<double> dissipation_slide, dissipation_roll;  // J in the last step

  std::size_t size() const { return a.size(); }
  void resize(std::size_t n) {
    a.resize(n);
    b.resize(n);
    history.resize(n);
    active.resize(n);
    force_on_b.resize(n);
    torque_on_a.resize(n);
    torque_on_b.resize(n);
    dissipation_slide.assign(n, 0.0);
    dissipation_roll.assign(n, 0.0);
  }
};

// Sphere-wall candidates (sorted by sphere, then wall).
struct WallContacts {
  std::vector<BodyId> sphere;
  std::vector<std::int8_t> wall;
  std::vector<ContactHistory> history;
  std::vector<std::uint8_t> active;
  std::vector<Vec3> force_on_sphere, torque_on_sphere;
  std::vector<double> dissipation_slide;

  std::size_t size() const { return sphere.size(); }
  void resize(std::size_t n) {
    sphere.resize(n);
    wall.resize(n);
    history.resize(n);
    active.resize(n);
    force_on_sphere.resize(n);
    torque_on_sphere.resize(n);
    dissipation_slide.assign(n, 0.0);
  }
};

}  // namespace triax
