// Rigid clusters as bodies: free rotation with a full inertia tensor,
// collisions between clusters, no contacts inside a cluster, state restore.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "scenes.hpp"
#include "simulation/simulation.hpp"

namespace triax {
namespace {

// The first library shape with three clearly distinct principal moments.
int asymmetric_shape() {
  const auto& shapes = ShapeLibrary::instance().shapes();
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Vec3 m = shapes[k].mass().principal_moments;
    if (m[1] - m[0] > 0.05 * m[2] && m[2] - m[1] > 0.05 * m[2]) return static_cast<int>(k);
  }
  return -1;
}

using testing::shape_index;

Simulation empty_scene(double damping = 0.0) {
  Simulation sim;
  sim.material = testing::sand_with_moments();
  sim.material.rolling_stiffness_coefficient = 0;  // model 1: no contact moments
  sim.material.rolling_limit_coefficient = 0;
  sim.settings.damping = damping;
  testing::walls_far_away(sim);
  return sim;
}

double rotational_energy(const Simulation& sim, std::size_t c) {
  const ClusterStore& k = sim.clusters;
  const Vec3 w =
      ClusterStore::angular_velocity(k.orientation[c], k.inverse_principal_inertia[c], k.angular_momentum[c]);
  return 0.5 * k.angular_momentum[c].dot(w);
}

TEST(ClusterRotation, TorqueFreeAsymmetricClusterKeepsAngularMomentumAndEnergy) {
  const int shape = asymmetric_shape();
  ASSERT_GE(shape, 0) << "the library has no shape with three distinct principal moments";
  Simulation sim = empty_scene();
  const Quat q0 = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  sim.add_cluster(shape, 0.005, Vec3::Zero(), q0);
  // A spin near no principal axis: the body tumbles (the angular velocity
  // wanders in the body frame), so the test exercises the full tensor.
  const Vec3 L0 = sim.clusters.orientation[0] * (sim.clusters.principal_inertia[0].cwiseProduct(Vec3(40, 25, 60)));
  sim.clusters.angular_momentum[0] = L0;
  sim.settings.time_step_s = 2e-5;
  sim.initialise();
  const double e0 = rotational_energy(sim, 0);
  const double period = 2 * kPi / 60.0;
  const auto steps = static_cast<std::int64_t>(30 * period / sim.time_step());  // 30 periods
  double worst = 0;
  Vec3 body_w_min = Vec3::Constant(1e300), body_w_max = Vec3::Constant(-1e300);
  for (std::int64_t n = 0; n < steps; ++n) {
    sim.step();
    worst = std::max(worst, std::abs(rotational_energy(sim, 0) / e0 - 1));
    const Vec3 wb = sim.clusters.inverse_principal_inertia[0].cwiseProduct(sim.clusters.orientation[0].conjugate() *
                                                                           sim.clusters.angular_momentum[0]);
    body_w_min = body_w_min.cwiseMin(wb);
    body_w_max = body_w_max.cwiseMax(wb);
  }
  EXPECT_LT((sim.clusters.angular_momentum[0] - L0).norm(), 1e-12 * L0.norm());
  EXPECT_LT(worst, 1e-5) << "rotational energy drift over 30 periods";
  // It did tumble: the body-frame angular velocity changed by a lot.
  EXPECT_GT((body_w_max - body_w_min).maxCoeff(), 5.0);
  // The members follow the body rigidly.
  const Vec3 x0 = sim.spheres.position[sim.clusters.member_begin[0]];
  const Vec3 expect = sim.clusters.position[0] + sim.clusters.orientation[0] * sim.clusters.member_offset[0];
  EXPECT_LT((x0 - expect).norm(), 1e-15);
  // The solver's own kinetic energy agrees with 1/2 L . w.
  EXPECT_NEAR(sim.energy_state().kinetic_rot / e0, 1.0, 1e-4);
}

// Steady spin about the axis of the largest moment (stable): the orientation
// after n steps is the exact rotation by w t. Two step sizes: 1e-3 rad per
// step takes the series branch of the step rotation, 2e-2 rad its sin/cos one.
void expect_steady_spin(double time_step_s, std::int64_t steps) {
  const int shape = asymmetric_shape();
  ASSERT_GE(shape, 0);
  Simulation sim = empty_scene();
  sim.add_cluster(shape, 0.005, Vec3::Zero(), Quat::Identity());
  const Vec3 w0(0, 0, 50);
  sim.clusters.angular_momentum[0] = sim.clusters.principal_inertia[0].cwiseProduct(w0);
  sim.settings.time_step_s = time_step_s;
  sim.initialise();
  sim.run_steps(steps);
  const Quat expect(Eigen::AngleAxisd(50 * sim.time(), Vec3::UnitZ()));
  EXPECT_LT(sim.clusters.orientation[0].angularDistance(expect), 1e-9 * 50 * sim.time()) << "dt " << time_step_s;
  const Vec3 x0 = sim.spheres.position[sim.clusters.member_begin[0]];
  EXPECT_LT((x0 - expect * sim.clusters.member_offset[0]).norm(), 1e-12) << "dt " << time_step_s;
}

TEST(ClusterRotation, SpinAboutAPrincipalAxisIsSteady) {
  expect_steady_spin(2e-5, 20000);  // 20 rad in steps of 1e-3 rad
  expect_steady_spin(4e-4, 1000);   // 20 rad in steps of 2e-2 rad
}

TEST(ClusterContacts, MembersOfOneClusterNeverTouchEachOther) {
  Simulation sim = empty_scene();
  sim.add_cluster(shape_index("C6"), 0.005, Vec3::Zero(), Quat::Identity());
  sim.initialise();
  sim.step();
  EXPECT_EQ(sim.pair_contacts().size(), 0u);  // the six members overlap, yet no pair is a candidate
  EXPECT_EQ(sim.contact_count(), 0u);
  EXPECT_EQ(sim.grain_count(), 1u);
  EXPECT_NEAR(sim.solid_volume(), ShapeLibrary::instance().shape("C6").mass().volume * std::pow(0.005, 3), 1e-15);
}

// Two C6 clusters thrown at each other off-centre: they spin up, exchange
// momentum and separate; frictional, undamped, so the ledger must close.
Simulation colliding_pair(double friction_deg) {
  Simulation sim = empty_scene();
  sim.material.friction_angle_deg = friction_deg;
  const int c6 = shape_index("C6");
  sim.add_cluster(c6, 0.005, Vec3(-0.0035, 0.0008, 0), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())));
  sim.add_cluster(c6, 0.005, Vec3(0.0035, -0.0008, 0.0003), Quat(Eigen::AngleAxisd(1.1, Vec3(1, 1, 0).normalized())));
  sim.clusters.velocity[0] = Vec3(0.5, 0, 0);
  sim.clusters.velocity[1] = Vec3(-0.5, 0.1, 0);
  sim.initialise();
  return sim;
}

Vec3 momentum(const Simulation& sim) {
  Vec3 p = Vec3::Zero();
  for (std::size_t c = 0; c < sim.clusters.size(); ++c) p += sim.clusters.mass[c] * sim.clusters.velocity[c];
  return p;
}

TEST(ClusterCollision, ConservesMomentumAndClosesTheEnergyLedger) {
  Simulation sim = colliding_pair(18.0);
  const Vec3 p0 = momentum(sim);
  const double e0 = testing::energy_total(sim);
  int steps_in_contact = 0;
  for (int n = 0; n < 40000; ++n) {
    sim.step();
    steps_in_contact += sim.contact_count() > 0;
  }
  ASSERT_GT(steps_in_contact, 0) << "the clusters never met";
  EXPECT_EQ(sim.contact_count(), 0u) << "the clusters should have separated";
  EXPECT_LT((momentum(sim) - p0).norm(), 1e-12 * p0.norm() + 1e-15);
  // A 1 m/s impact with friction, 29 steps in contact at the default step:
  // closure 2.0e-3 of the kinetic energy (4.6e-4 at the cruder cluster step
  // before 2026-12-24, 42 steps in contact; 2.1e-3 at 1.2x the step). The
  // run's health check stops at 5e-3.
  const double closure = std::abs(testing::energy_total(sim) - e0) / e0;
  std::printf("[ measured ] impact: %d steps in contact, energy closure %.3g of the kinetic energy\n", steps_in_contact,
              closure);
  EXPECT_LT(closure, 2.5e-3);
  // Contact at an offset spins the clusters up.
  EXPECT_GT(sim.energy_state().kinetic_rot, 1e-3 * e0);
}

TEST(ClusterState, RestoreContinuesBitForBit) {
  Simulation a = colliding_pair(18.0);
  int guard = 0;
  while (a.contact_count() == 0 && ++guard < 100000) a.step();  // save in the middle of the contact
  ASSERT_GT(a.contact_count(), 0u);
  a.run_steps(3);
  const SimulationState st = a.save_state();
  Simulation b = empty_scene();
  b.material.friction_angle_deg = 18.0;
  b.restore_state(st);
  a.run_steps(200);
  b.run_steps(200);
  for (std::size_t c = 0; c < a.clusters.size(); ++c) {
    EXPECT_EQ(a.clusters.position[c], b.clusters.position[c]);
    EXPECT_EQ(a.clusters.angular_momentum[c], b.clusters.angular_momentum[c]);
  }
  for (std::size_t i = 0; i < a.spheres.size(); ++i) EXPECT_EQ(a.spheres.position[i], b.spheres.position[i]);
}

TEST(ClusterState, ResultsDoNotDependOnTheThreadCount) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Simulation sim = colliding_pair(18.0);
    sim.settings.parallel_minimum = 0;
    sim.run_steps(8000);
    omp_set_num_threads(2);
    return sim;
  };
  const Simulation one = run(1), two = run(2);
  ASSERT_GT(one.ledger().plastic_slide, 0.0);  // they did collide and slide
  for (std::size_t c = 0; c < one.clusters.size(); ++c) {
    EXPECT_EQ(one.clusters.position[c], two.clusters.position[c]);
    EXPECT_EQ(one.clusters.angular_momentum[c], two.clusters.angular_momentum[c]);
  }
  EXPECT_EQ(one.ledger().damping, two.ledger().damping);
}

}  // namespace
}  // namespace triax
