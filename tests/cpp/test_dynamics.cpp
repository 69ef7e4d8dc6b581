// Whole-simulation physics: two-body collisions, energy balance, damping,
// momentum, and the determinism the solver promises.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenes.hpp"

using namespace triax;
using namespace triax::testing;

TEST(Collision, HeadOnDurationAndRestitutionMatchTheLinearSpring) {
  Simulation sim;
  sim.material = sand_with_moments();
  sim.material.contact_modulus_Pa = 1e8;
  sim.material.density_kg_m3 = 2600;
  const double r = 1e-3, v0 = 0.05;
  const double m_eff = 0.5 * 2600 * 4.0 / 3.0 * kPi * r * r * r;
  const double kn = pair_stiffness(sim.material, r, r).normal;
  const double duration = kPi * std::sqrt(m_eff / kn);
  const HeadOnImpact impact = head_on_impact(sim, r, 1e-6, v0, duration / 2000, 8000);
  std::printf("[ measured ] contact duration error %.3g, restitution error %.3g, worst energy error %.3g\n",
              impact.contact_time_s / duration - 1, impact.restitution - 1, impact.worst_energy_error);
  EXPECT_NEAR(impact.contact_time_s, duration, 0.01 * duration);
  EXPECT_NEAR(impact.restitution, 1.0, 1e-3);
  EXPECT_LT(impact.worst_energy_error, 1e-3);
  EXPECT_EQ(sim.ledger().plastic(), 0.0);
}

TEST(Collision, TangentialImpactSlidesAndDissipatesFrictionWork) {
  // An oblique impact with a large tangential speed slides over the whole
  // contact: the energy lost equals the friction work, kept in D_plastic.
  Simulation sim;
  sim.material = sand_with_moments();
  sim.material.rolling_stiffness_coefficient = 0;
  walls_far_away(sim);
  const double r = 1e-3;
  sim.spheres.add(Vec3(-r, -0.2 * r, 0), r, 2600);
  sim.spheres.add(Vec3(r, 0.2 * r, 0), r, 2600);
  sim.spheres.velocity[0] = Vec3(0.05, 0.2, 0);
  sim.spheres.velocity[1] = Vec3(-0.05, -0.2, 0);
  sim.settings.time_step_safety_factor = 0.05;
  sim.initialise();
  const double e0 = sim.kinetic_energy();
  sim.run_steps(20000);
  ASSERT_EQ(sim.contact_count(), 0u);
  const double lost = e0 - sim.kinetic_energy();
  EXPECT_GT(sim.ledger().plastic_slide, 0.01 * e0);
  EXPECT_NEAR(lost, sim.ledger().plastic_slide, 2e-3 * e0);
}

TEST(EnergyBalance, CompressedPackingClosesWithinOnePerMille) {
  Simulation sim = grid_packing();
  sim.initialise();
  compress_to_stress(sim, 2e5, 60000);  // dynamic compaction to 200 kPa
  // Jammed under the servo: a contact network carries the confining stress.
  ASSERT_GT(sim.contact_count(), sim.spheres.size() / 2);
  for (int w = 0; w < kWallCount; ++w) ASSERT_NEAR(sim.walls.normal_stress(w), 2e5, 0.05 * 2e5) << wall_name(w);
  const double w_servo = sim.ledger().boundary_work;
  compress(sim, 0.05, 20000);  // then squeezed at constant speed
  const EnergyLedger& l = sim.ledger();
  ASSERT_GT(l.boundary_work, 1.2 * w_servo);
  const EnergySnapshot e = sim.energy_state();
  const double closure = std::abs(ledger_closure_J(e, l));
  std::printf("[ measured ] energy closure |W - E| / W = %.3g (W = %.4g J)\n", closure / l.boundary_work,
              l.boundary_work);
  EXPECT_LT(closure, 1e-3 * l.boundary_work) << "W = " << l.boundary_work;
  EXPECT_GT(l.plastic_slide, 0.0);
  EXPECT_GT(l.plastic_roll, 0.0);
  EXPECT_GT(l.damping, 0.0);
}

TEST(Damping, RemovedEnergyEqualsDampingDissipation) {
  Simulation sim = grid_packing(11, 0.0);
  sim.material.friction_angle_deg = 0;  // elastic grains: only damping can dissipate
  sim.material.rolling_stiffness_coefficient = 0;
  sim.initialise();
  compress_to_stress(sim, 2e5, 60000);
  stop_walls(sim);
  random_velocities(sim, 0.05, 3);
  const double start = energy_total(sim);
  const double damping_before = sim.ledger().damping;
  ASSERT_EQ(damping_before, 0.0);  // alpha = 0 so far
  // alpha = 0: a dense packing under fixed walls keeps its energy.
  sim.run_steps(5000);
  EXPECT_NEAR(energy_total(sim), start, 1e-3 * start);
  EXPECT_EQ(sim.ledger().damping, 0.0);
  EXPECT_EQ(sim.ledger().plastic(), 0.0);
  // alpha = 0.2: what leaves the mechanical energy is D_damping.
  sim.settings.damping = 0.2;
  const double mechanical_before = sim.energy_state().elastic() + sim.energy_state().kinetic();
  sim.run_steps(5000);
  const double mechanical_after = sim.energy_state().elastic() + sim.energy_state().kinetic();
  const double removed = mechanical_before - mechanical_after;
  EXPECT_GT(removed, 0.1 * mechanical_before);
  EXPECT_NEAR(sim.ledger().damping, removed, 2e-3 * mechanical_before);
}

TEST(Momentum, WallFreeCloudConservesLinearMomentum) {
  Simulation sim = grid_packing(5, 0.0);
  walls_far_away(sim);
  // Squeeze the grid so that grains collide soon: spacing 10 mm -> 8 mm.
  for (auto& x : sim.spheres.position) x *= 0.8;
  random_velocities(sim, 0.3, 9);
  sim.initialise();
  auto momentum = [&] {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < sim.spheres.size(); ++i) p += sim.spheres.mass[i] * sim.spheres.velocity[i];
    return p;
  };
  double scale = 0;
  for (std::size_t i = 0; i < sim.spheres.size(); ++i) scale += sim.spheres.mass[i] * sim.spheres.velocity[i].norm();
  const Vec3 p0 = momentum();
  sim.run_steps(20000);
  ASSERT_GT(sim.ledger().plastic(), 0.0);  // collisions did happen
  EXPECT_LT((momentum() - p0).norm(), 1e-12 * scale);
}

namespace {
Simulation loaded_packing(double skin_fraction, int threads) {
  omp_set_num_threads(threads);
  Simulation sim = grid_packing(21);
  sim.settings.skin_m = skin_fraction * sim.spheres.min_radius();
  sim.settings.parallel_minimum = 0;  // every loop threaded, small as the scene is
  sim.initialise();
  compress(sim, 0.5, 15000);
  omp_set_num_threads(2);
  return sim;
}
void expect_bitwise_equal(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(a.spheres.position[i][k], b.spheres.position[i][k]) << "body " << i;
      ASSERT_EQ(a.spheres.angular_velocity[i][k], b.spheres.angular_velocity[i][k]) << "body " << i;
    }
  }
  EXPECT_EQ(a.ledger().boundary_work, b.ledger().boundary_work);
  EXPECT_EQ(a.ledger().plastic_slide, b.ledger().plastic_slide);
  EXPECT_EQ(a.ledger().damping, b.ledger().damping);
  EXPECT_EQ(a.energy_state().elastic_shear, b.energy_state().elastic_shear);
}
}  // namespace

TEST(Determinism, ResultsDoNotDependOnTheSkin) {
  const Simulation thin = loaded_packing(0.05, 2);
  const Simulation thick = loaded_packing(1.0, 2);
  EXPECT_GT(thin.neighbor_list().build_count(), 3 * thick.neighbor_list().build_count());
  expect_bitwise_equal(thin, thick);
}

TEST(Determinism, ResultsDoNotDependOnTheThreadCount) {
  expect_bitwise_equal(loaded_packing(0.5, 1), loaded_packing(0.5, 2));
}

TEST(Stability, TooLargeATimeStepStopsWithAMessageNamingStepAndBody) {
  Simulation sim = grid_packing();
  sim.settings.time_step_safety_factor = 5.0;  // far beyond the critical step
  sim.settings.stability_check_interval = 50;
  sim.initialise();
  try {
    compress(sim, 0.5, 200000);
    FAIL() << "an unstable run went on";
  } catch (const SimulationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unstable at step"), std::string::npos) << m;
    EXPECT_TRUE(m.find("bod") != std::string::npos || m.find("kinetic energy") != std::string::npos) << m;
  }
}

// The step rule (integration/time_step.hpp): dt = safety x sqrt(m / (z Kn)).
// For a body whose contacts number at most z, Gershgorin's bound on the
// stiffness over the masses gives w_max^2 <= 2 z Kn / m (neighbours move too),
// and the leapfrog is stable while w_max dt < 2: safety < sqrt(2) is stable
// for the normal springs. A chain of equal spheres between two walls (z = 2,
// the wall as stiff as a pair: Ec r), precompressed and shaken in its highest
// mode (w = 2 sqrt(Kn/m) sin(N pi / (2 (N + 1)))), sits right at that bound:
// it stays bounded just below sqrt(2) x 1.0028 (N = 20) and blows up just above.
namespace {
// The largest displacement of a sphere from its place at rest over the run,
// in units of the first 10 steps' (the shaking's amplitude); 1e300 when the
// solver's own instability check stops it.
double chain_amplitude_growth(double safety, std::int64_t steps) {
  Simulation sim;
  sim.material = sand_with_moments();
  sim.material.stiffness_ratio = 1e-3;  // the rotations' step far above the chain's
  sim.material.rolling_stiffness_coefficient = 0;
  sim.settings.damping = 0;
  sim.settings.coordination_bound = 2;
  sim.settings.time_step_safety_factor = safety;
  walls_far_away(sim);
  const int n = 20;
  const double r = 1e-3, overlap = 1e-5;  // the shaking (about 1e-7 m) never opens a contact
  for (int i = 0; i < n; ++i) sim.spheres.add(Vec3(i * (2 * r - overlap), 0, 0), r, 2600);
  sim.walls.wall[0].position_m = -r + overlap;
  sim.walls.wall[1].position_m = (n - 1) * (2 * r - overlap) + r - overlap;
  for (int i = 0; i < n; ++i) sim.spheres.velocity[i] = Vec3(i % 2 ? 0.03 : -0.03, 0, 0);
  sim.initialise();
  auto amplitude = [&] {
    double a = 0;
    for (int i = 0; i < n; ++i) a = std::max(a, std::abs(sim.spheres.position[i].x() - i * (2 * r - overlap)));
    return a;
  };
  double first = 0, worst = 0;
  try {
    for (std::int64_t s = 0; s < steps; ++s) {
      sim.run_steps(1);
      (s < 10 ? first : worst) = std::max(s < 10 ? first : worst, amplitude());
    }
  } catch (const SimulationError&) {
    return 1e300;
  }
  return worst / first;
}
}  // namespace

TEST(Stability, TheStepRuleIsStableBelowSqrtTwoOfItsEstimateAndNotAbove) {
  const double below = chain_amplitude_growth(1.38, 20000), above = chain_amplitude_growth(1.46, 2000);
  std::printf("[ measured ] highest-mode chain: amplitude up to %.3g x its start at safety 1.38, %.3g x at 1.46\n",
              below, above);
  EXPECT_LT(below, 10.0);
  EXPECT_GT(above, 1e3);
}

// A free sphere spinning at w about a fixed axis: with orientations tracked its
// quaternion turns by |w| t about that axis; with them off (the default: no
// physics needs a sphere's orientation) it stays at identity and the motion is
// the same bit for bit.
TEST(Orientation, TrackedOnlyWhenAskedAndNeverChangesTheMotion) {
  auto spinning = [](bool track) {
    Simulation sim;
    sim.material = sand_with_moments();
    walls_far_away(sim);
    sim.settings.damping = 0;
    sim.settings.time_step_s = 1e-5;
    sim.settings.track_sphere_orientation = track;
    sim.spheres.add(Vec3::Zero(), 1e-3, 2600);
    sim.spheres.angular_velocity[0] = Vec3(0, 0, 50.0);  // rad/s about z
    sim.spheres.velocity[0] = Vec3(0.01, 0, 0);
    sim.initialise();
    sim.run_steps(2000);  // 0.02 s: 1 rad
    return sim;
  };
  const Simulation on = spinning(true), off = spinning(false);
  const Quat expected(Eigen::AngleAxisd(1.0, Vec3::UnitZ()));
  EXPECT_NEAR(on.spheres.orientation[0].angularDistance(expected), 0.0, 1e-6);
  EXPECT_EQ(off.spheres.orientation[0].coeffs(), Quat::Identity().coeffs());
  EXPECT_EQ(on.spheres.position[0], off.spheres.position[0]);
  EXPECT_EQ(on.spheres.angular_velocity[0], off.spheres.angular_velocity[0]);
}

// A sphere striking the bottom wall obliquely, no damping. A smooth wall (the
// step's normal-only path) returns the normal velocity reversed and leaves the
// tangential one untouched; the general frictional law with a vanishing wall
// friction gives the same motion; a rough wall (30 deg) takes tangential speed.
TEST(WallContact, SmoothWallPathMatchesTheFrictionalLawAtZeroFriction) {
  auto bounce = [](double wall_friction_deg) {
    Simulation sim;
    sim.material = sand_with_moments();
    walls_far_away(sim);
    const double r = 1e-3;
    sim.walls.wall[static_cast<int>(WallId::z_min)].position_m = 0.0;
    sim.settings.damping = 0;
    sim.spheres.add(Vec3(0, 0, r + 1e-6), r, 2600);
    sim.spheres.velocity[0] = Vec3(0.02, 0, -0.05);
    const double kn = wall_stiffness(sim.material, r).normal;
    sim.settings.time_step_s = kPi * std::sqrt(sim.spheres.mass[0] / kn) / 500;
    sim.initialise();
    sim.set_wall_friction(static_cast<int>(WallId::z_min), wall_friction_deg);
    sim.run_steps(3000);
    return sim;
  };
  const Simulation smooth = bounce(0.0), nearly = bounce(1e-9), rough = bounce(30.0);
  EXPECT_NEAR(smooth.spheres.velocity[0].z(), 0.05, 1e-3 * 0.05);  // elastic, reversed
  EXPECT_DOUBLE_EQ(smooth.spheres.velocity[0].x(), 0.02);          // no tangential force at all
  // 1e-9 deg of friction may take at most tan(1e-9 deg) x |dv_n| = 1.7e-12 m/s.
  EXPECT_NEAR((smooth.spheres.velocity[0] - nearly.spheres.velocity[0]).norm(), 0.0, 1e-10);
  EXPECT_NEAR((smooth.spheres.position[0] - nearly.spheres.position[0]).norm(), 0.0, 1e-12);
  EXPECT_LT(rough.spheres.velocity[0].x(), 0.95 * 0.02);
}
