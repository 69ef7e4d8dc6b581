// The step counts a run will take, known before it runs (`triax check
// --estimate`, python -m triaxdem.cost): the loading's time step and its
// steps against a real run of a small scene.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene/scene.hpp"
#include "scenes.hpp"
#include "triaxial/triaxial_driver.hpp"

using namespace triax;
using triax::testing::tiny_scene_head;

namespace {

// tests/data/tiny.yaml (about 200 spheres with contact moments), loaded with
// masses x 100 at safety 0.5 (a loading time step other than the preparation's).
std::string tiny_scene(const std::string& loading_extra) {
  return tiny_scene_head() +
         "loading: {speed_m_s: 0.2, target_strain: 0.03, density_scaling: 100, time_step_safety_factor: 0.5" +
         loading_extra +
         "}\n"
         "output: {interval_strain: 0.0005, snapshot_strains: [0, 0.02, 0.03]}\n";
}

struct Ran {
  double h0 = 0, dt_loading = 0;
  std::int64_t loading_steps = 0;
};

// Runs the scene; the platen gap and time step when the loading began, and its steps.
Ran run_it(const TriaxialScene& scene) {
  TriaxialDriver d(scene);
  d.start();
  while (d.stage() != TestStage::loading) d.advance(1);
  Ran r;
  r.h0 = d.platen_gap();
  r.dt_loading = d.simulation().time_step();
  const std::int64_t start = d.simulation().step_count();
  EXPECT_EQ(d.loading_start_step(), start);
  while (d.advance(1000)) {
  }
  r.loading_steps = d.simulation().step_count() - start;
  return r;
}

}  // namespace

TEST(RunEstimate, LoadingTimeStepAndStepsAreTheRunsExactly) {
  const TriaxialScene scene = parse_scene(tiny_scene(""), "tiny.yaml");
  // Before any step: the grid of the seed, then the loading's numerics.
  TriaxialDriver before(scene);
  before.start();
  const double dt_preparation = before.simulation().time_step();
  before.apply_loading_numerics();
  const Ran ran = run_it(scene);
  EXPECT_EQ(before.simulation().time_step(), ran.dt_loading);  // bit for bit
  EXPECT_NE(dt_preparation, ran.dt_loading);
  // The snapshot at the target strain holds the loading open for its fluctuation.
  EXPECT_EQ(TriaxialDriver::loading_step_estimate(scene, ran.h0, ran.dt_loading), ran.loading_steps);
  // From the target box edge instead of the prepared gap: within the gap's difference.
  const auto from_side = TriaxialDriver::loading_step_estimate(scene, scene.side_m, ran.dt_loading);
  EXPECT_NEAR(static_cast<double>(from_side), static_cast<double>(ran.loading_steps),
              0.15 * static_cast<double>(ran.loading_steps));
}

TEST(RunEstimate, UnloadReloadCycleWithinAFewSteps) {
  const TriaxialScene scene =
      parse_scene(tiny_scene(", unload_at_strain: 0.015, unload_by_strain: 0.005"), "cycle.yaml");
  const Ran ran = run_it(scene);
  const auto estimate = TriaxialDriver::loading_step_estimate(scene, ran.h0, ran.dt_loading);
  EXPECT_NEAR(static_cast<double>(estimate), static_cast<double>(ran.loading_steps), 3.0);
}

TEST(RunEstimate, CountsTheStrainPathAndTheSnapshotsFluctuations) {
  // Binary fractions, so that no strain's step is a rounding away from a whole number.
  TriaxialScene s = parse_scene("{}", "d.yaml");
  const double h0 = 1, dt = std::ldexp(1.0, -20);  // 2^20 steps per unit strain at 1 m/s
  s.loading_speed_m_s = 1;
  s.target_strain = 0.125;
  s.snapshot_strains = {};
  EXPECT_EQ(TriaxialDriver::loading_step_estimate(s, h0, dt), 131072);
  s.snapshot_strains = {0, 0.125};  // the last one's fluctuation: 50 steps more
  EXPECT_EQ(TriaxialDriver::loading_step_estimate(s, h0, dt), 131072 + 50);
  s.snapshot_strains = {0.25};  // never reached
  EXPECT_EQ(TriaxialDriver::loading_step_estimate(s, h0, dt), 131072);
  s.snapshot_strains = {};
  s.unload_at_strain = 0.0625;
  s.unload_by_strain = 0.03125;  // down and up again: 2 x 32768 steps more
  EXPECT_EQ(TriaxialDriver::loading_step_estimate(s, h0, dt), 131072 + 65536);
}
