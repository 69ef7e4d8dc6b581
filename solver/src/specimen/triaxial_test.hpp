// The drained triaxial compression test of the paper (spec section 2):
//   stage 0  isotropic compression by six servo walls to sigma_c with the
//            preparation friction, until settled (the prepared specimen)
//   stage 1  friction set to the test value, settled again
//   stage 2  loading: top and bottom walls strain-controlled, the four
//            lateral walls servo-controlled to sigma_c, up to the target eps1
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../io/scene.hpp"
#include "../measurements/series_recorder.hpp"
#include "../simulation.hpp"
#include "grid_generator.hpp"

namespace triax {

enum class TestStage : int { compression = 0, friction_switch = 1, loading = 2, done = 3 };
inline const char* test_stage_name(TestStage s) {
  static const char* n[] = {"preparation", "friction switch", "loading", "done"};
  return n[static_cast<int>(s)];
}

// Bodies and contacts at one strain, for maps and pictures (figs. 5, 6, 8, 28).
struct Snapshot {
  double eps1 = 0, time = 0;
  std::int64_t step = 0;
  Vec3 box_min, box_max;
  std::vector<Vec3> position, velocity, angular_velocity;
  std::vector<Quat> orientation;
  std::vector<double> radius;
  std::vector<std::int64_t> cluster;         // per sphere: its cluster (clusters only)
  std::vector<std::int64_t> contact_bodies;  // pairs; wall w is -1 - w
  std::vector<Vec3> contact_normal_force, contact_shear_force, contact_point;
  // Displacement over the next `fluctuation_steps` steps minus the affine
  // displacement of the homogeneous box strain (fig. 8); empty until done.
  std::vector<Vec3> displacement_fluctuation;
  int fluctuation_steps = 0;
};

class TriaxialTest {
 public:
  explicit TriaxialTest(const TriaxialScene& scene);

  // Generate the grains on the grid and set up stage 0 (not needed after
  // restore()). With preparation.friction_search the preparation is run here,
  // once per trial friction of a Brent root search on e0(mu_prep) - target,
  // and the test continues from the trial that met the target.
  using Observer = std::function<void(const TriaxialTest&)>;
  // Where a search keeps its finished trials, so that a killed search
  // resumes without running them again (trials are deterministic).
  struct SearchJournal {
    std::function<std::optional<double>(double mu)> lookup;  // e0 of a finished trial
    std::function<void(double mu, double e0, const TriaxialTest& trial, bool best)> record;
    std::function<TriaxialTest(double mu)> load_best;  // the best trial, if it was recorded
    // Optional: a trial in progress, kept now and then so that a killed search
    // loses at most the last interval of a (possibly hours-long) trial.
    std::function<void(double mu, const TriaxialTest& trial)> checkpoint_trial;
    std::function<std::optional<TriaxialTest>(double mu)> resume_trial;
  };
  void generate(const Observer& observe = {}, const SearchJournal* journal = nullptr);

  // Advance by at most `max_steps`; returns false once the test is over.
  bool advance(std::int64_t max_steps);

  // Stop after stage 0 (for `triax prepare`).
  void stop_after_preparation() {
    stop_after_preparation_ = true;
    if (stage_ != TestStage::compression) stage_ = TestStage::done;  // the search prepared it already
  }

  TestStage stage() const { return stage_; }
  double eps1() const;
  double epsv() const;  // dilation positive
  double void_ratio() const;
  double void_ratio_interior() const;
  // Progress through the whole test in [0, 1] for the progress line.
  double progress() const;

  const Simulation& simulation() const { return sim_; }
  Simulation& simulation() { return sim_; }
  const SeriesRecorder& series() const { return series_; }
  const std::vector<Snapshot>& snapshots() const { return snapshots_; }
  const TriaxialScene& scene() const { return scene_; }
  const GridSpecimen& grid() const { return grid_; }
  double prepared_void_ratio() const { return prepared_void_ratio_; }
  // The void ratio the target means (interior or box), now.
  double targeted_void_ratio() const;
  double preparation_friction_deg() const { return preparation_friction_deg_; }
  // Trial frictions and the e0 they gave (empty without a search).
  std::pair<std::vector<double>, std::vector<double>> search_log() const { return {search_mu_, search_e_}; }
  double prepared_void_ratio_interior() const { return prepared_void_ratio_interior_; }
  double loading_start_void_ratio() const { return loading_void_ratio_; }
  std::int64_t loading_start_row() const { return loading_start_row_; }
  double inertial_number() const;

  // A checkpoint cannot hold a half-measured displacement fluctuation.
  bool checkpoint_safe() const { return fluctuation_end_step_ < 0; }

  // The scene of one search trial: a fixed preparation friction.
  TriaxialScene trial_scene(double mu) const {
    TriaxialScene s = scene_;
    s.preparation_friction_search = false;
    s.preparation_friction_deg = mu;
    return s;
  }

  // The driver's own state, for checkpoints.
  struct DriverState {
    int stage = 0;
    double height0 = 0, volume0 = 0, next_output = 0, strain_path = 0, last_eps1 = 0;
    double prepared_void_ratio = 0, prepared_void_ratio_interior = 0, loading_void_ratio = 0;
    std::int64_t loading_start_row = -1, next_snapshot = 0, settle_since_step = 0;
    double settle_anchor_time = -1, settle_anchor_void_ratio = 0;
    int settle_void_ratio_steady = 0;
    int unload_phase = 0;  // 0 before, 1 unloading, 2 reloading/after
    std::int64_t grain_count = 0, grid_cells = 0;
    double grid_spacing = 0;
    double preparation_friction_deg = 0;
    std::vector<double> search_mu, search_e;
  };
  DriverState driver_state() const;
  void restore(const SimulationState& sim_state, const DriverState& driver, const SeriesRecorder& series,
               const std::vector<Snapshot>& snapshots);
  // Start loading from a prepared specimen (stage 0 done elsewhere).
  void restore_prepared(const SimulationState& sim_state, const DriverState& driver);

 private:
  void configure_simulation();
  void declare_series();
  void record_row();
  bool settled();
  double wave_crossing_s() const;
  void enter_stage(TestStage stage);            // sets the stage and its damping
  double stage_damping(TestStage stage) const;  // alpha of each stage (preparation, numerics, loading keys)
  void begin_loading();
  void take_snapshot();
  void finish_fluctuation(Snapshot& s);
  void set_platen_speed(double shortening_speed);
  double lateral_speed_cap() const;

  void search_preparation_friction(const Observer& observe, const SearchJournal* journal);

  TriaxialScene scene_;
  Simulation sim_;
  double preparation_friction_deg_ = 0;
  std::vector<double> search_mu_, search_e_;
  GridSpecimen grid_;
  SeriesRecorder series_;
  std::vector<Snapshot> snapshots_;
  TestStage stage_ = TestStage::compression;
  bool stop_after_preparation_ = false;
  double height0_ = 0, volume0_ = 0;
  double next_output_ = 0;  // time (preparation) or strain path (loading)
  double strain_path_ = 0;  // accumulated |d eps1| during loading
  double last_eps1_ = 0;
  double prepared_void_ratio_ = 0, prepared_void_ratio_interior_ = 0, loading_void_ratio_ = 0;
  std::int64_t loading_start_row_ = -1;
  std::size_t next_snapshot_ = 0;
  std::int64_t settle_since_step_ = 0;
  // Void-ratio steadiness window of the settle rule (see settled()).
  double settle_anchor_time_ = -1, settle_anchor_void_ratio_ = 0;
  bool settle_void_ratio_steady_ = false;
  int unload_phase_ = 0;
  // pending fluctuation measurement
  std::vector<Vec3> fluctuation_start_;
  Vec3 fluctuation_box_min_, fluctuation_box_max_;
  std::int64_t fluctuation_end_step_ = -1;
};

}  // namespace triax
