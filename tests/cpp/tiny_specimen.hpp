// tests/data/tiny.yaml's specimen for the loading tests: prepared once per
// test process (as `triax prepare` would), and its scene with a loading.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "scene/scene.hpp"
#include "scenes.hpp"
#include "triaxial/triaxial_driver.hpp"

namespace triax::testing {

struct PreparedTiny {
  SimulationState sim;
  DriverState driver;
};

// About 200 spheres with moments, prepared frictionless; restore it with
// TriaxialDriver::restore_prepared (the loading keys do not shape it).
inline const PreparedTiny& prepared_tiny() {
  static const PreparedTiny p = [] {
    TriaxialDriver d(parse_scene(tiny_scene_head(), "tiny.yaml"));
    d.stop_after_preparation();
    d.start();
    while (d.advance(1000)) {
    }
    return PreparedTiny{d.simulation().save_state(), d.driver_state()};
  }();
  return p;
}

// The tiny scene loaded with masses x 100 and the keys in `loading`.
inline std::string tiny_scene_masses_x100(const std::string& loading) {
  return tiny_scene_head() + "loading: {density_scaling: 100, " + loading +
         "}\n"
         "output: {interval_strain: 0.0005, snapshot_strains: []}\n";
}

// A driver resumed from a state file ran to the end: its series must be
// the uninterrupted run's, row for row and bit for bit.
inline void expect_same_series(const TriaxialDriver& resumed, const TriaxialDriver& whole) {
  ASSERT_EQ(resumed.series().rows(), whole.series().rows());
  for (std::size_t c = 0; c < whole.series().columns().size(); ++c)
    EXPECT_EQ(resumed.series().columns()[c].values, whole.series().columns()[c].values)
        << whole.series().columns()[c].name;
}

}  // namespace triax::testing
