// Critical time step of the explicit scheme, estimated before the run from
// masses, inertias and the stiffest contacts each sphere could have.
#pragma once

#include <algorithm>
#include <cmath>

#include "../bodies/cluster_store.hpp"
#include "../bodies/sphere_store.hpp"
#include "../laws/contact_law.hpp"

namespace triax {

// The law's stiffest contact (ContactLaw::stiffest: the linear law's
// stiffnesses; a nonlinear law's tangent at the largest overlap the guard
// allows) stands for every contact.
// For sphere i the stiffest partner is the largest sphere, so its
// translational stiffness is bounded by z Kn(Ri, Rmax) and its rotational
// stiffness by z (Ks Ri^2 + Kr) (shear springs on the lever Ri plus the
// rolling spring; leaving Kr out lets the smallest spheres go unstable).
// With a separate twist spring Kt (about the normal, where the shear springs
// and Kr do not act) max(Kr, Kt) bounds the moment's stiffness about any axis.
// z is a bound on the number of simultaneous contacts. A virtual-sphere wall
// contact (Kn = Ec Ri) is never stiffer than Kn(Ri, Rmax); a flat one (2 Ec Ri)
// is, and the linear law's stiffest() then returns it. The step is
// min_i sqrt(m_i/k_i) over both modes.
template <ContactLaw Law>
double critical_time_step(const SphereStore& s, const Law& law, double coordination_bound) {
  const double r_max = s.max_radius();
  double dt = 1e300;
  for (std::size_t i = 0; i < s.first_member(); ++i) {
    const ContactStiffness k = law.stiffest(s.radius[i], r_max);
    const double k_trans = coordination_bound * k.normal;
    const double k_rot = coordination_bound * (k.shear * s.radius[i] * s.radius[i] + std::max(k.rolling, k.twisting));
    dt = std::min({dt, std::sqrt(s.mass[i] / k_trans), std::sqrt(s.inertia[i] / k_rot)});
  }
  return dt;
}

// A cluster with z contacts (the same bound, per cluster) on members no
// stiffer than Kn(r_member_max, Rmax): translation sqrt(m / (z Kn)); rotation
// sqrt(I_min / (z Kn l^2)) with l the farthest member surface from the centre
// of mass (normal forces on a cluster have lever arms, unlike on a sphere).
template <ContactLaw Law>
double critical_time_step(const ClusterStore& c, const SphereStore& s, const Law& law, double coordination_bound) {
  const double r_max = s.max_radius();
  const std::size_t first = c.empty() ? 0 : static_cast<std::size_t>(c.member_begin[0]);
  double dt = 1e300;
  for (std::size_t k = 0; k < c.size(); ++k) {
    double r_member = 0, lever = 0;
    for (std::int32_t i = c.member_begin[k]; i < c.member_begin[k + 1]; ++i) {
      r_member = std::max(r_member, s.radius[i]);
      lever = std::max(lever, c.member_offset[i - first].norm() + s.radius[i]);
    }
    const double kn = coordination_bound * law.stiffest(r_member, r_max).normal;
    const double i_min = c.principal_inertia[k].minCoeff();
    dt = std::min({dt, std::sqrt(c.mass[k] / kn), std::sqrt(i_min / (kn * lever * lever))});
  }
  return dt;
}

}  // namespace triax
