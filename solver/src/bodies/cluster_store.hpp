// Rigid clusters of spheres as bodies: each cluster owns a contiguous range
// of member spheres in the SphereStore (contacts act on members; the members
// follow the cluster). Structure of arrays, indexed by cluster id.
//
// Rotation is carried by the angular momentum in the global frame, which a
// torque-free cluster conserves exactly; the angular velocity follows from
// the orientation and the principal moments (see Simulation::integrate).
#pragma once

#include <vector>

#include "../core/core_types.hpp"

namespace triax {

struct ClusterStore {
  // State.
  std::vector<Vec3> position;          // centre of mass, m
  std::vector<Vec3> velocity;          // m/s, half step t - dt/2
  std::vector<Vec3> angular_momentum;  // kg m^2/s, global frame, half step
  std::vector<Quat> orientation;       // body (principal) frame to global
  // Properties.
  std::vector<int> shape;              // index into ShapeLibrary::shapes()
  std::vector<double> grain_diameter;  // m (enclosing-sphere diameter)
  std::vector<double> volume;          // m^3, union of the members
  std::vector<double> mass, inverse_mass;
  std::vector<Vec3> principal_inertia, inverse_principal_inertia;  // kg m^2, body frame
  std::vector<std::int32_t> member_begin;  // members of c: spheres [member_begin[c], member_begin[c+1])
  std::vector<Vec3> member_offset;         // per member sphere (index - first member of all), body frame, m
  // Resultants of the current step (after damping, as for spheres).
  std::vector<Vec3> force, torque;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }

  // Angular velocity (global) for angular momentum L at orientation q.
  static Vec3 angular_velocity(const Quat& q, const Vec3& inverse_principal, const Vec3& L) {
    return q * (inverse_principal.cwiseProduct(q.conjugate() * L));
  }
  // The same with R the rotation matrix of q (cheaper when one q serves several vectors).
  static Vec3 angular_velocity(const Mat3& R, const Vec3& inverse_principal, const Vec3& L) {
    return R * inverse_principal.cwiseProduct(R.transpose() * L);
  }
  double solid_volume() const {
    double v = 0;
    for (double x : volume) v += x;
    return v;
  }
};

}  // namespace triax
