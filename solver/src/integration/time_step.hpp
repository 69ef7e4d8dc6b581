// Critical time step of the explicit scheme, estimated before the run from
// masses, inertias and the stiffest contacts each sphere could have.
#pragma once

#include <algorithm>
#include <cmath>

#include "../bodies/sphere_store.hpp"
#include "../laws/linear_contact_law.hpp"

namespace triax {

// For sphere i the stiffest partner is the largest sphere, so its
// translational stiffness is bounded by z Kn(Ri, Rmax) and its rotational
// stiffness by z (Ks Ri^2 + Kr) (shear springs on the lever Ri plus the
// rolling spring; leaving Kr out lets the smallest spheres go unstable).
// z is a bound on the number of simultaneous contacts. A wall contact
// (Kn = Ec Ri) is never stiffer than Kn(Ri, Rmax). The step is
// min_i sqrt(m_i/k_i) over both modes.
inline double critical_time_step(const SphereStore& s, const GrainMaterial& m, double coordination_bound) {
  const double r_max = s.max_radius();
  double dt = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const ContactStiffness k = pair_stiffness(m, s.radius[i], r_max);
    const double k_trans = coordination_bound * k.normal;
    const double k_rot = coordination_bound * (k.shear * s.radius[i] * s.radius[i] + k.rolling);
    dt = std::min({dt, std::sqrt(s.mass[i] / k_trans), std::sqrt(s.inertia[i] / k_rot)});
  }
  return dt;
}

}  // namespace triax
