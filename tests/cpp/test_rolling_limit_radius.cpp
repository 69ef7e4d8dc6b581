// The radius of the rolling cap (material.rolling_limit_radius) against the
// closed form: a pair of unequal spheres (2 and 6 mm, radius ratio 3) held
// in place by the whole contact loop of a Simulation, one of them turned at
// a constant rate about a tangent axis past the cap. The moment must sit on
// eta (Ra+Rb)/2 |Fn| (mean, the paper's eq. 7) or eta min(Ra, Rb) |Fn| (min,
// YADE's CohFrictPhys), and the elastic part before the cap must be the same
// for both. Then the scene key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "scene/scene.hpp"
#include "scenes.hpp"

using namespace triax;
using namespace triax::testing;

namespace {
constexpr double kRa = 2e-3, kRb = 6e-3, kOverlap = 1e-5, kDt = 1e-6, kSpin = 100.0;  // rad/s of b about x

struct Rolled {
  Vec3 moment;            // on b, N m
  double normal_force_N;  // |Fn|
  double rolling_stiffness_Nm_rad;
};

// The pair rolled for `steps` steps: b turns at kSpin about x, a is still;
// after each step both are put back where they were, at rest, so the loop
// sees a fixed overlap and a constant relative rotation rate.
Rolled roll(RollingLimitRadius radius, int steps) {
  Simulation sim;
  sim.material = sand_with_moments();  // beta 0.7, eta 0.4, mu 18 deg
  sim.material.rolling_limit_radius = radius;
  sim.settings.damping = 0;
  sim.settings.time_step_s = kDt;
  place_held_pair(sim, kRa, kRb, kOverlap, kSpin);
  sim.initialise();
  for (int i = 0; i < steps; ++i) step_held_pair(sim, kRa, kRb, kOverlap, kSpin);
  const PairContacts& pc = sim.pair_contacts();
  EXPECT_EQ(pc.size(), 1u);
  EXPECT_EQ(pc.active.at(0), 1);
  const ContactHistory& h = pc.history.at(0);
  const GrainMaterial& m = sim.material;
  const double ks = m.stiffness_ratio * m.contact_modulus_Pa * 2 * kRa * kRb / (kRa + kRb);
  return {h.moment, h.normal_force, m.rolling_stiffness_coefficient * ks * kRa * kRb};
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST(RollingLimitRadius, ThePairRolledPastTheCapHoldsEachOptionsClosedForm) {
  const double eta = sand_with_moments().rolling_limit_coefficient;
  // 2,000 steps: 0.2 rad, far beyond either cap (mean 6.3e-3 rad, min 3.2e-3).
  const Rolled mean = roll(RollingLimitRadius::mean, 2000), min = roll(RollingLimitRadius::min, 2000);
  const double fn = 3e8 * 2 * kRa * kRb / (kRa + kRb) * kOverlap;  // Kn U
  const double cap_mean = eta * 0.5 * (kRa + kRb) * fn, cap_min = eta * kRa * fn;
  std::printf(
      "[ measured ] Fn = %.12g N; mean: |M| = %.12g, eta (Ra+Rb)/2 Fn = %.12g (rel. diff %.2g); min: |M| = %.12g, "
      "eta min(R) Fn = %.12g (rel. diff %.2g); min/mean %.6f (2/(1+k) = 0.5)\n",
      mean.normal_force_N, mean.moment.norm(), cap_mean, rel(mean.moment.norm(), cap_mean), min.moment.norm(), cap_min,
      rel(min.moment.norm(), cap_min), min.moment.norm() / mean.moment.norm());
  EXPECT_LT(rel(mean.normal_force_N, fn), 1e-12);
  EXPECT_LT(rel(mean.moment.norm(), cap_mean), 1e-12);
  EXPECT_LT(rel(min.moment.norm(), cap_min), 1e-12);
  // The moment resists b's turning about +x and has no other component.
  EXPECT_LT(mean.moment.x(), 0);
  EXPECT_LT(min.moment.x(), 0);
  EXPECT_EQ(min.moment.tail<2>().norm(), 0.0);
}

TEST(RollingLimitRadius, BelowBothCapsTheMomentIsTheSameSpring) {
  // 20 steps: 2e-3 rad, elastic under either cap.
  const Rolled mean = roll(RollingLimitRadius::mean, 20), min = roll(RollingLimitRadius::min, 20);
  const double expected = -mean.rolling_stiffness_Nm_rad * 20 * kSpin * kDt;
  EXPECT_LT(rel(mean.moment.x(), expected), 1e-12);
  EXPECT_EQ(mean.moment, min.moment);
}

TEST(RollingLimitRadius, SceneKeyDefaultsToThePapersMeanAndIsRefusedWithoutMoments) {
  const std::string moments = "material: {rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4";
  EXPECT_EQ(parse_scene(moments + "}", "s.yaml").material.rolling_limit_radius, RollingLimitRadius::mean);
  EXPECT_EQ(parse_scene(moments + ", rolling_limit_radius: min}", "s.yaml").material.rolling_limit_radius,
            RollingLimitRadius::min);
  EXPECT_EQ(GrainMaterial{}.rolling_limit_radius, RollingLimitRadius::mean);
  for (const std::string& bad :
       {moments + ", rolling_limit_radius: max}", std::string("material: {rolling_limit_radius: min}")}) {
    try {
      parse_scene(bad, "s.yaml");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("material.rolling_limit_radius"), std::string::npos) << e.what();
    }
  }
  // Each name of the table parses to its own kind.
  for (const NamedChoice<RollingLimitRadius>& r : kRollingLimitRadii)
    EXPECT_EQ(parse_scene(moments + ", rolling_limit_radius: " + r.name + "}", "s.yaml").material.rolling_limit_radius,
              r.kind);
}
