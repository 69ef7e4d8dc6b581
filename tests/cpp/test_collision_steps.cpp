// numerics.collision_steps: the critical-step estimate also spans a head-on
// collision of the stiffest pair of spheres by N steps (at safety factor 1),
// which binds for narrow gradings only (integration/time_step.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "integration/time_step.hpp"
#include "laws/linear_contact_law.hpp"
#include "scenes.hpp"

using namespace triax;
using namespace triax::testing;

namespace {

// Steps two equal spheres, meeting head-on at v0 each (no damping, no
// friction effect on a normal impact), spend in contact at the step of the
// estimate with `collision_steps`.
int collision_steps_taken(double r, double v0, double collision_steps) {
  Simulation sim;
  sim.material = sand_with_moments();
  walls_far_away(sim);
  sim.settings.damping = 0;
  sim.settings.time_step_safety_factor = 1.0;
  sim.settings.collision_steps = collision_steps;
  sim.spheres.add(Vec3(-r - 1e-7, 0, 0), r, 2600);
  sim.spheres.add(Vec3(r + 1e-7, 0, 0), r, 2600);
  sim.spheres.velocity[0] = Vec3(v0, 0, 0);
  sim.spheres.velocity[1] = Vec3(-v0, 0, 0);
  sim.initialise();
  int touching = 0;
  for (int step = 0; step < 10000; ++step) {
    sim.run_steps(1);
    const double gap = (sim.spheres.position[1] - sim.spheres.position[0]).norm() - 2 * r;
    if (gap < 0) ++touching;
    if (touching > 0 && gap > 0) break;
  }
  return touching;
}

}  // namespace

// Equal spheres: the collision lasts pi sqrt(m_red / Kn) = N steps of the
// bounded estimate, against fewer at the stability bound alone.
TEST(CollisionSteps, EqualSpheresCollideOverTheStepsAsked) {
  const double r = 1.25e-3;
  for (const double n : {8.0, 12.0, 20.0}) {
    const int taken = collision_steps_taken(r, 0.5, n);
    std::printf("[ measured ] N = %g: %d steps in contact\n", n, taken);
    EXPECT_NEAR(taken, n, 1.0) << n;
  }
  const int unbounded = collision_steps_taken(r, 0.5, 0);
  std::printf("[ measured ] no bound: %d steps in contact\n", unbounded);
  EXPECT_LT(unbounded, 12 - 1);
}

// The paper's grading (d_max/d_min = 3): the smallest grain's stability bound
// against the largest is shorter than its collision with it, so the default
// N = 12 leaves the step; for d_max/d_min = 1.2 it binds.
TEST(CollisionSteps, BindOnlyForNarrowGradings) {
  const LinearContactLaw<true> law(sand_with_moments(), 0.5);
  for (const auto& [d_min, d_max, binds] :
       {std::tuple{2.5e-3, 7.5e-3, false}, std::tuple{3.75e-3, 6.25e-3, false}, std::tuple{2.5e-3, 3e-3, true}}) {
    SphereStore s;
    s.add(Vec3(0, 0, 0), 0.5 * d_min, 2600);
    s.add(Vec3(1, 0, 0), 0.5 * d_max, 2600);
    const double free = critical_time_step(s, law, 12.0), bounded = critical_time_step(s, law, 12.0, 12.0);
    EXPECT_EQ(bounded < free, binds) << d_min << " " << d_max;
    EXPECT_LE(bounded, free);
  }
}
