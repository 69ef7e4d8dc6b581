// The drained triaxial compression test of the paper (spec section 2):
//   stage 0  isotropic compression by six servo walls to sigma_c with the
//            preparation friction, until settled (the prepared specimen)
//   stage 1  friction set to the test value, settled again
//   seating  (membranes only) the lateral walls hand sigma_c over to the
//            membranes, which settle onto the specimen, platens held
//   stage 2  loading: top and bottom walls strain-controlled, the four
//            lateral walls servo-controlled to sigma_c, up to the target eps1
// Each stage is one entry of a table (triaxial_driver.cpp, stage_rules()):
// what entering it does, what follows every step, when it is over and which
// stage comes next. The columns of /series are one table too
// (series_columns()): name, unit and the value, side by side.
#pragma once

#include <cstdint>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "../boundaries/membranes.hpp"
#include "../measurements/series_recorder.hpp"
#include "../preparation/grid_generator.hpp"
#include "../scene/scene.hpp"
#include "../simulation/simulation.hpp"

namespace triax {

// seating: the membranes' (walls.lateral: membranes), between the friction
// switch and the loading. Numbered after done: files and the /series column
// `stage` record it as the loading (2) it opens, the membranes' own seating
// flag telling the two apart (stage_number()).
enum class TestStage : int { compression = 0, friction_switch = 1, loading = 2, done = 3, seating = 4 };
const char* test_stage_name(TestStage s);

// Bodies and contacts at one strain, for maps and pictures (figs. 5, 6, 8, 28).
struct Snapshot {
  double eps1 = 0, time = 0;
  std::int64_t step = 0;
  Vec3 box_min, box_max;
  std::vector<Vec3> position, velocity, angular_velocity;
  std::vector<Quat> orientation;
  std::vector<double> radius;
  std::vector<std::int64_t> cluster;  // per sphere: its cluster (clusters only)
  // Each boundary's own datasets after the wall box's (the membranes: their
  // spheres' centres, each one's face 0 x_min, 1 x_max, 2 y_min, 3 y_max,
  // the triangles of the grids and the common radius).
  std::vector<BoundarySnapshot> boundaries;
  std::vector<std::int64_t> contact_bodies;  // pairs; wall w is -1 - w
  std::vector<Vec3> contact_normal_force, contact_shear_force, contact_point;
  // Displacement over the next `fluctuation_steps` steps minus the affine
  // displacement of the homogeneous box strain (fig. 8); empty until done.
  std::vector<Vec3> displacement_fluctuation;
  int fluctuation_steps = 0;
};

// The trial frictions of a preparation search and the e0 each gave.
struct SearchLog {
  std::vector<double> friction_deg, void_ratio;
  // Steps each trial took (a cost: the discarded trials are not in the
  // run's step count); -1 where unknown (a journal written before it).
  std::vector<double> steps;
};

// The driver's own state, for state files (checkpoints, specimens, search
// trials): one HDF5 attribute per field of /driver, named as in fields().
struct DriverState {
  struct Scalars {
    std::int64_t stage = 0;
    double height0 = 0, volume0 = 0, next_output = 0, strain_path = 0, last_eps1 = 0;
    double prepared_void_ratio = 0, prepared_void_ratio_interior = 0, loading_void_ratio = 0;
    std::int64_t loading_start_row = -1, next_snapshot = 0, settle_since_step = 0;
    double settle_anchor_time = -1, settle_anchor_void_ratio = 0;
    std::int64_t settle_void_ratio_steady = 0;
    std::int64_t unload_phase = 0;  // 0 before, 1 unloading, 2 reloading/after
    std::int64_t grain_count = 0, grid_cells = 0;
    double grid_spacing = 0;
    double preparation_friction_deg = 0;
  } scalars;
  SearchLog search;  // attributes search_friction_deg, search_void_ratio

  // Every scalar with its attribute name: f(name, double&) or f(name, int64&).
  template <class F>
  static void fields(Scalars& s, F&& f) {
    f("stage", s.stage);
    f("height0", s.height0);
    f("volume0", s.volume0);
    f("next_output", s.next_output);
    f("strain_path", s.strain_path);
    f("last_eps1", s.last_eps1);
    f("prepared_void_ratio", s.prepared_void_ratio);
    f("prepared_void_ratio_interior", s.prepared_void_ratio_interior);
    f("loading_void_ratio", s.loading_void_ratio);
    f("loading_start_row", s.loading_start_row);
    f("next_snapshot", s.next_snapshot);
    f("settle_since_step", s.settle_since_step);
    f("settle_anchor_time", s.settle_anchor_time);
    f("settle_anchor_void_ratio", s.settle_anchor_void_ratio);
    f("settle_void_ratio_steady", s.settle_void_ratio_steady);
    f("unload_phase", s.unload_phase);
    f("grain_count", s.grain_count);
    f("grid_cells", s.grid_cells);
    f("grid_spacing", s.grid_spacing);
    f("preparation_friction_deg", s.preparation_friction_deg);
  }
  static constexpr std::size_t kFieldCount = 20;  // fields() names each one (8 bytes each)
};
static_assert(sizeof(DriverState::Scalars) == DriverState::kFieldCount * 8,
              "a field of DriverState::Scalars is missing from DriverState::fields()");

class TriaxialDriver {
 public:
  explicit TriaxialDriver(const TriaxialScene& scene);
  // The run of `scene` continuing from a search trial that was prepared with
  // the friction found (stage 0 done): it switches to the test friction.
  TriaxialDriver(const TriaxialScene& scene, TriaxialDriver&& prepared_trial, SearchLog search);

  // Generate the grains on the grid and set up stage 0 with the fixed
  // preparation friction preparation.friction_angle_deg (not needed after
  // restore(); the search, preparation/friction_search.hpp, runs one of
  // these per trial).
  void start();

  // Advance by at most `max_steps`; returns false once the test is over.
  bool advance(std::int64_t max_steps);

  // Stop after stage 0 (for `triax prepare`).
  void stop_after_preparation() {
    stop_after_preparation_ = true;
    if (stage_ != TestStage::compression) stage_ = TestStage::done;  // the search prepared it already
  }

  TestStage stage() const { return stage_; }
  static const char* stage_name(TestStage s) { return rule(s).name; }
  double eps1() const;
  double epsv() const;  // dilation positive
  double void_ratio() const;
  double void_ratio_interior() const;
  double axial_stress() const;  // sigma1: mean of the two platens
  // Progress through the whole test in [0, 1] for the progress line.
  double progress() const;

  const Simulation& simulation() const { return sim_; }
  Simulation& simulation() { return sim_; }
  const SeriesRecorder& series() const { return series_; }
  const std::vector<Snapshot>& snapshots() const { return snapshots_; }
  const TriaxialScene& scene() const { return scene_; }
  double prepared_void_ratio() const { return prepared_void_ratio_; }
  // The void ratio the target means (interior or box), now.
  double targeted_void_ratio() const;
  double preparation_friction_deg() const { return preparation_friction_deg_; }
  // Trial frictions and the e0 they gave (empty without a search).
  const SearchLog& search_log() const { return search_; }
  double prepared_void_ratio_interior() const { return prepared_void_ratio_interior_; }
  double loading_start_void_ratio() const { return loading_void_ratio_; }
  std::int64_t loading_start_row() const { return loading_start_row_; }
  // I = strain rate x d50 x sqrt(rho f / sigma_c) of the loading: the rate is
  // loading.strain_rate_per_s, or loading.speed_m_s / h0 with h0 the platen
  // gap at the start of the loading (the gap now before that).
  double inertial_number() const;
  // The step count when the loading began (-1 before it began).
  std::int64_t loading_start_step() const;
  // Time for a p-wave to cross the specimen at the current stage's masses, s.
  double wave_crossing_s() const;
  // The fewest steps stage 1 takes at the current time step: it lasts
  // kSettleMinCrossings wave crossings, checked every kSettleCheckInterval steps.
  std::int64_t friction_switch_min_steps() const;
  // The platen gap now (the specimen height), m.
  double platen_gap() const { return axial_length(); }

  // The loading's numerics, as entering stage 2 sets them: masses from the
  // preparation's scaling to the loading's, then the loading's time step.
  // enter_loading() calls it; `triax check --estimate` calls it on a driver of
  // its own to read the loading's time step without stepping.
  void apply_loading_numerics();
  // The steps the loading stage takes from a platen gap h0 at time step dt:
  // the strain path to the target at the loading speed (with the unload-reload
  // cycle), and the steps a snapshot's displacement fluctuation holds it open
  // (the rules of loading_step() and loading_done(), counted instead of run).
  // Exact for a monotonic loading when h0 and dt are the run's (the platens
  // move v dt per step); with an unload-reload cycle within a few steps.
  static std::int64_t loading_step_estimate(const TriaxialScene& scene, double h0_m, double dt_s);

  // A checkpoint cannot hold a half-measured displacement fluctuation.
  bool checkpoint_safe() const { return fluctuation_end_step_ < 0; }

  DriverState driver_state() const;
  void restore(const SimulationState& sim_state, const DriverState& driver, const SeriesRecorder& series,
               const std::vector<Snapshot>& snapshots);
  // Start loading from a prepared specimen (stage 0 done elsewhere).
  void restore_prepared(const SimulationState& sim_state, const DriverState& driver);

 private:
  // One stage of the test (the table is stage_rules() in the .cpp).
  struct StageRule {
    TestStage stage;
    const char* name;
    double TriaxialScene::*damping;       // alpha in this stage
    void (TriaxialDriver::*enter)();      // entering it (sets stage_)
    void (TriaxialDriver::*on_step)();    // after every step in it
    bool (TriaxialDriver::*done)();       // after on_step: is the stage over?
    TestStage (TriaxialDriver::*next)();  // then: leave it, name the next stage
  };
  static const StageRule& rule(TestStage stage);
  void enter(TestStage stage) { (this->*rule(stage).enter)(); }
  void begin_stage(TestStage stage);  // sets the stage, its damping, a fresh settle window

  // The stages' functions.
  void enter_compression();
  void enter_friction_switch();
  void enter_seating();
  void enter_loading();
  void start_loading_reference();
  void enter_done();
  void preparation_step();
  void loading_step();
  void seating_step();
  bool seated();
  double seating_crossings() const {  // p-wave crossings since the seating began
    const double elapsed = (sim_.step_count() - settle_since_step_) * sim_.time_step();
    return elapsed / wave_crossing_s();
  }
  // The stage as the files number it (the seating is the loading's start).
  int stage_number() const { return static_cast<int>(stage_ == TestStage::seating ? TestStage::loading : stage_); }
  bool preparation_settled();
  bool loading_done();
  TestStage leave_compression();
  TestStage leave_friction_switch() {
    return scene_.lateral_boundary == LateralBoundary::membranes ? TestStage::seating : TestStage::loading;
  }
  TestStage leave_seating();
  TestStage leave_loading() { return TestStage::done; }
  // A prepared specimen (search trial, --specimen) goes on with stage 1.
  void continue_prepared();

  // One column of /series: its name, unit and value.
  struct RowInputs;
  struct SeriesColumn {
    const char* name;
    const char* unit;
    double (*value)(const RowInputs&);
    const char* description;  // what the column is, with its sign convention
    bool integer = false;     // a count or an index: written as int64
    // Declared with walls.lateral: membranes only (rigid-wall files keep their columns).
    bool membranes_only = false;
  };
  bool has_column(const SeriesColumn& c) const {
    return !c.membranes_only || scene_.lateral_boundary == LateralBoundary::membranes;
  }
  static const std::vector<SeriesColumn>& series_columns();
  void record_row();

  bool settled();
  void take_snapshot();
  void finish_fluctuation(Snapshot& s);
  void in_file_order(Snapshot& s) const;
  double lateral_speed_cap() const;
  double servo_feed_forward_time_s() const;  // of the lateral servo during loading

  // The driver's only views of the box and its walls (every query and
  // command on the walls goes through these).
  double box_length(int axis) const;
  double axial_length() const { return box_length(2); }
  double specimen_volume() const;
  std::pair<Vec3, Vec3> box_bounds() const;  // min and max corner
  double wall_stress(int w) const;           // normal stress on wall w, compression +
  double lateral_stress(int axis) const;     // mean of the two walls normal to x (0) or y (1)
  void servo_all_walls(double stress_Pa);    // stage 0: six stress-controlled smooth walls
  void strain_control_platens();             // loading: platens at the loading speed, wall friction on
  void set_platen_speed(double shortening_speed);
  // The platens for the next step by loading.control: at the loading speed,
  // or (strain_rate) so that the gap shrinks by exp(-rate dt) over the step;
  // `direction` +1 loading, -1 the unloading of the unload-reload cycle.
  void drive_platens(int direction);
  // The fraction of the loading speed (or rate) of the next step:
  // loading.platen_ramp_strain's uniform acceleration from rest, 1 after it
  // (and always without a ramp).
  double platen_ramp_factor() const;
  bool strain_rate_control() const { return scene_.loading_control == LoadingControl::strain_rate; }
  // The platens' shortening speed at the start of the loading (h0 set), m/s.
  double initial_platen_speed() const;
  void set_preparation_servo();  // servo gain and speed cap of stage 0 (and 1)
  void set_loading_servo();      // of the lateral walls during loading
  void set_seating_servo();      // of the walls during the membranes' seating

  TriaxialScene scene_;
  Simulation sim_;
  double preparation_friction_deg_ = 0;
  SearchLog search_;
  GridSpecimen grid_;
  SeriesRecorder series_;
  std::vector<Snapshot> snapshots_;
  TestStage stage_ = TestStage::compression;
  bool seating_rest_check_ = false;  // seating_step's word to seated(), this step (not state: set every step)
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
  // The step count when the loading began (the ramp's clock; not in state
  // files: the series' row loading_start_row_ holds it).
  std::int64_t loading_start_step_ = -1;
  // pending fluctuation measurement
  std::vector<Vec3> fluctuation_start_;
  Vec3 fluctuation_box_min_, fluctuation_box_max_;
  std::int64_t fluctuation_end_step_ = -1;
};

}  // namespace triax
