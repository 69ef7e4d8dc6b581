#include "triaxial_driver.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <sstream>
#include <tuple>

#include "../measurements/energy_health.hpp"
#include "../measurements/solid_volume.hpp"
#include "../simulation/body_order.hpp"

namespace triax {

namespace {
constexpr int kWallsZ[2] = {wall_index(WallId::z_min), wall_index(WallId::z_max)};
constexpr std::int64_t kSettleCheckInterval = 200;  // steps between settle checks
constexpr double kSettleMinCrossings = 3;           // wave crossings a settled state lasts after a friction change
constexpr int kFluctuationSteps = 50;               // fig. 8: displacement over n = 50 steps
// The membranes' seating ends at rest or after this many p-wave crossings
// (a bound: a membrane that keeps creeping into the surface must not hold
// the test forever), and lasts at least kSeatingMinCrossings.
constexpr double kSeatingMaxCrossings = 60, kSeatingMinCrossings = 3;
// The walls hand the pressure over to the membranes in this many crossings.
constexpr double kHandoverCrossings = 20;
}  // namespace

// The stages of the test, in order. Adding a stage: a TestStage value, an
// entry here and its functions; the stage before it names it in its `next`.
// Stage 0 may use its own damping (preparation.local_damping): it only has to
// bring the packing to rest; stage 1 uses numerics.local_damping; the loading
// may use its own (loading.local_damping), so that runs differing only in it
// start from one specimen.
const TriaxialDriver::StageRule& TriaxialDriver::rule(TestStage stage) {
  using D = TriaxialDriver;
  static const StageRule rules[] = {
      {TestStage::compression, "preparation", &TriaxialScene::preparation_damping, &D::enter_compression,
       &D::preparation_step, &D::preparation_settled, &D::leave_compression},
      {TestStage::friction_switch, "friction switch", &TriaxialScene::local_damping, &D::enter_friction_switch,
       &D::preparation_step, &D::preparation_settled, &D::leave_friction_switch},
      {TestStage::loading, "loading", &TriaxialScene::loading_damping, &D::enter_loading, &D::loading_step,
       &D::loading_done, &D::leave_loading},
      {TestStage::done, "done", &TriaxialScene::loading_damping, &D::enter_done, nullptr, nullptr, nullptr},
      {TestStage::seating, "seating", &TriaxialScene::loading_damping, &D::enter_seating, &D::seating_step, &D::seated,
       &D::leave_seating},
  };
  return rules[static_cast<int>(stage)];
}

const char* test_stage_name(TestStage s) { return TriaxialDriver::stage_name(s); }

TriaxialDriver::TriaxialDriver(const TriaxialScene& scene) : scene_(scene) {
  sim_.material = scene_.material;
  SimulationSettings& s = sim_.settings;
  s.damping = scene_.local_damping;
  s.time_step_safety_factor = scene_.time_step_safety_factor;
  s.coordination_bound = scene_.coordination_bound;
  s.collision_steps = scene_.collision_steps;
  s.max_overlap_fraction = scene_.max_overlap_fraction;
  s.time_step_s = scene_.time_step_s;
  s.track_energy = scene_.track_energy;
  s.track_sphere_orientation = scene_.track_sphere_orientation;
  s.spatial_body_order = true;
  // Of the smallest sphere (a cluster's smallest member, not the cluster):
  // the candidates are sphere pairs, so that is the scale the skin is for.
  s.skin_m = 0;
  s.skin_fraction = scene_.skin_fraction;
  set_preparation_servo();
  for (const SeriesColumn& c : series_columns())
    if (has_column(c)) series_.declare(c.name, c.unit, c.description, c.integer);
}

TriaxialDriver::TriaxialDriver(const TriaxialScene& scene, TriaxialDriver&& trial, SearchLog search)
    : TriaxialDriver(std::move(trial)) {
  scene_ = scene;
  search_ = std::move(search);
  stop_after_preparation_ = false;
  continue_prepared();
}

void TriaxialDriver::start() { enter(TestStage::compression); }

bool TriaxialDriver::advance(std::int64_t max_steps) {
  for (std::int64_t n = 0; n < max_steps && stage_ != TestStage::done; ++n) {
    sim_.step();
    const StageRule& r = rule(stage_);
    (this->*r.on_step)();
    if ((this->*r.done)()) enter((this->*r.next)());
  }
  return stage_ != TestStage::done;
}

void TriaxialDriver::begin_stage(TestStage stage) {
  stage_ = stage;
  sim_.settings.damping = scene_.*rule(stage).damping;
  settle_anchor_time_ = -1;
  settle_void_ratio_steady_ = false;
}

// Stage 0: the grains on the grid, isotropic compression with the preparation
// friction; smooth walls.
void TriaxialDriver::enter_compression() {
  preparation_friction_deg_ = scene_.preparation_friction_deg;
  const double solid_volume = std::pow(scene_.side_m, 3) / (1.0 + scene_.void_ratio);
  const double spacing = scene_.grid_spacing_m > 0 ? scene_.grid_spacing_m : scene_.d_min_m + scene_.d_max_m;
  grid_ = generate_grid_specimen(sim_, Grading{scene_.d_min_m, scene_.d_max_m}, grain_kinds(scene_.grains),
                                 solid_volume, spacing, scene_.seed);
  sim_.material.friction_angle_deg = preparation_friction_deg_;
  servo_all_walls(scene_.confining_pressure_Pa);
  sim_.initialise();
  sim_.order_bodies_spatially();  // before the density scaling: it rebuilds the bodies
  sim_.scale_density(scene_.preparation_density_scaling);
  begin_stage(TestStage::compression);
  next_output_ = 0;
  record_row();
  next_output_ = scene_.output_interval_preparation_s;
}

// Stage 1: the test friction, settled again.
void TriaxialDriver::enter_friction_switch() {
  begin_stage(TestStage::friction_switch);
  sim_.set_friction_angle(scene_.material.friction_angle_deg);
  settle_since_step_ = sim_.step_count();
}

void TriaxialDriver::continue_prepared() {
  enter(TestStage::friction_switch);
  next_output_ = sim_.time();
}

// The membranes' seating, the loading's start (walls.lateral: membranes):
// loading-stage numerics (one prepared specimen, several steps or masses:
// from the preparation's masses to the loading's), the membranes placed.
void TriaxialDriver::enter_seating() {
  begin_stage(TestStage::seating);
  apply_loading_numerics();
  strain_control_platens();
  // The membranes take the lateral walls' place on the box as it is now.
  const double d50 = 0.5 * (scene_.d_min_m + scene_.d_max_m);
  MembraneSettings m;
  m.sphere_diameter_m = scene_.membrane_sphere_diameter_ratio * d50;
  m.spacing_m = scene_.membrane_spacing_ratio * d50;
  m.stiffness_ratio = scene_.membrane_stiffness_ratio;
  m.density_kg_m3 = sim_.material.density_kg_m3;  // the grains', with the loading's mass scaling
  m.confining_pressure_Pa = scene_.confining_pressure_Pa;
  m.pressure_parts = scene_.membrane_pressure_parts;
  m.links = scene_.membrane_links;
  m.link_contacts = scene_.membrane_link_contacts;
  if (!contact_law_info(sim_.material.contact_law).membranes)
    throw SceneError("membranes need material.contact_law: " +
                     contact_law_names([](const ContactLawInfo& l) { return l.membranes; }) +
                     " (their contacts are its normal part)");
  m.grain_contact_modulus_Pa = sim_.material.contact_modulus_Pa;
  auto membranes = std::make_unique<Membranes>();
  membranes->set_box(&sim_.walls);
  membranes->place(m);
  sim_.add_boundary(std::move(membranes));
  // Seating (seating_step): the walls hand sigma_c over, the membrane sinks
  // into the surface voids, the platens held at sigma_c; the loading's
  // reference state (eps1 = epsv = 0, e0, V0) is taken when it is at rest
  // (enter_loading). height0 is set already, so a state saved meanwhile
  // restores with the loading's masses; the rows start with the reference.
  set_platen_speed(0);
  for (int w : kWallsZ) sim_.walls.wall[w].control = WallControl::stress;  // at sigma_c, set in seating_step
  set_seating_servo();
  height0_ = axial_length();
  volume0_ = specimen_volume();
  loading_void_ratio_ = void_ratio();
  settle_since_step_ = sim_.step_count();
}

// Stage 2: the reference state and its first row, after the seating or at
// once (rigid walls: the loading's numerics and platens first).
void TriaxialDriver::enter_loading() {
  const bool seated = sim_.find_boundary<Membranes>() != nullptr;  // numerics and platens set by the seating
  begin_stage(TestStage::loading);
  if (!seated) {
    apply_loading_numerics();
    strain_control_platens();
  }
  start_loading_reference();
}

// The loading's reference state and its first row; the platens start, the
// lateral servo takes its loading settings (its speed cap follows h0).
void TriaxialDriver::start_loading_reference() {
  height0_ = axial_length();
  volume0_ = specimen_volume();
  loading_void_ratio_ = void_ratio();
  loading_start_step_ = sim_.step_count();
  drive_platens(1);
  set_loading_servo();
  strain_path_ = 0;
  last_eps1_ = 0;
  loading_start_row_ = static_cast<std::int64_t>(series_.rows());
  record_row();
  next_output_ = scene_.output_interval_strain;
  next_snapshot_ = 0;
}

void TriaxialDriver::apply_loading_numerics() {
  sim_.scale_density(scene_.loading_density_scaling / scene_.preparation_density_scaling);
  sim_.set_time_step_safety_factor(scene_.loading_time_step_safety_factor);
}

std::int64_t TriaxialDriver::loading_step_estimate(const TriaxialScene& sc, double h0_m, double dt_s) {
  // A measure of strain that each step of monotonic loading advances by the
  // same amount: eps1 itself at a platen speed (n v dt / h0 after n steps),
  // -ln(1 - eps1) at a strain rate (n rate dt). The first step at or past
  // strain e is ceil(q(e) / per_step) (at least 1: the rules run after a step).
  const bool by_rate = sc.loading_control == LoadingControl::strain_rate;
  const double per_step = by_rate ? sc.loading_strain_rate_per_s * dt_s : sc.loading_speed_m_s * dt_s / h0_m;
  auto q = [&](double e) { return by_rate ? -std::log1p(-e) : e; };
  // A platen ramp (platen_ramp_factor) of N = 2 eps_r / per_step steps
  // reaches q = per_step n^2 / (2 N) after n of them (at a strain rate q
  // grows by rate x factor x dt a step, so it too covers q = eps_r), and
  // eps_r + per_step (n - N) after.
  const double ramp_q = sc.platen_ramp_strain, ramp_steps = 2 * ramp_q / per_step;
  auto steps_to = [&](double qe) {
    return qe < ramp_q ? std::sqrt(2 * ramp_steps * qe / per_step) : qe / per_step + 0.5 * ramp_steps;
  };
  auto first_step = [&](double e) {
    return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(steps_to(q(e)))));
  };
  // An unload-reload cycle: down from the step the unloading strain is
  // passed to unload_at - unload_by, and back up: 2 k more steps to each
  // strain past the cycle (unloading undoes a loading step exactly, in q;
  // at full speed: the ramp is over).
  // Snapshots are not taken while unloading.
  std::int64_t cycle = 0, unload_step = -1;
  if (sc.unload_at_strain > 0) {
    unload_step = first_step(sc.unload_at_strain);
    const auto full_speed_unload = static_cast<std::int64_t>(std::ceil(q(sc.unload_at_strain) / per_step));
    const auto low = static_cast<std::int64_t>(std::floor(q(sc.unload_at_strain - sc.unload_by_strain) / per_step));
    cycle = 2 * (full_speed_unload - low);
  }
  auto reached = [&](double e) {  // first step at or past e (on the way up)
    const std::int64_t n = first_step(e);
    return unload_step >= 0 && n > unload_step ? n + cycle : n;
  };
  // Each snapshot starts a displacement fluctuation of kFluctuationSteps;
  // the next snapshot and the end of the loading wait for it.
  std::int64_t free_from = 1;  // the first step with no fluctuation pending
  const std::int64_t target = reached(sc.target_strain);
  for (double s : sc.snapshot_strains) {
    const std::int64_t n = std::max(reached(s), free_from);
    if (n > std::max(target, free_from)) break;  // the loading ends first
    free_from = n + kFluctuationSteps;
  }
  return std::max(target, free_from);
}

std::int64_t TriaxialDriver::friction_switch_min_steps() const {
  const double steps = kSettleMinCrossings * wave_crossing_s() / sim_.time_step();
  return kSettleCheckInterval * static_cast<std::int64_t>(std::ceil(steps / kSettleCheckInterval));
}

std::int64_t TriaxialDriver::loading_start_step() const {
  if (loading_start_row_ < 0) return -1;
  for (const auto& c : series_.columns())
    if (c.name == std::string("step")) return static_cast<std::int64_t>(c.values.at(loading_start_row_));
  return -1;
}

// The last row, of the stage that ended.
void TriaxialDriver::enter_done() {
  record_row();
  stage_ = TestStage::done;
}

// Stages 0 and 1: a row every output.preparation_interval_s of simulated time.
void TriaxialDriver::preparation_step() {
  if (sim_.time() >= next_output_) {
    record_row();
    next_output_ += scene_.output_interval_preparation_s;
  }
}

// Stages 0 and 1 end when settled, checked every kSettleCheckInterval steps.
bool TriaxialDriver::preparation_settled() {
  if (sim_.step_count() % kSettleCheckInterval != 0) return false;
  // A settled state must also have lasted a few wave crossings after a
  // friction change (p-wave speed from the contact modulus).
  const double crossing = wave_crossing_s();
  const bool long_enough = sim_.time() - settle_since_step_ * sim_.time_step() > kSettleMinCrossings * crossing;
  if (long_enough && settled()) return true;
  if (sim_.time() > scene_.preparation_max_time_s) {
    std::ostringstream m;
    const EnergySnapshot e = sim_.energy_state();
    m << "the " << test_stage_name(stage_)
      << " stage did not settle within preparation.max_time_s = " << scene_.preparation_max_time_s
      << " s (E_kin/E_el = " << e.kinetic() / std::max(e.elastic(), 1e-300) << ", wall stresses";
    for (int w = 0; w < kWallCount; ++w) m << " " << wall_stress(w);
    m << " Pa)";
    throw SimulationError(m.str());
  }
  return false;
}

// The prepared specimen: its void ratios; `triax prepare` and search trials
// stop here.
TestStage TriaxialDriver::leave_compression() {
  prepared_void_ratio_ = void_ratio();
  prepared_void_ratio_interior_ = void_ratio_interior();
  return stop_after_preparation_ ? TestStage::done : TestStage::friction_switch;
}

// The seating, before the loading's reference state. The
// lateral walls hand sigma_c over to the membranes linearly (targets
// sigma_c (1 - f), membranes f sigma_c), so the skeleton is never left
// unconfined while the soft membrane indents; then the walls retire and the
// membrane settles into the surface voids until at rest (below) or for at
// most kSeatingMaxCrossings.
void TriaxialDriver::seating_step() {
  Membranes& m = *sim_.find_boundary<Membranes>();
  // The platens held at sigma_c over the membrane's mid-height section (the
  // servo divides by the box's section).
  for (int w : kWallsZ)
    sim_.walls.wall[w].target_stress_Pa = scene_.confining_pressure_Pa * m.mid_height_area_m2() / sim_.walls.area(w);
  seating_rest_check_ = false;
  if (sim_.walls.wall[0].control != WallControl::retired) {
    const double f = std::min(1.0, seating_crossings() / kHandoverCrossings);
    m.set_pressure_fraction(f);
    for (int w = 0; w < kWallCount; ++w)
      if (wall_axis(w) != 2) sim_.walls.wall[w].target_stress_Pa = (1 - f) * scene_.confining_pressure_Pa;
    if (f >= 1) sim_.retire_lateral_walls();
    return;
  }
  seating_rest_check_ = (sim_.step_count() - settle_since_step_) % kSettleCheckInterval == 0;
}

// At rest once the walls have retired (checked every kSettleCheckInterval
// steps), or the bound.
bool TriaxialDriver::seated() {
  if (!seating_rest_check_) return false;
  const double crossings = seating_crossings();
  const EnergySnapshot e = sim_.energy_state();
  // At rest: the membrane balanced on every face, the platens at sigma_c
  // (both within settle_stress_tolerance) and E_kin below
  // settle_kinetic_ratio E_el. E_kin alone is no test: the membrane, damped
  // as rubber, creeps with little kinetic energy while the grains still
  // push it out. Ended on it (3 crossings after the hand-over on the 6 d50
  // test specimen), the grains carried 1.2 sigma_c laterally; they then
  // relaxed against the held platens and sigma1 settled at 0.92 sigma_c.
  const Membranes& m = *sim_.find_boundary<Membranes>();
  const double p = scene_.confining_pressure_Pa, tolerance = scene_.settle_stress_tolerance;
  const bool at_rest = crossings > kHandoverCrossings + kSeatingMinCrossings &&
                       m.unbalanced_force_ratio() < tolerance && std::abs(axial_stress() - p) < tolerance * p &&
                       e.kinetic() < scene_.settle_kinetic_ratio * e.elastic();
  return at_rest || crossings > kSeatingMaxCrossings;
}

TestStage TriaxialDriver::leave_seating() {
  sim_.find_boundary<Membranes>()->end_seating();
  for (int w : kWallsZ) sim_.walls.wall[w].control = WallControl::velocity;
  return TestStage::loading;
}

// Stage 2, after every step: the strain path, rows every
// output.interval_strain of it, snapshots, the unload-reload cycle.
void TriaxialDriver::loading_step() {
  const double e1 = eps1();
  strain_path_ += std::abs(e1 - last_eps1_);
  last_eps1_ = e1;
  if (fluctuation_end_step_ == sim_.step_count()) finish_fluctuation(snapshots_.back());
  if (strain_path_ >= next_output_) {
    record_row();
    next_output_ += scene_.output_interval_strain;
  }
  if (unload_phase_ != 1 && next_snapshot_ < scene_.snapshot_strains.size() &&
      e1 >= scene_.snapshot_strains[next_snapshot_] && fluctuation_end_step_ < 0) {
    take_snapshot();
    ++next_snapshot_;
  }
  if (scene_.unload_at_strain > 0) {
    if (unload_phase_ == 0 && e1 >= scene_.unload_at_strain) {
      unload_phase_ = 1;
      drive_platens(-1);
    } else if (unload_phase_ == 1 && e1 <= scene_.unload_at_strain - scene_.unload_by_strain) {
      unload_phase_ = 2;
      drive_platens(1);
    }
  }
  // At a strain rate the speed follows the gap, every step; on a ramp it follows the clock.
  if (strain_rate_control() || scene_.platen_ramp_strain > 0) drive_platens(unload_phase_ == 1 ? -1 : 1);
}

bool TriaxialDriver::loading_done() {
  return unload_phase_ != 1 && eps1() >= scene_.target_strain && fluctuation_end_step_ < 0;
}

// ---- the series --------------------------------------------------------

// What the columns of one row are computed from: the energies are evaluated
// once per row.
struct TriaxialDriver::RowInputs {
  const TriaxialDriver& d;
  const Simulation& sim;
  EnergySnapshot e;
  const EnergyLedger& l;
  double contacts;
};

// The columns of /series, in output order. Adding a column: one line here
// (and the contract table in solver/README.md).
const std::vector<TriaxialDriver::SeriesColumn>& TriaxialDriver::series_columns() {
  using R = RowInputs;
  static const std::vector<SeriesColumn> columns = {
      {"time", "s", [](const R& r) { return r.sim.time(); }, "simulated time since the start of the preparation"},
      {"step", "1", [](const R& r) { return static_cast<double>(r.sim.step_count()); },
       "time steps since the start of the preparation", true},
      {"stage", "1", [](const R& r) { return static_cast<double>(r.d.stage_number()); },
       "test stage: 0 compression (preparation), 1 settling with the test friction, 2 loading, 3 done", true},
      {"eps1", "1", [](const R& r) { return r.d.eps1(); },
       "axial strain, compression positive: 1 - h/h0 with h the platen gap and h0 its value at the start of loading"},
      {"epsv", "1", [](const R& r) { return r.d.epsv(); },
       "volumetric strain, dilation positive: V/V0 - 1 of the enclosed volume, V0 at the start of loading"},
      {"sigma1", "Pa", [](const R& r) { return r.d.axial_stress(); },
       "axial stress, compression positive: the mean normal stress on the two platens (z walls)"},
      {"sigma2", "Pa", [](const R& r) { return r.d.lateral_stress(0); },
       "lateral stress, compression positive: the mean normal stress on the two x walls"},
      {"sigma3", "Pa", [](const R& r) { return r.d.lateral_stress(1); },
       "lateral stress, compression positive: the mean normal stress on the two y walls"},
      {"void_ratio", "1", [](const R& r) { return r.d.void_ratio(); },
       "void ratio of the whole enclosed box: V_box / V_solid - 1"},
      {"void_ratio_interior", "1", [](const R& r) { return r.d.void_ratio_interior(); },
       "void ratio of the interior, away from the walls (the paper's e0 definition; solver/README)"},
      {"n_contacts", "1", [](const R& r) { return r.contacts; },
       "touching grain-grain contacts (member-member contact points for clusters)", true},
      {"n_wall_contacts", "1", [](const R& r) { return static_cast<double>(r.sim.wall_contact_count()); },
       "touching sphere-wall contacts", true},
      {"coordination", "1", [](const R& r) { return 2.0 * r.contacts / static_cast<double>(r.sim.grain_count()); },
       "coordination number: 2 n_contacts / number of grains"},
      {"E_el_normal", "J", [](const R& r) { return r.e.elastic_normal; },
       "elastic energy stored in the normal springs of the contacts (walls included)"},
      {"E_el_shear", "J", [](const R& r) { return r.e.elastic_shear; },
       "elastic energy stored in the shear springs of the contacts"},
      {"E_el_roll", "J", [](const R& r) { return r.e.elastic_roll; },
       "elastic energy stored in the rolling springs of the contacts"},
      {"E_kin_trans", "J", [](const R& r) { return r.e.kinetic_trans; }, "translational kinetic energy of the grains"},
      {"E_kin_rot", "J", [](const R& r) { return r.e.kinetic_rot; }, "rotational kinetic energy of the grains"},
      {"D_plastic_slide", "J", [](const R& r) { return r.l.plastic_slide; },
       "energy dissipated by Coulomb sliding, accumulated since the start"},
      {"D_plastic_roll", "J", [](const R& r) { return r.l.plastic_roll; },
       "energy dissipated by rolling at the moment limit, accumulated since the start"},
      {"D_plastic", "J", [](const R& r) { return r.l.plastic(); }, "D_plastic_slide + D_plastic_roll"},
      {"D_damping", "J", [](const R& r) { return r.l.damping; },
       "energy removed by the local (Cundall) damping, accumulated since the start"},
      {"W_boundary", "J", [](const R& r) { return r.l.boundary_work; },
       "work done by the boundaries on the grains, accumulated since the start"},
      {"box_x", "m", [](const R& r) { return r.d.box_length(0); }, "box length along x (between the x walls)"},
      {"box_y", "m", [](const R& r) { return r.d.box_length(1); }, "box length along y (between the y walls)"},
      {"box_z", "m", [](const R& r) { return r.d.box_length(2); }, "box length along z (the platen gap)"},
      {"membrane_hoop_stress", "Pa",
       [](const R& r) {
         const Membranes* m = r.sim.find_boundary<Membranes>();
         return m ? 0.5 * (m->hoop_stress_Pa(0) + m->hoop_stress_Pa(1)) : 0.0;
       },
       "membranes only: the lateral stress the membrane's ring links add on the grains, mean of x and y (Love's "
       "average of the link forces over the enclosed volume; 2T/(b L) for a square ring): the membrane correction, "
       "sigma3 = cell pressure + it",
       false, true},
      {"membrane_escaped_grains", "1",
       [](const R& r) {
         const Membranes* m = r.sim.find_boundary<Membranes>();
         return m ? static_cast<double>(m->escaped_grains(r.sim.spheres)) : 0.0;
       },
       "membranes only: grains whose centre is beyond the outermost membrane sphere centre of a face (or a platen): "
       "out of the specimen",
       true, true},
      {"interparticle_friction_angle", "deg", [](const R& r) { return r.sim.material.friction_angle_deg; },
       "inter-particle (contact) friction angle in force at this row: the preparation's, then the test's; not the "
       "mobilised angle of the specimen"},
  };
  return columns;
}

void TriaxialDriver::record_row() {
  const RowInputs in{*this, sim_, sim_.energy_state(), sim_.ledger(), static_cast<double>(sim_.contact_count())};
  // A blow-up shows in the energies before it shows in the overlaps.
  check_energy_health(in.e, in.l,
                      {series_.rows(), sim_.step_count(), scene_.track_energy, scene_.material.contact_modulus_Pa,
                       scene_.confining_pressure_Pa, scene_.max_overlap_fraction,
                       stage_ == TestStage::loading ? inertial_number() : 0.0});
  SeriesRecorder::Row row = series_.row();
  for (const SeriesColumn& c : series_columns())
    if (has_column(c)) row(c.value(in));
}

// ---- the box and its walls ---------------------------------------------

// Geometry and stresses come from the boundary that encloses the specimen
// (Simulation::specimen_boundary(): the wall box, or the membranes once
// placed), through the Boundary interface; only the settle rule and the wall
// commands below are the box's.
double TriaxialDriver::box_length(int axis) const {
  const auto b = sim_.specimen_boundary().bounds_m();
  return b[1][axis] - b[0][axis];
}
double TriaxialDriver::specimen_volume() const { return sim_.specimen_boundary().enclosed_volume_m3(); }
std::pair<Vec3, Vec3> TriaxialDriver::box_bounds() const {
  const auto b = sim_.specimen_boundary().bounds_m();
  return {b[0], b[1]};
}
double TriaxialDriver::wall_stress(int w) const { return sim_.walls.normal_stress(w); }
double TriaxialDriver::lateral_stress(int axis) const { return sim_.specimen_boundary().mean_normal_stress_Pa(axis); }
double TriaxialDriver::axial_stress() const { return sim_.specimen_boundary().mean_normal_stress_Pa(2); }

void TriaxialDriver::servo_all_walls(double stress_Pa) {
  for (auto& w : sim_.walls.wall) {
    w.control = WallControl::stress;
    w.target_stress_Pa = stress_Pa;
    w.friction_angle_deg = 0;
  }
}

void TriaxialDriver::strain_control_platens() {
  for (int w : kWallsZ) {
    sim_.walls.wall[w].control = WallControl::velocity;
    sim_.set_wall_friction(w, scene_.top_bottom_friction_deg);
  }
  for (int w = 0; w < kWallCount; ++w)
    if (wall_axis(w) != 2) sim_.set_wall_friction(w, scene_.lateral_friction_deg);  // the four lateral walls
}

void TriaxialDriver::set_platen_speed(double shortening_speed) {
  // Top and bottom move toward each other, each at half the shortening rate.
  sim_.walls.wall[kWallsZ[0]].velocity_m_s = 0.5 * shortening_speed;
  sim_.walls.wall[kWallsZ[1]].velocity_m_s = -0.5 * shortening_speed;
}

// At a strain rate r the gap h goes to h exp(-r dt) over the step (exactly,
// up to rounding, so h(t) = h0 exp(-r t) with t the loading's time): the
// platens close at h (1 - exp(-r dt)) / dt, about r h. This is the true
// (logarithmic) strain rate -d(ln h)/dt that YADE's TriaxialStressController
// imposes (its platen speed is 0.5 rate x the current height).
void TriaxialDriver::drive_platens(int direction) {
  const double ramp = platen_ramp_factor();
  if (!strain_rate_control()) {
    set_platen_speed(direction * scene_.loading_speed_m_s * ramp);
    return;
  }
  const double dt = sim_.time_step();
  const double h = sim_.walls.length(2);
  set_platen_speed(-std::expm1(-direction * scene_.loading_strain_rate_per_s * ramp * dt) * h / dt);
}

// A uniform acceleration from rest over T = 2 eps_r h0 / v0 (v0 the speed at
// the start, at a strain rate rate x h0), which covers eps_r: the next step's
// speed is the ramp's at mid-step, (n + 1/2) dt / T after n loading steps, so
// the steps of the ramp add up to v0 T / 2 exactly. Unloading and reloading
// are at full speed (the ramp ends before the cycle).
double TriaxialDriver::platen_ramp_factor() const {
  if (scene_.platen_ramp_strain <= 0 || unload_phase_ != 0) return 1.0;
  const double ramp_time_s = 2 * scene_.platen_ramp_strain * height0_ / initial_platen_speed();
  const double elapsed_s = (static_cast<double>(sim_.step_count() - loading_start_step_) + 0.5) * sim_.time_step();
  return std::min(1.0, elapsed_s / ramp_time_s);
}

double TriaxialDriver::initial_platen_speed() const {
  if (!strain_rate_control()) return scene_.loading_speed_m_s;
  return scene_.loading_strain_rate_per_s * (height0_ > 0 ? height0_ : axial_length());
}

void TriaxialDriver::set_preparation_servo() {
  sim_.walls.servo.gain = scene_.servo_gain;
  sim_.walls.servo.max_speed_m_s = scene_.preparation_wall_speed_m_s;
  sim_.walls.servo.layer_areal_mass_kg_m2 = 0;
}

// The seating's walls (lateral ones handing over, platens at sigma_c) move
// at the preparation's speed cap: the loading's scales with a loading
// speed that may be tiny.
void TriaxialDriver::set_seating_servo() {
  sim_.walls.servo.max_speed_m_s = scene_.preparation_wall_speed_m_s;
  sim_.walls.servo.gain = scene_.loading_servo_gain;
  sim_.walls.servo.feed_forward_time_s = 0;
  sim_.walls.servo.layer_areal_mass_kg_m2 = 0;
}

void TriaxialDriver::set_loading_servo() {
  sim_.walls.servo.max_speed_m_s = lateral_speed_cap();
  sim_.walls.servo.gain = scene_.loading_servo_gain;
  sim_.walls.servo.feed_forward_time_s = servo_feed_forward_time_s();
  // The grains against a wall: one d50 sphere per d50^2 of its area, at the
  // loading's masses (WallBox's ServoSettings).
  const double d50 = 0.5 * (scene_.d_min_m + scene_.d_max_m);
  const double density = scene_.material.density_kg_m3 * scene_.loading_density_scaling;
  sim_.walls.servo.layer_areal_mass_kg_m2 = density * kPi / 6.0 * d50;
}

// loading.servo_feed_forward_crossings p-wave crossings of the specimen at
// the loading's masses (h0 / sqrt(Ec / (rho f))): a physical time, the same
// at any time step, and one that grows with the masses as the specimen's
// response does.
double TriaxialDriver::servo_feed_forward_time_s() const {
  const double h0 = height0_ > 0 ? height0_ : axial_length();
  const double density = scene_.material.density_kg_m3 * scene_.loading_density_scaling;
  return scene_.loading_servo_feed_forward_crossings * h0 / std::sqrt(scene_.material.contact_modulus_Pa / density);
}

// ---- measurements ------------------------------------------------------

double TriaxialDriver::eps1() const {
  return stage_ >= TestStage::loading ? (height0_ - axial_length()) / height0_ : 0.0;
}
double TriaxialDriver::epsv() const {
  return stage_ >= TestStage::loading ? (specimen_volume() - volume0_) / volume0_ : 0.0;
}
double TriaxialDriver::void_ratio() const { return specimen_volume() / sim_.solid_volume() - 1.0; }

// Interior: the box shrunk by d_max on every side, where the layering next to
// the flat walls has faded; solid volume from the parts of the spheres inside.
double TriaxialDriver::void_ratio_interior() const {
  const double margin = scene_.d_max_m;
  auto [lo, hi] = box_bounds();
  for (int k = 0; k < 3; ++k) {
    lo[k] += margin;
    hi[k] -= margin;
    if (hi[k] <= lo[k]) return void_ratio();
  }
  const double solid = solid_volume_in_box(sim_.spheres, lo, hi, sim_.sphere_volume_weight());
  return solid > 0 ? (hi - lo).prod() / solid - 1.0 : void_ratio();
}

double TriaxialDriver::targeted_void_ratio() const {
  return scene_.void_ratio_measure == VoidRatioMeasure::box ? void_ratio() : void_ratio_interior();
}

double TriaxialDriver::progress() const {
  if (stage_ == TestStage::done) return 1.0;
  if (stage_ < TestStage::loading) return 0.0;
  const double path_total = scene_.target_strain + (scene_.unload_at_strain > 0 ? 2 * scene_.unload_by_strain : 0.0);
  return std::clamp(strain_path_ / path_total, 0.0, 1.0);
}

double TriaxialDriver::inertial_number() const {
  // I = strain rate x d50 x sqrt(rho / p), the rate at the start of the loading
  const double h0 = height0_ > 0 ? height0_ : axial_length();
  const double rate = strain_rate_control() ? scene_.loading_strain_rate_per_s : scene_.loading_speed_m_s / h0;
  const double d50 = 0.5 * (scene_.d_min_m + scene_.d_max_m);
  const double density = scene_.material.density_kg_m3 * scene_.loading_density_scaling;
  return rate * d50 * std::sqrt(density / scene_.confining_pressure_Pa);
}

// Time for a p-wave to cross the specimen (contact modulus, the masses of the
// current stage: density scaling slows the waves down).
double TriaxialDriver::wave_crossing_s() const {
  return scene_.side_m / std::sqrt(scene_.material.contact_modulus_Pa / sim_.material.density_kg_m3);
}

// Settled: every wall stress within tolerance of sigma_c, and either the
// kinetic energy is negligible (E_kin < ratio E_el) or the box void ratio has
// changed by less than settle_void_ratio_change over the last window of
// settle_window_crossings p-wave crossings while E_kin < 10 ratio E_el.
// The second branch is for frictionless packings, whose slow creep modes keep
// E_kin/E_el near 1e-3 long after the void ratio has stopped moving.
bool TriaxialDriver::settled() {
  const double now = sim_.time(), e_box = void_ratio();
  const double crossing = wave_crossing_s();
  if (settle_anchor_time_ < 0) {
    settle_anchor_time_ = now;
    settle_anchor_void_ratio_ = e_box;
  } else if (now - settle_anchor_time_ >= scene_.settle_window_crossings * crossing) {
    settle_void_ratio_steady_ = std::abs(e_box - settle_anchor_void_ratio_) < scene_.settle_void_ratio_change;
    settle_anchor_time_ = now;
    settle_anchor_void_ratio_ = e_box;
  }
  const double target = scene_.confining_pressure_Pa;
  for (int w = 0; w < kWallCount; ++w)
    if (std::abs(wall_stress(w) - target) > scene_.settle_stress_tolerance * target) return false;
  const EnergySnapshot e = sim_.energy_state();
  if (e.kinetic() < scene_.settle_kinetic_ratio * e.elastic()) return true;
  return settle_void_ratio_steady_ && e.kinetic() < 10 * scene_.settle_kinetic_ratio * e.elastic();
}

// A dilating specimen pushes each lateral wall out at up to about
// (1 + tan psi)/2 of the platen speed; twice the loading speed (at a strain
// rate: its speed at h0, the fastest) leaves room.
double TriaxialDriver::lateral_speed_cap() const {
  return scene_.lateral_max_speed_m_s > 0 ? scene_.lateral_max_speed_m_s : 2.0 * initial_platen_speed();
}

void TriaxialDriver::take_snapshot() {
  Snapshot s;
  s.eps1 = eps1();
  s.time = sim_.time();
  s.step = sim_.step_count();
  std::tie(s.box_min, s.box_max) = box_bounds();
  const SphereStore& sp = sim_.spheres;
  s.position = sp.position;
  s.velocity = sp.velocity;
  s.angular_velocity = sp.angular_velocity;
  s.orientation = sp.orientation;
  s.radius = sp.radius;
  if (!sim_.clusters.empty()) s.cluster.assign(sp.owner.begin(), sp.owner.end());
  for (const Boundary* b : sim_.boundaries())
    if (b->kind()) s.boundaries.push_back(b->snapshot());
  const PairContacts& pc = sim_.pair_contacts();
  for (std::size_t p = 0; p < pc.size(); ++p) {
    if (!pc.active[p]) continue;
    const ContactHistory& h = pc.history[p];
    const BodyId a = pc.a[p], b = pc.b[p];
    s.contact_bodies.push_back(a);
    s.contact_bodies.push_back(b);
    s.contact_normal_force.push_back(h.normal_force * h.normal);
    s.contact_shear_force.push_back(h.shear_force);
    const double overlap = sp.radius[a] + sp.radius[b] - (sp.position[b] - sp.position[a]).norm();
    s.contact_point.push_back(sp.position[a] + (sp.radius[a] - 0.5 * overlap) * h.normal);
  }
  const WallContacts& wc = sim_.wall_contacts();
  for (std::size_t q = 0; q < wc.size(); ++q) {
    if (!wc.active[q]) continue;
    const ContactHistory& h = wc.history[q];
    s.contact_bodies.push_back(wc.sphere[q]);
    s.contact_bodies.push_back(-1 - wc.wall[q]);
    s.contact_normal_force.push_back(h.normal_force * h.normal);
    s.contact_shear_force.push_back(h.shear_force);
    const double r = sp.radius[wc.sphere[q]];
    s.contact_point.push_back(sp.position[wc.sphere[q]] + r * h.normal);
  }
  in_file_order(s);
  snapshots_.push_back(std::move(s));
  fluctuation_start_ = sp.position;
  fluctuation_box_min_ = snapshots_.back().box_min;
  fluctuation_box_max_ = snapshots_.back().box_max;
  fluctuation_end_step_ = sim_.step_count() + kFluctuationSteps;
}

// A snapshot taken in the solver's body order, as the files number the
// bodies: per-sphere arrays moved, clusters and contact ends renamed, and the
// contacts listed as the lists in that order would list them (sphere pairs
// by their two ends, then wall contacts by sphere and wall); a pair whose
// ends swap has its forces seen from the other end.
void TriaxialDriver::in_file_order(Snapshot& s) const {
  const std::vector<std::int32_t>& order = sim_.sphere_order();
  if (order.empty()) return;
  s.position = triax::in_file_order(s.position, order);
  s.velocity = triax::in_file_order(s.velocity, order);
  s.angular_velocity = triax::in_file_order(s.angular_velocity, order);
  s.orientation = triax::in_file_order(s.orientation, order);
  s.radius = triax::in_file_order(s.radius, order);
  s.cluster = triax::in_file_order(s.cluster, order);
  // The files' id of each solver body and cluster.
  const BodyPermutation file_id = inverse(BodyPermutation{order, sim_.cluster_order()});
  for (std::int64_t& c : s.cluster)
    if (c >= 0) c = file_id.cluster[static_cast<std::size_t>(c)];
  const std::size_t n = s.contact_normal_force.size();
  std::vector<std::int64_t> bodies(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    std::int64_t a = file_id.sphere[static_cast<std::size_t>(s.contact_bodies[2 * k])], b = s.contact_bodies[2 * k + 1];
    if (b >= 0) {
      b = file_id.sphere[static_cast<std::size_t>(b)];
      if (a > b) {
        std::swap(a, b);
        s.contact_normal_force[k] = -s.contact_normal_force[k];
        s.contact_shear_force[k] = -s.contact_shear_force[k];
      }
    }
    bodies[2 * k] = a;
    bodies[2 * k + 1] = b;
  }
  // Sphere pairs (second end >= 0) first, by ends; then wall contacts by sphere, then wall.
  std::vector<std::size_t> rank(n);
  std::iota(rank.begin(), rank.end(), 0);
  const auto key = [&](std::size_t k) {
    const std::int64_t b = bodies[2 * k + 1];
    return std::make_tuple(b < 0, bodies[2 * k], b >= 0 ? b : -1 - b);
  };
  std::sort(rank.begin(), rank.end(), [&](std::size_t i, std::size_t j) { return key(i) < key(j); });
  Snapshot sorted_contacts;
  for (std::size_t k : rank) {
    sorted_contacts.contact_bodies.push_back(bodies[2 * k]);
    sorted_contacts.contact_bodies.push_back(bodies[2 * k + 1]);
    sorted_contacts.contact_normal_force.push_back(s.contact_normal_force[k]);
    sorted_contacts.contact_shear_force.push_back(s.contact_shear_force[k]);
    sorted_contacts.contact_point.push_back(s.contact_point[k]);
  }
  s.contact_bodies = std::move(sorted_contacts.contact_bodies);
  s.contact_normal_force = std::move(sorted_contacts.contact_normal_force);
  s.contact_shear_force = std::move(sorted_contacts.contact_shear_force);
  s.contact_point = std::move(sorted_contacts.contact_point);
}

void TriaxialDriver::finish_fluctuation(Snapshot& s) {
  const auto [lo, hi] = box_bounds();
  const Vec3 c0 = 0.5 * (fluctuation_box_min_ + fluctuation_box_max_), c1 = 0.5 * (lo + hi);
  const Vec3 stretch = (hi - lo).cwiseQuotient(fluctuation_box_max_ - fluctuation_box_min_);
  s.displacement_fluctuation.resize(fluctuation_start_.size());
  for (std::size_t i = 0; i < fluctuation_start_.size(); ++i) {
    const Vec3& x0 = fluctuation_start_[i];
    const Vec3 affine = c1 + (x0 - c0).cwiseProduct(stretch);
    s.displacement_fluctuation[i] = sim_.spheres.position[i] - affine;
  }
  s.displacement_fluctuation = triax::in_file_order(s.displacement_fluctuation, sim_.sphere_order());
  s.fluctuation_steps = kFluctuationSteps;
  fluctuation_end_step_ = -1;
}

// ---- state files -------------------------------------------------------

DriverState TriaxialDriver::driver_state() const {
  DriverState out;
  DriverState::Scalars& d = out.scalars;
  d.stage = stage_number();
  d.height0 = height0_;
  d.volume0 = volume0_;
  d.next_output = next_output_;
  d.strain_path = strain_path_;
  d.last_eps1 = last_eps1_;
  d.prepared_void_ratio = prepared_void_ratio_;
  d.prepared_void_ratio_interior = prepared_void_ratio_interior_;
  d.loading_void_ratio = loading_void_ratio_;
  d.loading_start_row = loading_start_row_;
  d.next_snapshot = static_cast<std::int64_t>(next_snapshot_);
  d.settle_since_step = settle_since_step_;
  d.settle_anchor_time = settle_anchor_time_;
  d.settle_anchor_void_ratio = settle_anchor_void_ratio_;
  d.settle_void_ratio_steady = settle_void_ratio_steady_ ? 1 : 0;
  d.unload_phase = unload_phase_;
  d.grain_count = static_cast<std::int64_t>(grid_.grain_count);
  d.grid_cells = grid_.cells_per_side;
  d.grid_spacing = grid_.grid_spacing_m;
  d.preparation_friction_deg = preparation_friction_deg_;
  out.search = search_;
  return out;
}

void TriaxialDriver::restore(const SimulationState& st, const DriverState& state, const SeriesRecorder& series,
                             const std::vector<Snapshot>& snapshots) {
  const DriverState::Scalars& d = state.scalars;
  sim_.restore_state(st);
  // A scene choice, not in the state files (a resume reads the same scene).
  if (Membranes* m = sim_.find_boundary<Membranes>()) m->set_link_contacts(scene_.membrane_link_contacts);
  stage_ = static_cast<TestStage>(d.stage);
  if (const Membranes* m = sim_.find_boundary<Membranes>(); stage_ == TestStage::loading && m && m->seating())
    stage_ = TestStage::seating;
  // A state saved once loading had begun (height0 is set then; a prepared
  // specimen has none) has the loading's masses and dt (the state carries the
  // dt, and its velocities are the scaled ones already).
  // Before that (a preparation checkpoint, a prepared specimen, a search
  // trial) it has the preparation's.
  const bool loading_began = stage_ >= TestStage::loading && d.height0 > 0;
  sim_.scale_density(loading_began ? scene_.loading_density_scaling : scene_.preparation_density_scaling, false);
  height0_ = d.height0;
  volume0_ = d.volume0;
  next_output_ = d.next_output;
  strain_path_ = d.strain_path;
  last_eps1_ = d.last_eps1;
  prepared_void_ratio_ = d.prepared_void_ratio;
  prepared_void_ratio_interior_ = d.prepared_void_ratio_interior;
  loading_void_ratio_ = d.loading_void_ratio;
  loading_start_row_ = d.loading_start_row;
  next_snapshot_ = static_cast<std::size_t>(d.next_snapshot);
  settle_since_step_ = d.settle_since_step;
  sim_.settings.damping = scene_.*rule(stage_).damping;
  settle_anchor_time_ = d.settle_anchor_time;
  settle_anchor_void_ratio_ = d.settle_anchor_void_ratio;
  settle_void_ratio_steady_ = d.settle_void_ratio_steady != 0;
  unload_phase_ = static_cast<int>(d.unload_phase);
  grid_.grain_count = static_cast<std::size_t>(d.grain_count);
  grid_.cells_per_side = static_cast<int>(d.grid_cells);
  grid_.grid_spacing_m = d.grid_spacing;
  preparation_friction_deg_ = d.preparation_friction_deg;
  search_ = state.search;
  // Columns by name: a file lists them in its own order. State files made
  // before the column's rename call it friction_angle.
  for (auto& column : series_.columns()) {
    column.values.clear();
    for (const auto& saved : series.columns())
      if (saved.name == column.name ||
          (saved.name == "friction_angle" && column.name == std::string("interparticle_friction_angle")))
        column.values = saved.values;
  }
  snapshots_ = snapshots;
  loading_start_step_ = loading_start_step();
  if (stage_ == TestStage::loading || stage_ == TestStage::seating) set_loading_servo();
  if (stage_ == TestStage::seating) set_seating_servo();
}

void TriaxialDriver::restore_prepared(const SimulationState& st, const DriverState& d) {
  SeriesRecorder empty = series_;
  restore(st, d, empty, {});
  continue_prepared();
}

}  // namespace triax
