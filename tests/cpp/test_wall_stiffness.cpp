// The stiffness of a grain's contact with a wall (walls.contact_stiffness):
// the virtual sphere of the grain's radius (Kn = Ec R, YADE's) or the flat
// wall of the pair law's Rb -> infinity limit (Kn = 2 Ec R).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "integration/time_step.hpp"
#include "scenes.hpp"

using namespace triax;
using namespace triax::testing;

namespace {

GrainMaterial with_walls(WallContactStiffness model) {
  GrainMaterial m = sand_with_moments();
  m.wall_contact_stiffness = model;
  return m;
}

// Steps a sphere dropped normally on the fixed bottom wall spends touching it
// (no damping), times dt: the contact's duration.
double bounce_duration(WallContactStiffness model, double r, double v0, double dt) {
  Simulation sim;
  sim.material = with_walls(model);
  walls_far_away(sim);
  sim.walls.wall[static_cast<int>(WallId::z_min)].position_m = 0.0;
  sim.settings.damping = 0;
  sim.settings.time_step_s = dt;
  sim.spheres.add(Vec3(0, 0, r + 1e-7), r, 2600);
  sim.spheres.velocity[0] = Vec3(0, 0, -v0);
  sim.initialise();
  int touching = 0;
  for (int step = 0; step < 20000 && sim.spheres.velocity[0].z() <= v0; ++step) {
    sim.run_steps(1);
    if (sim.spheres.position[0].z() < r) ++touching;
    if (touching > 0 && sim.spheres.position[0].z() > r + 1e-7) break;
  }
  return touching * dt;
}

}  // namespace

TEST(WallStiffness, FlatDoublesEveryStiffnessOfTheVirtualSphere) {
  const double r = 2e-3;
  const GrainMaterial sphere = with_walls(WallContactStiffness::virtual_sphere);
  const GrainMaterial flat = with_walls(WallContactStiffness::flat);
  const ContactStiffness a = wall_stiffness(sphere, r), b = wall_stiffness(flat, r);
  EXPECT_DOUBLE_EQ(a.normal, sphere.contact_modulus_Pa * r);  // Ec R
  EXPECT_DOUBLE_EQ(b.normal, 2.0 * flat.contact_modulus_Pa * r);
  // the pair law's limit Rb -> infinity: Kn(R, 1e6 R) tends to 2 Ec R
  EXPECT_NEAR(pair_stiffness(flat, r, 1e6 * r).normal / b.normal, 1.0, 1e-5);
  EXPECT_DOUBLE_EQ(b.shear, 2.0 * a.shear);
  EXPECT_DOUBLE_EQ(b.rolling, 2.0 * a.rolling);
  EXPECT_DOUBLE_EQ(b.shear / b.normal, flat.stiffness_ratio);
  // the pairs are untouched by the wall model
  EXPECT_DOUBLE_EQ(pair_stiffness(flat, r, r).normal, pair_stiffness(sphere, r, r).normal);
}

// A linear spring against an immovable wall: contact lasts pi sqrt(m / Kn),
// so the flat wall's contact is shorter by sqrt(2).
TEST(WallStiffness, ABounceLastsHalfAPeriodOfTheWallsSpring) {
  const double r = 1e-3, v0 = 0.05, mass = 2600 * 4.0 / 3.0 * kPi * r * r * r;
  for (const WallContactStiffness model : {WallContactStiffness::virtual_sphere, WallContactStiffness::flat}) {
    const double kn = wall_stiffness(with_walls(model), r).normal;
    const double expected = kPi * std::sqrt(mass / kn);
    const double measured = bounce_duration(model, r, v0, expected / 2000);
    std::printf("[ measured ] %s wall: contact %.4g s, pi sqrt(m/Kn) %.4g s\n",
                model == WallContactStiffness::flat ? "flat" : "virtual-sphere", measured, expected);
    EXPECT_NEAR(measured / expected, 1.0, 2e-3);
  }
}

// For equal spheres every pair has Kn = Ec R and every stiffness of a flat
// wall contact is twice the pair's: the critical step shrinks by sqrt(2)
// exactly (both modes), while the virtual-sphere wall leaves it at the pairs'.
TEST(WallStiffness, TheCriticalStepAllowsForTheStifferFlatWall) {
  SphereStore s;
  for (int i = 0; i < 5; ++i) s.add(Vec3(3e-3 * i, 0, 0), 1e-3, 2600);
  const LinearContactLaw<true> sphere_law(with_walls(WallContactStiffness::virtual_sphere), 0.5);
  const LinearContactLaw<true> flat_law(with_walls(WallContactStiffness::flat), 0.5);
  const double dt_sphere = critical_time_step(s, sphere_law, 6.0), dt_flat = critical_time_step(s, flat_law, 6.0);
  EXPECT_NEAR(dt_sphere / dt_flat, std::sqrt(2.0), 1e-12);
}
