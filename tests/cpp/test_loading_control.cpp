// How the platens are driven during the loading (loading.control): at a
// constant speed (the paper's) or at a constant true strain rate (YADE's),
// and the inertial number the result reports for each.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene/scene.hpp"
#include "scenes.hpp"
#include "tiny_specimen.hpp"
#include "triaxial/triaxial_driver.hpp"

using namespace triax;
using triax::testing::tiny_scene_masses_x100;

namespace {

// Steps the driver to the start of the loading (the reference state taken).
void to_loading(TriaxialDriver& d) {
  d.start();
  while (d.stage() != TestStage::loading) d.advance(1);
}

}  // namespace

// h(t) = h0 exp(-rate t) over the whole loading: the platens close so that
// each step multiplies the gap by exp(-rate dt).
TEST(LoadingControl, AtAStrainRateTheHeightFollowsTheExponential) {
  const double rate = 12.0;  // 1/s: about tiny.yaml's 0.2 m/s on its 1.56 cm
  const TriaxialScene scene = parse_scene(
      tiny_scene_masses_x100("control: strain_rate, strain_rate_per_s: 12, target_strain: 0.03"), "rate.yaml");
  TriaxialDriver d(scene);
  to_loading(d);
  const double h0 = d.platen_gap(), t0 = d.simulation().time();
  double worst = 0;
  std::int64_t steps = 0;
  while (d.advance(1)) {
    const double t = d.simulation().time() - t0;
    worst = std::max(worst, std::abs(d.platen_gap() / (h0 * std::exp(-rate * t)) - 1));
    ++steps;
  }
  EXPECT_GE(d.eps1(), 0.03);
  EXPECT_GT(steps, 300);
  EXPECT_LT(worst, 1e-9) << "over " << steps << " steps";
  // Not the platen speed's path: at 5 m/s the loading would be over in a few dozen steps.
  EXPECT_NEAR(-std::log(1 - d.eps1()), rate * (d.simulation().time() - t0), 1e-9);
}

// The unload-reload cycle at a strain rate: down by unload_by at the same
// rate (each step multiplies the gap by exp(+rate dt)), then up to the target;
// the estimate of the loading's steps holds.
TEST(LoadingControl, AtAStrainRateTheUnloadReloadCycleRuns) {
  const TriaxialScene scene =
      parse_scene(tiny_scene_masses_x100("control: strain_rate, strain_rate_per_s: 12, target_strain: 0.02, "
                                         "unload_at_strain: 0.01, unload_by_strain: 0.004"),
                  "cycle.yaml");
  TriaxialDriver d(scene);
  to_loading(d);
  const double dt = d.simulation().time_step(), h0 = d.platen_gap();
  const std::int64_t start = d.simulation().step_count();
  const double shrink = std::exp(-12.0 * dt);
  double h = d.platen_gap(), lowest_after_peak = 1, peak = 0, worst = 0;
  int reversals = 0, last_direction = 1;
  while (d.advance(1)) {
    const double ratio = d.platen_gap() / h;
    const int direction = ratio < 1 ? 1 : -1;
    worst = std::max(worst, std::abs(ratio / (direction > 0 ? shrink : 1 / shrink) - 1));
    if (direction != last_direction) ++reversals;
    last_direction = direction;
    h = d.platen_gap();
    peak = std::max(peak, d.eps1());
    if (peak >= 0.01) lowest_after_peak = std::min(lowest_after_peak, d.eps1());
  }
  EXPECT_EQ(reversals, 2);  // down once, up once
  EXPECT_LT(worst, 1e-12);
  EXPECT_LE(lowest_after_peak, 0.006 + 1e-9);
  EXPECT_GT(lowest_after_peak, 0.006 - 2 * 12.0 * dt);  // within a step's strain of its turning point
  EXPECT_GE(d.eps1(), 0.02);
  const auto estimate = TriaxialDriver::loading_step_estimate(scene, h0, dt);
  EXPECT_NEAR(static_cast<double>(estimate), static_cast<double>(d.simulation().step_count() - start), 3.0);
}

// The inertial number I = rate d50 sqrt(rho f / sigma_c), with the rate from
// the platen gap at the start of the loading (not specimen.side_m: the
// prepared box is larger), or the strain rate itself.
TEST(LoadingControl, InertialNumberFromTheHeightAtTheStartOfLoading) {
  const double d50 = 0.5 * (0.00125 + 0.00375), rho_scaled = 2600 * 100.0, p = 2e5;
  {
    const TriaxialScene scene =
        parse_scene(tiny_scene_masses_x100("speed_m_s: 0.2, target_strain: 0.001"), "speed.yaml");
    TriaxialDriver d(scene);
    to_loading(d);
    const double h0 = d.platen_gap();
    EXPECT_GT(std::abs(h0 / scene.side_m - 1), 0.01);  // the case the old rule got wrong
    while (d.advance(1000)) {
    }
    EXPECT_NEAR(d.inertial_number(), 0.2 / h0 * d50 * std::sqrt(rho_scaled / p), 1e-12 * d.inertial_number());
  }
  {
    const TriaxialScene scene = parse_scene(
        tiny_scene_masses_x100("control: strain_rate, strain_rate_per_s: 7.5, target_strain: 0.001"), "rate.yaml");
    TriaxialDriver d(scene);
    to_loading(d);
    while (d.advance(1000)) {
    }
    EXPECT_NEAR(d.inertial_number(), 7.5 * d50 * std::sqrt(rho_scaled / p), 1e-12 * d.inertial_number());
  }
}

TEST(LoadingControl, TheStepEstimateAtAStrainRate) {
  // -ln(1 - eps1) advances by rate dt per step: eps1 = 1 - exp(-1/8) after 2^17 steps.
  TriaxialScene s = parse_scene("loading: {control: strain_rate, strain_rate_per_s: 1}", "r.yaml");
  const double dt = std::ldexp(1.0, -20);
  s.snapshot_strains = {};
  s.target_strain = -std::expm1(-0.125) - 1e-12;
  EXPECT_EQ(TriaxialDriver::loading_step_estimate(s, 123.0, dt), 131072);  // h0 does not matter
  s.unload_at_strain = -std::expm1(-0.0625) - 1e-12;
  s.unload_by_strain = s.unload_at_strain + std::expm1(-0.03125) - 1e-12;  // down to q = 1/32, a little below
  EXPECT_EQ(TriaxialDriver::loading_step_estimate(s, 123.0, dt), 131072 + 65536);
}
