// Small scenes shared by the tests.
#pragma once

#include <gsl/gsl_rng.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "bodies/cluster_shape.hpp"
#include "preparation/grid_generator.hpp"
#include "simulation/simulation.hpp"

namespace triax::testing {

// A path of this test process's own in the temporary directory: two test
// runs at once (ctest -j, or a second checkout's) never share a file.
inline std::filesystem::path scratch_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("triax_test_" + std::to_string(getpid()) + "_" + name);
}

// The index of a shape of the library by its name ("C6", "a".."i"), for
// Simulation::add_cluster; throws SceneError on an unknown name.
inline int shape_index(const std::string& name) {
  const auto& shapes = ShapeLibrary::instance().shapes();
  const ClusterShape& s = ShapeLibrary::instance().shape(name);
  for (std::size_t k = 0; k < shapes.size(); ++k)
    if (&shapes[k] == &s) return static_cast<int>(k);
  return -1;
}

inline void walls_far_away(Simulation& sim) {
  for (int w = 0; w < kWallCount; ++w) {
    sim.walls.wall[w].position_m = wall_is_min(w) ? -10.0 : 10.0;
    sim.walls.wall[w].control = WallControl::fixed;
  }
}

// The first lines of tests/data/tiny.yaml as scene text (a 1.5 cm cube of
// 1.25-3.75 mm spheres with moments, prepared frictionless without a search):
// scenes for the whole driver add their numerics, loading and output.
inline std::string tiny_scene_head() {
  return "seed: 5\n"
         "material: {contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 18,\n"
         "           rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4}\n"
         "specimen: {side_m: 0.015, d_min_m: 0.00125, d_max_m: 0.00375, void_ratio: 0.53}\n"
         "preparation: {friction_angle_deg: 0, friction_search: false, wall_speed_m_s: 1.0,\n"
         "              settle_kinetic_ratio: 1.0e-2}\n";
}

inline GrainMaterial sand_with_moments() {
  GrainMaterial m;
  m.contact_modulus_Pa = 3e8;
  m.stiffness_ratio = 0.3;
  m.friction_angle_deg = 18;
  m.rolling_stiffness_coefficient = 0.7;
  m.rolling_limit_coefficient = 0.4;
  m.density_kg_m3 = 2600;
  return m;
}

// Two spheres of radii ra (body 0, at the origin) and rb (body 1, above it
// on z) that overlap by `overlap_m`, set up in `sim` with its walls far
// away and b already turning at `spin_rad_s` about x (the energy the scene
// starts with). The rolling tests hold them there step by step with
// step_held_pair, so the contact loop sees a still contact frame and a
// constant relative rotation rate.
inline void place_held_pair(Simulation& sim, double ra, double rb, double overlap_m, double spin_rad_s) {
  walls_far_away(sim);
  sim.spheres.add(Vec3::Zero(), ra, sim.material.density_kg_m3);
  sim.spheres.add(Vec3(0, 0, ra + rb - overlap_m), rb, sim.material.density_kg_m3);
  sim.spheres.angular_velocity[1] = Vec3(spin_rad_s, 0, 0);
}

// One step of the held pair: both put back where place_held_pair put them,
// at rest, b turning at `spin_rad_s` about x.
inline void step_held_pair(Simulation& sim, double ra, double rb, double overlap_m, double spin_rad_s) {
  sim.spheres.position[0] = Vec3::Zero();
  sim.spheres.position[1] = Vec3(0, 0, ra + rb - overlap_m);
  sim.spheres.velocity[0] = sim.spheres.velocity[1] = Vec3::Zero();
  sim.spheres.angular_velocity[0] = Vec3::Zero();
  sim.spheres.angular_velocity[1] = Vec3(spin_rad_s, 0, 0);
  sim.step();
}

// About 270 grains of 2.5-7.5 mm on an 8 mm grid, walls on the grid box.
inline Simulation grid_packing(std::uint64_t seed = 7, double damping = 0.08) {
  Simulation sim;
  sim.material = sand_with_moments();
  sim.settings.damping = damping;
  generate_grid_specimen(sim, Grading{}, {}, 270 * 8.18e-8, 0.008, seed);
  return sim;
}

// Move all six walls inward at `speed` for `steps` steps.
inline void compress(Simulation& sim, double speed, std::int64_t steps) {
  for (int w = 0; w < kWallCount; ++w) {
    sim.walls.wall[w].control = WallControl::velocity;
    sim.walls.wall[w].velocity_m_s = WallBox::inward_sign(w) * speed;
  }
  sim.run_steps(steps);
}

// Servo all six walls to an isotropic stress for `steps` steps.
inline void compress_to_stress(Simulation& sim, double stress_Pa, std::int64_t steps) {
  sim.walls.servo.max_speed_m_s = 0.5;
  for (auto& w : sim.walls.wall) {
    w.control = WallControl::stress;
    w.target_stress_Pa = stress_Pa;
  }
  sim.run_steps(steps);
}

inline void stop_walls(Simulation& sim) {
  for (auto& w : sim.walls.wall) {
    w.control = WallControl::fixed;
    w.velocity_m_s = 0;
  }
}

inline void random_velocities(Simulation& sim, double speed, unsigned long seed) {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  for (std::size_t i = 0; i < sim.spheres.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      sim.spheres.velocity[i][k] = speed * (2 * gsl_rng_uniform(rng) - 1);
      sim.spheres.angular_velocity[i][k] = speed / sim.spheres.radius[i] * (2 * gsl_rng_uniform(rng) - 1);
    }
  gsl_rng_free(rng);
}

inline double energy_total(const Simulation& sim) {
  const EnergySnapshot e = sim.energy_state();
  return e.elastic() + e.kinetic() + sim.ledger().plastic() + sim.ledger().damping;
}

// One touching contact at rest along +z (the contact-law tests' kinematics).
inline ContactKinematics resting_contact(double overlap, double ra, double rb) {
  ContactKinematics k;
  k.normal = Vec3::UnitZ();
  k.overlap = overlap;
  k.lever_a = ra - 0.5 * overlap;
  k.lever_b = rb - 0.5 * overlap;
  k.velocity_a = k.velocity_b = k.angular_velocity_a = k.angular_velocity_b = Vec3::Zero();
  return k;
}

// Two equal spheres of radius r, gap 2 `gap` apart, approaching each other
// at v0 each along x, stepped at `dt` for `steps` steps: how long they
// touched, the restitution and the worst relative energy error on the way.
struct HeadOnImpact {
  double contact_time_s, restitution, worst_energy_error;
};
inline HeadOnImpact head_on_impact(Simulation& sim, double r, double gap, double v0, double dt, int steps) {
  walls_far_away(sim);
  sim.spheres.add(Vec3(-r - gap, 0, 0), r, sim.material.density_kg_m3);
  sim.spheres.add(Vec3(r + gap, 0, 0), r, sim.material.density_kg_m3);
  sim.spheres.velocity[0] = Vec3(v0, 0, 0);
  sim.spheres.velocity[1] = Vec3(-v0, 0, 0);
  sim.settings.time_step_s = dt;
  sim.initialise();
  const double e0 = sim.kinetic_energy();
  int contact_steps = 0;
  double worst = 0;
  for (int i = 0; i < steps; ++i) {
    sim.step();
    contact_steps += static_cast<int>(sim.contact_count());
    worst = std::max(worst, std::abs(energy_total(sim) - e0) / e0);
  }
  return {contact_steps * sim.time_step(), (sim.spheres.velocity[1].x() - sim.spheres.velocity[0].x()) / (2 * v0),
          worst};
}

}  // namespace triax::testing
