// The lateral stress servo of the loading (WallBox::control, ServoSettings):
// how closely it holds sigma_c while the specimen dilates, and that it is
// stable (no growing oscillation) at its most aggressive settings.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/result_file.hpp"
#include "io/state_file.hpp"
#include "scene/scene.hpp"
#include "scenes.hpp"
#include "tiny_specimen.hpp"
#include "triaxial/triaxial_driver.hpp"

using namespace triax;
using triax::testing::prepared_tiny;
using triax::testing::tiny_scene_head;

namespace {

constexpr double kSigmaC = 2e5;

std::string scene_text(const std::string& loading) {
  return tiny_scene_head() + "loading: {" + loading + "}\noutput: {interval_strain: 0.0005, snapshot_strains: []}\n";
}

// The worst |sigma_lateral - sigma_c| / sigma_c over the rows of the loading
// with eps1 > 0.5 %, each lateral stress the mean of two opposite walls (the
// "lateral stray" of python/triaxdem/summary.py).
double lateral_stray(const TriaxialDriver& d) {
  const auto column = [&](const char* name) -> const std::vector<double>& {
    for (const auto& c : d.series().columns())
      if (c.name == std::string(name)) return c.values;
    throw std::logic_error(name);
  };
  const auto &stage = column("stage"), &eps1 = column("eps1"), &s2 = column("sigma2"), &s3 = column("sigma3");
  double worst = 0;
  for (std::size_t r = 0; r < stage.size(); ++r)
    if (stage[r] == 2 && eps1[r] > 0.005)
      worst = std::max({worst, std::abs(s2[r] / kSigmaC - 1), std::abs(s3[r] / kSigmaC - 1)});
  return worst;
}

double load_and_measure(const std::string& loading) {
  TriaxialDriver d(parse_scene(scene_text(loading), "servo.yaml"));
  d.restore_prepared(prepared_tiny().sim, prepared_tiny().driver);
  while (d.advance(1000)) {
  }
  EXPECT_GE(d.eps1(), 0.02);
  return lateral_stray(d);
}

}  // namespace

// Loaded to 2 % at the inertial number of the scales (3.7e-3), at the time
// step's default safety factor 0.8, with real and with scaled masses (the
// same loading in time units sqrt(100) longer: the same bits), the default
// servo keeps each lateral stress within 0.5 % of sigma_c after 0.5 %
// strain (measured 0.03 %); the proportional servo alone lags the
// dilation (0.52 %).
TEST(Servo, HoldsTheLateralStressWithinHalfAPercentWhileTheSpecimenDilates) {
  const double real_masses = load_and_measure("speed_m_s: 0.2, target_strain: 0.02");
  const double scaled = load_and_measure("speed_m_s: 0.02, target_strain: 0.02, density_scaling: 100");
  const double proportional = load_and_measure("speed_m_s: 0.2, target_strain: 0.02, servo_feed_forward_crossings: 0");
  EXPECT_LT(real_masses, 0.005);
  EXPECT_LT(scaled, 0.005);
  EXPECT_LT(real_masses, proportional / 4) << "the feed-forward takes the lag away";
}

// A step of the lateral target (sigma_c to 1.1 sigma_c) on the specimen at
// rest, the platens held, at the servo's most aggressive settings: gain 1
// (the top of its range) and a feed-forward time shorter than its floor of
// 4 time steps; at the default safety factor with masses x 1000, and at
// safety factor 1.3. The error must die out: each window's largest error
// no larger than the one before, the last within 0.5 % of the new target.
TEST(Servo, AStepOfTheTargetDiesOutAtTheMostAggressiveSettings) {
  for (const std::string numerics : {"density_scaling: 1000", "time_step_safety_factor: 1.3"}) {
    SCOPED_TRACE(numerics);
    TriaxialDriver d(
        parse_scene(scene_text("speed_m_s: 1e-6, lateral_max_speed_m_s: 0.5, target_strain: 0.5, servo_gain: 1, "
                               "servo_feed_forward_crossings: 1e-9, " +
                               numerics),
                    "step.yaml"));
    d.restore_prepared(prepared_tiny().sim, prepared_tiny().driver);
    while (d.stage() != TestStage::loading) d.advance(1);
    d.advance(2000);  // settled under sigma_c with the loading's numerics
    WallBox& walls = d.simulation().walls;
    const double target = 1.1 * kSigmaC;
    for (int w = 0; w < 4; ++w) walls.wall[w].target_stress_Pa = target;
    // 8 windows of 500 steps (about 4 p-wave crossings each)
    double previous = 1e300, last = 0;
    for (int window = 0; window < 8; ++window) {
      double worst = 0;
      for (int n = 0; n < 500; ++n) {
        d.advance(1);
        for (int w = 0; w < 4; ++w) worst = std::max(worst, std::abs(walls.normal_stress(w) / target - 1));
      }
      if (window > 0) {
        EXPECT_LE(worst, std::max(1.05 * previous, 0.002)) << "window " << window;
      }
      std::printf("%s window %d: worst error %.4f %%\n", numerics.c_str(), window, 100 * worst);
      previous = worst;
      last = worst;
    }
    EXPECT_LT(last, 0.005);
  }
}

// The feed-forward speeds are state: a loading written to a state file half
// way and resumed from it gives the uninterrupted run's rows bit for bit; a
// state file without them (written before they existed) reads as zeros.
TEST(Servo, TheFeedForwardIsKeptInStateFiles) {
  const TriaxialScene scene = parse_scene(scene_text("speed_m_s: 0.2, target_strain: 0.01"), "servo.yaml");
  TriaxialDriver whole(scene);
  whole.restore_prepared(prepared_tiny().sim, prepared_tiny().driver);
  while (whole.advance(1000)) {
  }
  TriaxialDriver first(scene);
  first.restore_prepared(prepared_tiny().sim, prepared_tiny().driver);
  while (first.eps1() < 0.005) first.advance(1);
  double moving = 0;
  for (int w = 0; w < 4; ++w)
    moving = std::max(moving, std::abs(first.simulation().walls.wall[w].servo_feed_forward_m_s));
  EXPECT_GT(moving, 0);
  const std::string file = triax::testing::scratch_path("servo_state.h5").string();
  write_state_file(file, first, "checkpoint");
  const LoadedState st = read_state_file(file);
  for (int w = 0; w < kWallCount; ++w)
    EXPECT_EQ(st.simulation.walls[w].servo_feed_forward_m_s, first.simulation().walls.wall[w].servo_feed_forward_m_s);
  TriaxialDriver resumed(scene);
  resumed.restore(st.simulation, st.driver, st.series, st.snapshots);
  while (resumed.advance(1000)) {
  }
  triax::testing::expect_same_series(resumed, whole);
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = H5Gopen2(f, "state", H5P_DEFAULT);
    ASSERT_GE(H5Ldelete(g, "wall_servo_feed_forward", H5P_DEFAULT), 0);
    H5Gclose(g);
    H5Fclose(f);
  }
  const LoadedState old = read_state_file(file);
  for (int w = 0; w < kWallCount; ++w) EXPECT_EQ(old.simulation.walls[w].servo_feed_forward_m_s, 0.0);
  std::filesystem::remove(file);
}
