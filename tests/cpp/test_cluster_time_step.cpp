// The critical step of a rigid cluster (integration/time_step.hpp) against
// the exact maximum it bounds: for one contact on member i at the point
// p = c_i + r_i n of its surface, with normal n and the law's stiffest
// springs, the largest eigenvalue of I^-1/2 K_rot I^-1/2, K_rot the sum over
// the force directions d (n and two tangents) of k_d (p x d)(p x d)^T plus
// the moment springs, maximised over 2,000 normals of every member. The
// bound must never be below that maximum (or the step could exceed the
// stability limit) and should not be far above it (or the step is wasted).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <string>

#include "bodies/cluster_shape.hpp"
#include "integration/time_step.hpp"
#include "scenes.hpp"

using namespace triax;
using namespace triax::testing;

namespace {

// Largest rotational stiffness eigenvalue (1/s^2) of one contact on a member,
// maximised over `normals` directions spread on the sphere (Fibonacci).
double exact_rotational_maximum(const Vec3& c, double r, const Vec3& inertia, const ContactStiffness& k,
                                bool twist_like_bending, int normals) {
  const Vec3 inverse_sqrt = inertia.cwiseInverse().cwiseSqrt();
  double worst = 0;
  for (int j = 0; j < normals; ++j) {
    const double z = 1 - 2 * (j + 0.5) / normals, s = std::sqrt(1 - z * z), phi = kPi * (1 + std::sqrt(5.0)) * j;
    const Vec3 n(s * std::cos(phi), s * std::sin(phi), z);
    const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    const Vec3 p = c + r * n;
    Mat3 stiffness = k.normal * p.cross(n) * p.cross(n).transpose() +
                     k.shear * (p.cross(t1) * p.cross(t1).transpose() + p.cross(t2) * p.cross(t2).transpose());
    // The moment springs: Kr about every axis (material.twisting with_rolling,
    // the default), or Kr in bending and Kt about the normal.
    const double twist = twist_like_bending ? k.rolling : k.twisting;
    stiffness += k.rolling * (Mat3::Identity() - n * n.transpose()) + twist * n * n.transpose();
    const Mat3 weighted = inverse_sqrt.asDiagonal() * stiffness * inverse_sqrt.asDiagonal();
    worst = std::max(worst, Eigen::SelfAdjointEigenSolver<Mat3>(weighted).eigenvalues().maxCoeff());
  }
  return worst;
}

struct Compared {
  double bound, exact, crude;  // 1/s^2: the rule's, the maximum it bounds, the rule before 2026-12-24
};

// One cluster of `shape` at 6 mm in a scene whose largest sphere is its own
// largest member; the law's springs from `material`.
Compared compare(const std::string& shape, const GrainMaterial& material) {
  Simulation sim;
  sim.material = material;
  walls_far_away(sim);
  sim.add_cluster(shape_index(shape), 6e-3, Vec3::Zero(), Quat::Identity());
  const LinearContactLaw<true> law(material, 0.5);
  const ClusterStore& cl = sim.clusters;
  const double r_max = sim.spheres.max_radius();
  Compared out{0, 0, 0};
  for (std::int32_t i = cl.member_begin[0]; i < cl.member_begin[1]; ++i) {
    const ContactStiffness k = law.stiffest(sim.spheres.radius[i], r_max);
    const Vec3& c = cl.member_offset[static_cast<std::size_t>(i - cl.member_begin[0])];
    const double r = sim.spheres.radius[i];
    out.bound = std::max(out.bound, cluster_rotational_stiffness_bound(c, r, cl.principal_inertia[0], k));
    out.exact = std::max(out.exact, exact_rotational_maximum(c, r, cl.principal_inertia[0], k,
                                                             material.twisting == Twisting::with_rolling, 2000));
    out.crude = std::max(out.crude, k.normal * (c.norm() + r) * (c.norm() + r) / cl.principal_inertia[0].minCoeff());
  }
  return out;
}

}  // namespace

TEST(ClusterTimeStep, TheRotationalBoundHoldsForEveryShapeAndIsNearTheExactMaximum) {
  const GrainMaterial sand = sand_with_moments();
  GrainMaterial no_moments = sand;
  no_moments.rolling_stiffness_coefficient = 0;
  no_moments.rolling_limit_coefficient = 0;
  for (const ClusterShape& s : ShapeLibrary::instance().shapes()) {
    for (const GrainMaterial& m : {no_moments, sand}) {
      const Compared c = compare(s.name, m);
      std::printf("[ measured ] shape %-2s %s: step from the bound / exact maximum %.3f, bound / crude rule %.3f\n",
                  s.name.c_str(), m.has_rolling_resistance() ? "moments   " : "no moments",
                  std::sqrt(c.exact / c.bound), std::sqrt(c.crude / c.bound));
      // Never below the maximum it bounds (1e-9: the maximum is sampled).
      EXPECT_GE(c.bound, c.exact * (1 - 1e-9)) << s.name;
      // Within 2x of it in stiffness (1.41x in step).
      EXPECT_LT(c.bound, 2.0 * c.exact) << s.name;
      // The crude rule ignored the moment springs; without them it was never sharper.
      if (!m.has_rolling_resistance()) {
        EXPECT_GE(c.crude, c.bound) << s.name;
      }
    }
  }
}

TEST(ClusterTimeStep, AOneSphereClusterHasTheSpheresStep) {
  // Shape "a" is one sphere: its cluster must get the sphere rule's step.
  const GrainMaterial m = sand_with_moments();
  Simulation sim;
  sim.material = m;
  walls_far_away(sim);
  sim.add_cluster(shape_index("a"), 4e-3, Vec3::Zero(), Quat::Identity());
  ASSERT_EQ(sim.spheres.size(), 1u);
  const LinearContactLaw<true> law(m, 0.5);
  // The sphere rule skips cluster members, so compare with a free sphere of
  // the member's radius and the cluster's mass and inertia.
  SphereStore free;
  free.add(Vec3::Zero(), sim.spheres.radius[0], m.density_kg_m3);
  free.mass[0] = sim.clusters.mass[0];
  free.inertia[0] = sim.clusters.principal_inertia[0].minCoeff();
  const double dt_cluster = critical_time_step(sim.clusters, sim.spheres, law, 12.0);
  const double dt_sphere = critical_time_step(free, law, 12.0);
  std::printf("[ measured ] one-sphere cluster %.9g s, sphere rule %.9g s\n", dt_cluster, dt_sphere);
  EXPECT_NEAR(dt_cluster / dt_sphere, 1.0, 1e-9);
}
