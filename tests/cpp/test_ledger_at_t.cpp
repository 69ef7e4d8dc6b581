// The energy ledger at the time t of the energies (Simulation::ledger()):
// the walls' work and the damping are booked each step with the forces at t
// over the step centred on t; the ledger takes the half step past t off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenes.hpp"

using namespace triax;
using namespace triax::testing;

// A wall driven at 0.5 m/s into a sphere at rest that just touches it, with
// local damping, about 12 steps to turn the sphere round: for a linear
// spring the ledger then closes to rounding at every step. Booked half a step
// past t, the closure was about the elastic energy over the steps the
// contact takes to load (#35: the early compaction's stops).
TEST(LedgerAtT, AFastWallIntoASphereClosesAtEveryStep) {
  const double r = 2.5e-3, v = 0.5;
  Simulation sim;
  sim.material = sand_with_moments();
  walls_far_away(sim);
  Wall& w = sim.walls.wall[wall_index(WallId::z_min)];
  w.position_m = 0.0;
  w.control = WallControl::velocity;
  w.velocity_m_s = v;
  sim.settings.damping = 0.08;
  sim.spheres.add(Vec3(0, 0, r), r, 2600);  // touching, no overlap: no step of the contact's start is partial
  const double kn = wall_stiffness(sim.material, r).normal;
  sim.settings.time_step_s = 0.25 * std::sqrt(sim.spheres.mass[0] / kn);
  sim.initialise();
  double worst = 0, scale = 0;
  int touching = 0;
  for (int step = 0; step < 200; ++step) {
    sim.run_steps(1);
    if (sim.wall_contact_count() == 0) {
      if (touching > 0) break;  // it has left the wall: the step it opened is not a linear spring's
      continue;
    }
    ++touching;
    const EnergySnapshot e = sim.energy_state();
    const EnergyLedger l = sim.ledger();
    const double closure = ledger_closure_J(e, l);
    scale = std::max(scale, std::abs(l.boundary_work));
    worst = std::max(worst, std::abs(closure));
  }
  std::printf("[ measured ] wall at %.1f m/s: %d steps in contact, worst |closure| %.3g J of W up to %.3g J\n", v,
              touching, worst, scale);
  ASSERT_GT(touching, 5);
  EXPECT_LT(worst, 1e-9 * scale);
}
