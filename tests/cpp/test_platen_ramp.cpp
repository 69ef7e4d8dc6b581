// loading.platen_ramp_strain: the platens start from rest and accelerate
// uniformly to the loading's speed (or rate) over the ramp's strain, instead
// of starting at full speed (the paper's, and the default).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "io/state_file.hpp"
#include "scene/scene.hpp"
#include "scenes.hpp"
#include "tiny_specimen.hpp"
#include "triaxial/triaxial_driver.hpp"

using namespace triax;
using namespace triax::testing;

namespace {

// From the prepared specimen to the start of the loading (the reference state taken).
void to_loading(TriaxialDriver& d) {
  d.restore_prepared(prepared_tiny().sim, prepared_tiny().driver);
  while (d.stage() != TestStage::loading) d.advance(1);
}

// The top platen's speed for the next step (it moves at half the shortening speed).
double shortening_speed(const TriaxialDriver& d) {
  return -2 * d.simulation().walls.wall[wall_index(WallId::z_max)].velocity_m_s;
}

}  // namespace

// At a platen speed v0 with a ramp of eps_r: the n-th step's speed is
// v0 (n - 1/2) dt / T with T = 2 eps_r h0 / v0, then v0; the ramp ends at
// eps1 = eps_r (uniform acceleration covers half the distance full speed
// would in its time), and the step estimate counts the ramp's extra T / 2.
TEST(PlatenRamp, TheSpeedRisesUniformlyFromRestOverTheRampStrain) {
  const double v0 = 0.2, ramp = 0.004;
  const TriaxialScene scene = parse_scene(
      tiny_scene_masses_x100("speed_m_s: 0.2, platen_ramp_strain: 0.004, target_strain: 0.01"), "ramp.yaml");
  TriaxialDriver d(scene);
  to_loading(d);
  const double h0 = d.platen_gap(), dt = d.simulation().time_step();
  const double ramp_time = 2 * ramp * h0 / v0;
  const std::int64_t start = d.simulation().step_count();
  double worst = 0, eps1_at_ramp_end = -1;
  std::int64_t n = 1;  // the step about to be taken
  for (;; ++n) {
    const double expected = v0 * std::min(1.0, (n - 0.5) * dt / ramp_time);
    worst = std::max(worst, std::abs(shortening_speed(d) - expected) / v0);
    if (eps1_at_ramp_end < 0 && (n - 0.5) * dt >= ramp_time) eps1_at_ramp_end = d.eps1();
    if (!d.advance(1)) break;
  }
  const std::int64_t ramp_steps = static_cast<std::int64_t>(ramp_time / dt);
  EXPECT_GT(ramp_steps, 100) << "the ramp spans many steps";
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(shortening_speed(d), v0, 1e-15);  // full speed after the ramp
  EXPECT_NEAR(eps1_at_ramp_end, ramp, 2 * v0 * dt / h0);
  EXPECT_GE(d.eps1(), 0.01);
  // Twice the ramp's time at full speed would reach 2 eps_r: it takes T / 2 more.
  const std::int64_t taken = d.simulation().step_count() - start;
  EXPECT_NEAR(static_cast<double>(TriaxialDriver::loading_step_estimate(scene, h0, dt)), static_cast<double>(taken),
              2.0);
  const TriaxialScene flat = parse_scene(tiny_scene_masses_x100("speed_m_s: 0.2, target_strain: 0.01"), "flat.yaml");
  EXPECT_NEAR(static_cast<double>(taken - TriaxialDriver::loading_step_estimate(flat, h0, dt)), 0.5 * ramp_time / dt,
              2.0);
}

// At a strain rate the ramp scales the rate: each step multiplies the gap by
// exp(-rate f dt) with f the ramp's fraction at mid-step.
TEST(PlatenRamp, AtAStrainRateTheRateRisesUniformly) {
  const double rate = 12.0, ramp = 0.003;
  const TriaxialScene scene =
      parse_scene(tiny_scene_masses_x100(
                      "control: strain_rate, strain_rate_per_s: 12, platen_ramp_strain: 0.003, target_strain: 0.006"),
                  "rate.yaml");
  TriaxialDriver d(scene);
  to_loading(d);
  const double dt = d.simulation().time_step(), ramp_time = 2 * ramp / rate;
  double h = d.platen_gap(), worst = 0;
  for (std::int64_t n = 1; d.advance(1); ++n) {
    const double f = std::min(1.0, (n - 0.5) * dt / ramp_time);
    worst = std::max(worst, std::abs(std::log(h / d.platen_gap()) / (rate * dt) - f));
    h = d.platen_gap();
  }
  EXPECT_LT(worst, 1e-7);  // the log of a gap ratio near 1: rounding of the gaps
  EXPECT_GE(d.eps1(), 0.006);
}

// The ramp's clock is the loading's start step, which a state file holds in
// its series: a loading stopped half way up the ramp and resumed gives the
// uninterrupted run's rows bit for bit.
TEST(PlatenRamp, AResumedRampGivesTheUninterruptedRows) {
  const TriaxialScene scene = parse_scene(
      tiny_scene_masses_x100("speed_m_s: 0.2, platen_ramp_strain: 0.004, target_strain: 0.006"), "ramp.yaml");
  TriaxialDriver whole(scene);
  to_loading(whole);
  TriaxialDriver first(scene);
  to_loading(first);
  while (whole.advance(1000)) {
  }
  while (first.eps1() < 0.001) first.advance(1);
  EXPECT_LT(shortening_speed(first), 0.2 * 0.9) << "still on the ramp";
  const std::string file = triax::testing::scratch_path("ramp_state.h5").string();
  write_state_file(file, first, "checkpoint");
  const LoadedState st = read_state_file(file);
  std::filesystem::remove(file);
  TriaxialDriver resumed(scene);
  resumed.restore(st.simulation, st.driver, st.series, st.snapshots);
  while (resumed.advance(1000)) {
  }
  expect_same_series(resumed, whole);
}

TEST(PlatenRamp, OffByDefaultAndRefusedPastTheTargetOrTheCycle) {
  EXPECT_EQ(parse_scene("{}", "s.yaml").platen_ramp_strain, 0.0);
  for (const std::string& bad : {std::string("loading: {platen_ramp_strain: 0.3}"),
                                 std::string("loading: {platen_ramp_strain: 0.01, unload_at_strain: 0.005}")}) {
    try {
      parse_scene(bad, "s.yaml");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("loading.platen_ramp_strain"), std::string::npos) << e.what();
    }
  }
}
