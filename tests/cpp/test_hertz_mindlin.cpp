// The second contact law, Hertz-Mindlin, against Hertz's closed forms: the
// 3/2 power of the normal force, the energy it stores, and the duration of a
// head-on elastic impact. It also checks that the law seam reaches the whole
// step: walls, the critical step, the energy ledger and the overlap guard.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "laws/contact_law.hpp"
#include "scenes.hpp"

using namespace triax;
using namespace triax::testing;

namespace {
GrainMaterial glass_like() {
  GrainMaterial m;
  m.contact_law = ContactLawKind::hertz_mindlin;
  m.contact_modulus_Pa = 7e9;  // Young's modulus E
  m.poisson_ratio = 0.25;
  m.friction_angle_deg = 20;
  m.density_kg_m3 = 2500;
  return m;
}
double effective_modulus(const GrainMaterial& m) {
  return m.contact_modulus_Pa / (2 * (1 - m.poisson_ratio * m.poisson_ratio));
}
}  // namespace

TEST(HertzMindlin, NormalForceFollowsTheThreeHalvesPower) {
  const GrainMaterial m = glass_like();
  const HertzMindlinLaw law(m, 0.5);
  const double ra = 2e-3, rb = 3e-3, r_eff = ra * rb / (ra + rb);
  for (double u : {1e-7, 1e-6, 1e-5}) {
    ContactHistory h;
    law.evaluate<false>(resting_contact(u, ra, rb), law.pair_stiffness(ra, rb, u), 0.3, 0, 1e-6, true, h);
    const double hertz = 4.0 / 3.0 * effective_modulus(m) * std::sqrt(r_eff) * std::pow(u, 1.5);
    EXPECT_NEAR(h.normal_force, hertz, 1e-12 * hertz) << "U = " << u;
    EXPECT_NEAR(law.pair_overlap(h.normal_force, ra, rb), u, 1e-12 * u);
  }
  // A flat wall is the limit Rb -> infinity: R* = R.
  const double u = 1e-6;
  EXPECT_NEAR(law.wall_stiffness(ra, u).normal * u, 4.0 / 3.0 * effective_modulus(m) * std::sqrt(ra) * std::pow(u, 1.5),
              1e-9);
}

TEST(HertzMindlin, StoredEnergyIsTheWorkOfTheNormalForce) {
  const GrainMaterial m = glass_like();
  const HertzMindlinLaw law(m, 0.5);
  const double r = 2e-3, u_max = 2e-5;
  // Trapezoidal work of the evaluated force from 0 to u_max.
  const int n = 20000;
  double work = 0, f_prev = 0;
  ContactHistory h;
  for (int i = 1; i <= n; ++i) {
    const double u = u_max * i / n;
    law.evaluate<false>(resting_contact(u, r, r), law.pair_stiffness(r, r, u), 0.3, 0, 1e-6, i == 1, h);
    work += 0.5 * (f_prev + h.normal_force) * (u_max / n);
    f_prev = h.normal_force;
  }
  const double stored = law.pair_elastic_energy(h, r, r).normal;
  EXPECT_NEAR(stored, work, 1e-6 * work);
  EXPECT_NEAR(law.normal_energy(r, r, u_max), stored, 1e-12 * stored);
}

TEST(HertzMindlin, HeadOnImpactLastsAsLongAsHertzSays) {
  Simulation sim;
  sim.material = glass_like();
  const double r = 1e-3, v0 = 0.1;
  // Hertz: t_c = 2.9432 (5 m* / (4 k))^(2/5) v^(-1/5), F = k U^(3/2).
  const double m_eff = 0.5 * sim.material.density_kg_m3 * 4.0 / 3.0 * kPi * r * r * r, r_eff = 0.5 * r;
  const double k = 4.0 / 3.0 * effective_modulus(sim.material) * std::sqrt(r_eff);
  const double duration = 2.9432 * std::pow(5 * m_eff / (4 * k), 0.4) * std::pow(2 * v0, -0.2);
  const HeadOnImpact impact = head_on_impact(sim, r, 1e-7, v0, duration / 4000, 12000);
  std::printf("[ measured ] Hertz contact duration error %.3g, restitution error %.3g, worst energy error %.3g\n",
              impact.contact_time_s / duration - 1, impact.restitution - 1, impact.worst_energy_error);
  EXPECT_NEAR(impact.contact_time_s, duration, 0.005 * duration);
  EXPECT_NEAR(impact.restitution, 1.0, 1e-3);
  EXPECT_LT(impact.worst_energy_error, 1e-3);
}

TEST(HertzMindlin, CriticalStepUsesTheStiffnessAtTheOverlapGuard) {
  // The law's stiffest contact is its tangent at the largest overlap the
  // guard allows; a stiffer guard (larger overlap) means a smaller step.
  Simulation loose, tight;
  for (Simulation* s : {&loose, &tight}) {
    s->material = glass_like();
    walls_far_away(*s);
    s->spheres.add(Vec3::Zero(), 1e-3, 2500);
    s->spheres.add(Vec3(3e-3, 0, 0), 2e-3, 2500);
  }
  loose.settings.max_overlap_fraction = 0.5;
  tight.settings.max_overlap_fraction = 0.05;
  loose.initialise();
  tight.initialise();
  // dt ~ 1/sqrt(k) and k ~ sqrt(U): dt scales as U^(-1/4).
  EXPECT_NEAR(tight.critical_step() / loose.critical_step(), std::pow(10.0, 0.25), 1e-9);
}

TEST(HertzMindlin, WallContactThroughTheWholeStepIsHertzsFlatContact) {
  // A sphere at rest overlapping the z_min wall by U: after one step the wall
  // measures Hertz's force for a flat (R* = R) and the energy state holds
  // the work of that force, 8/15 E* sqrt(R) U^(5/2).
  Simulation sim;
  sim.material = glass_like();
  walls_far_away(sim);
  sim.walls.wall[wall_index(WallId::z_min)].position_m = 0.0;
  const double r = 2e-3, u = 2e-6;
  sim.spheres.add(Vec3(0, 0, r - u), r, sim.material.density_kg_m3);
  sim.initialise();
  sim.step();
  const double e_star = effective_modulus(sim.material);
  const double hertz_N = 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(u, 1.5);
  EXPECT_NEAR(sim.walls.normal_push(wall_index(WallId::z_min)), hertz_N, 1e-12 * hertz_N);
  EXPECT_NEAR(sim.energy_state().elastic_normal, 8.0 / 15.0 * e_star * std::sqrt(r) * std::pow(u, 2.5),
              1e-12 * hertz_N * u);
  // The servo's stiffness is the tangent dF/dU = 3/2 F / U.
  EXPECT_NEAR(sim.walls.wall[wall_index(WallId::z_min)].contact_stiffness_N_m, 1.5 * hertz_N / u, 1e-9 * hertz_N / u);
}

TEST(ContactLawSeam, EveryLawIsOneAlternativeChosenFromTheMaterial) {
  GrainMaterial m;
  EXPECT_TRUE(std::holds_alternative<LinearContactLaw<false>>(make_contact_law(m, 0.5)));
  m.rolling_stiffness_coefficient = 0.7;
  EXPECT_TRUE(std::holds_alternative<LinearContactLaw<true>>(make_contact_law(m, 0.5)));
  m.rolling_stiffness_coefficient = 0;
  m.contact_law = ContactLawKind::hertz_mindlin;
  EXPECT_TRUE(std::holds_alternative<HertzMindlinLaw>(make_contact_law(m, 0.5)));
  // Hertz-Mindlin with a contact moment is refused, not silently dropped.
  Simulation sim;
  sim.material = m;
  sim.material.rolling_stiffness_coefficient = 0.7;
  walls_far_away(sim);
  sim.spheres.add(Vec3::Zero(), 1e-3, 2500);
  EXPECT_THROW(sim.initialise(), SimulationError);
}
