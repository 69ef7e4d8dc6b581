// The bodies of a scene: spheres, stored as a structure of arrays.
//
// Every per-body quantity is one contiguous array indexed by body id, so the
// hot loops (forces, integration) stream over plain memory.
#pragma once

#include <vector>

#include "../core/core_types.hpp"

namespace triax {

struct SphereStore {
  // State.
  std::vector<Vec3> position;          // m
  std::vector<Vec3> velocity;          // m/s, at the half step t - dt/2
  std::vector<Vec3> angular_velocity;  // rad/s, global frame, half step
  std::vector<Quat> orientation;       // body to global rotation (unit quaternion)
  // Properties.
  std::vector<double> radius;        // m
  std::vector<double> mass;          // kg
  std::vector<double> inverse_mass;  // 1/kg
  std::vector<double> inertia;       // kg m^2 (2/5 m R^2, isotropic)
  std::vector<double> inverse_inertia;
  // The cluster a sphere is a member of, -1 for a free sphere. Free spheres
  // come first: members occupy [first_member(), size()).
  std::vector<std::int32_t> owner;
  // Resultants of the current step.
  std::vector<Vec3> force;   // N
  std::vector<Vec3> torque;  // N m

  std::size_t size() const { return radius.size(); }

  BodyId add(const Vec3& x, double radius_m, double density_kg_m3, std::int32_t owner_cluster = -1) {
    if (owner_cluster < 0 && !owner.empty() && owner.back() >= 0)
      throw SimulationError("free spheres must be added before cluster members");
    const double m = density_kg_m3 * 4.0 / 3.0 * kPi * radius_m * radius_m * radius_m;
    const double i = 0.4 * m * radius_m * radius_m;
    position.push_back(x);
    velocity.push_back(Vec3::Zero());
    angular_velocity.push_back(Vec3::Zero());
    orientation.push_back(Quat::Identity());
    radius.push_back(radius_m);
    mass.push_back(m);
    inverse_mass.push_back(1.0 / m);
    inertia.push_back(i);
    inverse_inertia.push_back(1.0 / i);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    owner.push_back(owner_cluster);
    return static_cast<BodyId>(radius.size() - 1);
  }

  std::size_t first_member() const {
    std::size_t n = size();
    while (n > 0 && owner[n - 1] >= 0) --n;
    return n;
  }

  double max_radius() const {
    double r = 0;
    for (double ri : radius) r = ri > r ? ri : r;
    return r;
  }
  double min_radius() const {
    double r = radius.empty() ? 0.0 : radius[0];
    for (double ri : radius) r = ri < r ? ri : r;
    return r;
  }
  // Volume of the free spheres (cluster members are counted by their cluster).
  double free_solid_volume() const {
    double v = 0;
    for (std::size_t i = 0; i < size(); ++i)
      if (owner[i] < 0) v += 4.0 / 3.0 * kPi * radius[i] * radius[i] * radius[i];
    return v;
  }
};

}  // namespace triax
