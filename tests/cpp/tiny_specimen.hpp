// tests/data/tiny.yaml's specimen for the loading tests: prepared once per
// test process (as `triax prepare` would), and its scene with a loading.
#pragma once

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

}  // namespace triax::testing
