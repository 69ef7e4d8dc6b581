// The contact law against closed-form answers (spec section 1): one contact
// driven by prescribed kinematics, no integration involved.
#include <gtest/gtest.h>

#include <cmath>

#include "laws/linear_contact_law.hpp"
#include "scenes.hpp"

using namespace triax;

namespace {
GrainMaterial paper_sm_material() { return triax::testing::sand_with_moments(); }

using triax::testing::resting_contact;
}  // namespace

TEST(ContactLaw, StiffnessesFollowPaperEquations3And6) {
  const GrainMaterial m = paper_sm_material();
  const double ra = 1.25e-3, rb = 3.75e-3;
  const ContactStiffness s = pair_stiffness(m, ra, rb);
  EXPECT_DOUBLE_EQ(s.normal, 3e8 * 2 * ra * rb / (ra + rb));
  EXPECT_DOUBLE_EQ(s.shear, 0.3 * s.normal);
  EXPECT_DOUBLE_EQ(s.rolling, 0.7 * s.shear * ra * rb);
  // Equal radii: Kn = Ec R; the wall is a virtual sphere of the same radius.
  EXPECT_DOUBLE_EQ(pair_stiffness(m, ra, ra).normal, 3e8 * ra);
  EXPECT_DOUBLE_EQ(wall_stiffness(m, ra).normal, 3e8 * ra);
}

TEST(ContactLaw, NormalForceIsLinearInOverlapAndRepulsive) {
  const GrainMaterial m = paper_sm_material();
  const ContactStiffness s = pair_stiffness(m, 2e-3, 2e-3);
  ContactHistory h;
  const auto r = evaluate_contact<false, true>(resting_contact(1e-5, 2e-3, 2e-3), s, 0.3, 0, 1e-6, true, h);
  EXPECT_NEAR(r.force_on_b.z(), s.normal * 1e-5, 1e-12);
  EXPECT_GT(r.force_on_b.z(), 0.0);  // pushes b away from a along +n
  EXPECT_NEAR(r.force_on_b.head<2>().norm(), 0.0, 1e-15);
}

TEST(ContactLaw, TangentialElasticThenSlidingAtCoulombLimitWithFrictionWork) {
  const GrainMaterial m = paper_sm_material();
  const double r = 2e-3, overlap = 1e-5, dt = 1e-6, speed = 0.05;  // b slides along +x
  const ContactStiffness s = pair_stiffness(m, r, r);
  const double tan_mu = std::tan(degrees_to_radians(18.0));
  const double fn = s.normal * overlap, limit = tan_mu * fn;
  ContactHistory h;
  ContactKinematics k = resting_contact(overlap, r, r);
  k.velocity_b = Vec3(speed, 0, 0);
  double dissipated = 0, displacement = 0;
  bool first = true;
  const int steps = 2000;  // 0.1 mm of sliding: ~10x the elastic range
  for (int i = 0; i < steps; ++i) {
    const auto res = evaluate_contact<false, true>(k, s, tan_mu, 0, dt, first, h);
    first = false;
    displacement += speed * dt;
    dissipated += res.plastic_slide;
    const double elastic = s.shear * displacement;
    if (elastic < limit) {
      EXPECT_NEAR(-res.force_on_b.x(), elastic, 1e-9 * limit) << "step " << i;
    } else {
      EXPECT_NEAR(-res.force_on_b.x(), limit, 1e-12 * limit) << "step " << i;
    }
  }
  // Friction work: limit x slip distance, slip = total - elastic part.
  const double slip = displacement - limit / s.shear;
  EXPECT_NEAR(dissipated, limit * slip, 1e-3 * limit * slip);
}

TEST(ContactLaw, ElasticUnloadingAfterSlip) {
  const GrainMaterial m = paper_sm_material();
  const double r = 2e-3, overlap = 1e-5, dt = 1e-6;
  const ContactStiffness s = pair_stiffness(m, r, r);
  const double tan_mu = 0.3, limit = tan_mu * s.normal * overlap;
  ContactHistory h;
  ContactKinematics k = resting_contact(overlap, r, r);
  k.velocity_b = Vec3(5e-2, 0, 0);
  for (int i = 0; i < 2000; ++i) evaluate_contact<false, true>(k, s, tan_mu, 0, dt, i == 0, h);
  ASSERT_NEAR(h.shear_force.norm(), limit, 1e-12);
  // Reverse by a small increment: the force drops by Ks du, no dissipation.
  k.velocity_b = Vec3(-1e-3, 0, 0);
  const auto res = evaluate_contact<false, true>(k, s, tan_mu, 0, dt, false, h);
  EXPECT_NEAR(-res.force_on_b.x(), limit - s.shear * 1e-3 * dt, 1e-9 * limit);
  EXPECT_EQ(res.plastic_slide, 0.0);
}

TEST(ContactLaw, RollingMomentElasticBelowCapHeldAtCapBeyondWithWork) {
  const GrainMaterial m = paper_sm_material();
  const double ra = 2e-3, rb = 3e-3, overlap = 1e-5, dt = 1e-6, omega = 10.0;  // rad/s about x
  const ContactStiffness s = pair_stiffness(m, ra, rb);
  const double lever = m.rolling_limit_coefficient * 0.5 * (ra + rb);
  const double cap = lever * s.normal * overlap;
  ContactHistory h;
  ContactKinematics k = resting_contact(overlap, ra, rb);
  k.angular_velocity_b = Vec3(omega, 0, 0);
  // Roll without sliding at the contact point: give b the translation that
  // cancels the tangential velocity of its contact point.
  // (The contact point is at -lever_b n from the centre of b.)
  k.velocity_b = -k.angular_velocity_b.cross(-k.lever_b * k.normal);
  double rotation = 0, dissipated = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto res = evaluate_contact<true, true>(k, s, 0.3, lever, dt, i == 0, h);
    rotation += omega * dt;
    dissipated += res.plastic_roll;
    EXPECT_NEAR(res.plastic_slide, 0.0, 1e-18);
    const double elastic = s.rolling * rotation;
    if (elastic < cap)
      EXPECT_NEAR(-res.moment_on_b.x(), elastic, 1e-9 * cap);
    else
      EXPECT_NEAR(-res.moment_on_b.x(), cap, 1e-12 * cap);
  }
  const double plastic_rotation = rotation - cap / s.rolling;
  ASSERT_GT(plastic_rotation, 0);
  EXPECT_NEAR(dissipated, cap * plastic_rotation, 1e-3 * cap * plastic_rotation);
}

TEST(ContactLaw, StoredShearForceFollowsRotatingFrame) {
  // Rotate the normal by a small angle each step with no relative motion: the
  // stored shear force keeps its magnitude and stays tangent.
  const GrainMaterial m = paper_sm_material();
  const ContactStiffness s = pair_stiffness(m, 2e-3, 2e-3);
  ContactHistory h;
  h.shear_force = Vec3(0.5, 0, 0);
  h.normal = Vec3::UnitZ();
  h.normal_force = 1;
  ContactKinematics k = resting_contact(1e-5, 2e-3, 2e-3);
  for (int i = 1; i <= 100; ++i) {
    const double angle = 1e-3 * i;  // about y
    k.normal = Vec3(std::sin(angle), 0, std::cos(angle));
    evaluate_contact<false, false>(k, s, 10.0, 0, 1e-6, false, h);
    EXPECT_NEAR(h.shear_force.dot(k.normal), 0.0, 1e-14);
    EXPECT_NEAR(h.shear_force.norm(), 0.5, 1e-12);
  }
  // Tilted by 0.1 rad about y: the force turned with the frame.
  EXPECT_NEAR(h.shear_force.x(), 0.5 * std::cos(0.1), 1e-4);
  EXPECT_NEAR(h.shear_force.z(), -0.5 * std::sin(0.1), 1e-4);
}
