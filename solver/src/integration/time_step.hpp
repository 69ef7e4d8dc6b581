// Critical time step of the explicit scheme, estimated before the run from
// masses, inertias and the stiffest contacts each sphere could have.
#pragma once

#include <Eigen/Eigenvalues>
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
//
// With collision_steps > 0 the step also resolves a binary collision of the
// stiffest pair (sphere i against the largest sphere, the stiffest normal
// spring Kn, the pair's reduced mass) by collision_steps steps at a safety
// factor of 1: dt <= pi sqrt(m_red / Kn) / collision_steps. At z = 12 and
// 12 steps (the scene's default) the stability bound above is the smaller
// one for every grading wider than d_max/d_min of about 1.5 (1.5 binds, 1.55
// does not: a small grain's collision with a large one is long against the
// small grain's own bound), so such gradings keep their step. For equal
// grains every collision is one of the stiffest: the leapfrog's error at
// each contact that opens or closes within a step (second order in dt)
// summed over the compaction's collisions to more than the energy ledger's
// tolerance at the default safety 0.8 (2.5 mm spheres: closure 5.9e-3 of
// the energy scale; 2.3e-3 and 3.8e-3 at 0.5 and 0.65; a jittered grid and
// slower walls left it as it was). 12 steps give them 0.72 of the step.
template <ContactLaw Law>
double critical_time_step(const SphereStore& s, const Law& law, double coordination_bound, double collision_steps = 0) {
  const double r_max = s.max_radius();
  double m_max = 0;  // of the largest sphere (the stiffest partner)
  for (std::size_t i = 0; i < s.first_member(); ++i)
    if (s.radius[i] == r_max) m_max = std::max(m_max, s.mass[i]);
  double dt = 1e300;
  for (std::size_t i = 0; i < s.first_member(); ++i) {
    const ContactStiffness k = law.stiffest(s.radius[i], r_max);
    const double k_trans = coordination_bound * k.normal;
    const double k_rot = coordination_bound * (k.shear * s.radius[i] * s.radius[i] + std::max(k.rolling, k.twisting));
    dt = std::min({dt, std::sqrt(s.mass[i] / k_trans), std::sqrt(s.inertia[i] / k_rot)});
    if (collision_steps > 0 && m_max > 0) {
      const double reduced_mass = s.mass[i] * m_max / (s.mass[i] + m_max);
      dt = std::min(dt, kPi * std::sqrt(reduced_mass / k.normal) / collision_steps);
    }
  }
  return dt;
}

// A cluster with z contacts (the same bound, per cluster), each on a member
// sphere i (centre c_i from the centre of mass, radius r_i, body frame) and
// no stiffer than the law's stiffest contact of r_i with the largest sphere.
// Translation: sqrt(m / (z Kn)). Rotation: a contact at p = c_i + r_i n with
// normal n turns the cluster through the lever p x d of each force direction
// d, and in the principal frame its stiffness is bounded, in the metric of
// the inertia tensor I, by
//   lambda_i = max(Kn - Ks, 0) mu_i + Ks (sqrt(mu_i) + r_i / sqrt(I_min))^2
//              + max(Kr, Kt) / I_min,
// mu_i = lambda_max(S_i^T I^-1 S_i), S_i the cross product with c_i: the
// normal force's lever is c_i x n (r_i n x n = 0), and the shear forces'
// levers span S_p S_p^T - (c_i x n)(c_i x n)^T with S_p = S_i + r_i S_n.
// So the step is sqrt(1 / (z max_i lambda_i)). For a cluster of one sphere
// it is the sphere's rule above (mu = 0); for an elongated cluster it is up
// to 2.2 times the cruder sqrt(I_min / (z Kn l^2)), l the farthest member
// surface (used until 2026-12-24), which put the normal force's whole lever
// on the weakest axis (tests/cpp/test_cluster_time_step.cpp checks the bound
// against the exact maximum over contact normals).
inline double cluster_rotational_stiffness_bound(const Vec3& member_offset, double member_radius,
                                                 const Vec3& principal_inertia, const ContactStiffness& k) {
  Mat3 lever;  // lever * v = c x v
  lever << 0, -member_offset.z(), member_offset.y(), member_offset.z(), 0, -member_offset.x(), -member_offset.y(),
      member_offset.x(), 0;
  const Mat3 weighted = lever.transpose() * principal_inertia.cwiseInverse().asDiagonal() * lever;
  Eigen::SelfAdjointEigenSolver<Mat3> eigen;
  eigen.computeDirect(weighted, Eigen::EigenvaluesOnly);
  const double mu = std::max(eigen.eigenvalues().maxCoeff(), 0.0);
  const double i_min = principal_inertia.minCoeff();
  const double shear_lever = std::sqrt(mu) + member_radius / std::sqrt(i_min);
  return std::max(k.normal - k.shear, 0.0) * mu + k.shear * shear_lever * shear_lever +
         std::max(k.rolling, k.twisting) / i_min;
}

template <ContactLaw Law>
double critical_time_step(const ClusterStore& c, const SphereStore& s, const Law& law, double coordination_bound) {
  const double r_max = s.max_radius();
  const std::size_t first = c.empty() ? 0 : static_cast<std::size_t>(c.member_begin[0]);
  double dt = 1e300;
  for (std::size_t k = 0; k < c.size(); ++k) {
    double kn_max = 0, rotational = 0;
    for (std::int32_t i = c.member_begin[k]; i < c.member_begin[k + 1]; ++i) {
      const ContactStiffness stiffest = law.stiffest(s.radius[i], r_max);
      kn_max = std::max(kn_max, stiffest.normal);
      rotational = std::max(rotational, cluster_rotational_stiffness_bound(c.member_offset[i - first], s.radius[i],
                                                                           c.principal_inertia[k], stiffest));
    }
    dt = std::min(
        {dt, std::sqrt(c.mass[k] / (coordination_bound * kn_max)), std::sqrt(1.0 / (coordination_bound * rotational))});
  }
  return dt;
}

}  // namespace triax
