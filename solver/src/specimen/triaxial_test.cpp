#include "triaxial_test.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "../measurements/energy_health.hpp"
#include "../measurements/solid_volume.hpp"

namespace triax {

namespace {
constexpr int kWallsZ[2] = {static_cast<int>(WallId::z_min), static_cast<int>(WallId::z_max)};
constexpr std::int64_t kSettleCheckInterval = 200;  // steps between settle checks
constexpr int kFluctuationSteps = 50;               // fig. 8: displacement over n = 50 steps
}  // namespace

TriaxialTest::TriaxialTest(const TriaxialScene& scene) : scene_(scene) {
  if (scene_.threads > 0) omp_set_num_threads(scene_.threads);
  configure_simulation();
  declare_series();
}

void TriaxialTest::configure_simulation() {
  sim_.material = scene_.material;
  SimulationSettings& s = sim_.settings;
  s.damping = scene_.local_damping;
  s.time_step_safety_factor = scene_.time_step_safety_factor;
  s.coordination_bound = scene_.coordination_bound;
  s.max_overlap_fraction = scene_.max_overlap_fraction;
  s.time_step_s = scene_.time_step_s;
  s.track_energy = scene_.track_energy;
  s.track_sphere_orientation = scene_.track_sphere_orientation;
  // Of the smallest sphere (a cluster's smallest member, not the cluster):
  // the candidates are sphere pairs, so that is the scale the skin is for.
  s.skin_m = 0;
  s.skin_fraction = scene_.skin_fraction;
  sim_.walls.servo.gain = scene_.servo_gain;
  sim_.walls.servo.max_speed_m_s = scene_.preparation_wall_speed_m_s;
}

void TriaxialTest::generate(const Observer& observe, const SearchJournal* journal) {
  if (scene_.preparation_friction_search) {
    search_preparation_friction(observe, journal);
    return;
  }
  preparation_friction_deg_ = scene_.preparation_friction_deg;
  const double solid_volume = std::pow(scene_.side_m, 3) / (1.0 + scene_.void_ratio);
  const double spacing = scene_.grid_spacing_m > 0 ? scene_.grid_spacing_m : scene_.d_min_m + scene_.d_max_m;
  grid_ = generate_grid_specimen(sim_, Grading{scene_.d_min_m, scene_.d_max_m}, grain_kinds(scene_.grains),
                                 solid_volume, spacing, scene_.seed);
  // Stage 0: isotropic compression with the preparation friction; smooth walls.
  sim_.material.friction_angle_deg = preparation_friction_deg_;
  for (auto& w : sim_.walls.wall) {
    w.control = WallControl::stress;
    w.target_stress_Pa = scene_.confining_pressure_Pa;
    w.friction_angle_deg = 0;
  }
  sim_.initialise();
  sim_.scale_density(scene_.preparation_density_scaling);
  enter_stage(TestStage::compression);
  next_output_ = 0;
  record_row();
  next_output_ = scene_.output_interval_preparation_s;
}

void TriaxialTest::declare_series() {
  const char* columns[][2] = {
      {"time", "s"},
      {"step", "1"},
      {"stage", "1"},
      {"eps1", "1"},
      {"epsv", "1"},
      {"sigma1", "Pa"},
      {"sigma2", "Pa"},
      {"sigma3", "Pa"},
      {"void_ratio", "1"},
      {"void_ratio_interior", "1"},
      {"n_contacts", "1"},
      {"n_wall_contacts", "1"},
      {"coordination", "1"},
      {"E_el_normal", "J"},
      {"E_el_shear", "J"},
      {"E_el_roll", "J"},
      {"E_kin_trans", "J"},
      {"E_kin_rot", "J"},
      {"D_plastic_slide", "J"},
      {"D_plastic_roll", "J"},
      {"D_plastic", "J"},
      {"D_damping", "J"},
      {"W_boundary", "J"},
      {"box_x", "m"},
      {"box_y", "m"},
      {"box_z", "m"},
      {"friction_angle", "deg"},
  };
  for (const auto& c : columns) series_.declare(c[0], c[1]);
}

double TriaxialTest::eps1() const {
  return stage_ >= TestStage::loading ? (height0_ - sim_.walls.length(2)) / height0_ : 0.0;
}
double TriaxialTest::epsv() const {
  return stage_ >= TestStage::loading ? (sim_.walls.volume() - volume0_) / volume0_ : 0.0;
}
double TriaxialTest::void_ratio() const { return sim_.walls.volume() / sim_.solid_volume() - 1.0; }

// Interior: the box shrunk by d_max on every side, where the layering next to
// the flat walls has faded; solid volume from the parts of the spheres inside.
double TriaxialTest::void_ratio_interior() const {
  const double margin = scene_.d_max_m;
  Vec3 lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = sim_.walls.wall[2 * k].position_m + margin;
    hi[k] = sim_.walls.wall[2 * k + 1].position_m - margin;
    if (hi[k] <= lo[k]) return void_ratio();
  }
  const double solid = solid_volume_in_box(sim_.spheres, lo, hi, sim_.sphere_volume_weight());
  return solid > 0 ? (hi - lo).prod() / solid - 1.0 : void_ratio();
}

double TriaxialTest::targeted_void_ratio() const {
  return scene_.void_ratio_measure == "box" ? void_ratio() : void_ratio_interior();
}

namespace {
struct SearchContext {
  std::function<double(double)> f;
};
double call_search_function(double mu, void* ctx) { return static_cast<SearchContext*>(ctx)->f(mu); }
}  // namespace

void TriaxialTest::search_preparation_friction(const Observer& observe, const SearchJournal* journal) {
  const double target = scene_.void_ratio;
  const double tol = scene_.void_ratio_tolerance;
  std::optional<TriaxialTest> best;
  double best_error = 1e300;
  // One trial: a fresh specimen from the same seed, prepared with friction mu.
  std::optional<double> best_journal_mu;  // the best trial is one the journal holds
  auto trial = [&](double mu) {
    if (journal) {
      if (const std::optional<double> e = journal->lookup(mu)) {
        search_mu_.push_back(mu);
        search_e_.push_back(*e);
        if (std::abs(*e - target) < best_error) {
          best_error = std::abs(*e - target);
          best_journal_mu = mu;
          best.reset();
        }
        return *e - target;
      }
    }
    std::optional<TriaxialTest> resumed;
    if (journal && journal->resume_trial) resumed = journal->resume_trial(mu);
    TriaxialTest t = resumed ? std::move(*resumed) : TriaxialTest(trial_scene(mu));
    if (!resumed) {
      t.stop_after_preparation();
      t.generate();
    }
    while (t.advance(1000)) {
      if (journal && journal->checkpoint_trial) journal->checkpoint_trial(mu, t);
      if (observe) observe(t);
    }
    const double e = t.targeted_void_ratio();
    search_mu_.push_back(mu);
    search_e_.push_back(e);
    const bool is_best = std::abs(e - target) < best_error;
    if (journal) journal->record(mu, e, t, is_best);
    if (is_best) {
      best_error = std::abs(e - target);
      best_journal_mu.reset();
      best.emplace(std::move(t));
    }
    return e - target;
  };
  // Bracket: [0, mu] first (dense targets, as the paper did), widened to
  // [mu, search_max] (loose targets) when mu is not loose enough.
  double lo = 0.0, hi = std::min(scene_.material.friction_angle_deg, scene_.preparation_search_max_deg);
  if (hi <= 0) hi = scene_.preparation_search_max_deg;
  double f_lo = trial(lo);
  auto report = [&](const std::string& what) {
    std::ostringstream m;
    m << "preparation cannot reach " << scene_.void_ratio_measure << " e0 = " << target << ": " << what
      << " (trials mu_prep/e0:";
    for (std::size_t i = 0; i < search_mu_.size(); ++i) m << " " << search_mu_[i] << "/" << search_e_[i];
    m << ")";
    throw SimulationError(m.str());
  };
  if (std::abs(f_lo) > tol) {
    if (f_lo > 0)
      report("frictionless preparation already gives e0 = " + std::to_string(f_lo + target) +
             ", the densest reachable");
    double f_hi = trial(hi);
    if (std::abs(f_hi) > tol && f_hi < 0 && hi < scene_.preparation_search_max_deg) {
      lo = hi;
      f_lo = f_hi;
      hi = scene_.preparation_search_max_deg;
      f_hi = trial(hi);
    }
    if (std::abs(f_hi) > tol) {
      if (f_hi < 0)
        report("mu_prep = " + std::to_string(hi) + " deg gives only e0 = " + std::to_string(f_hi + target) +
               ", the loosest reachable");
      // Brent's method on e0(mu) - target in the bracket [lo, hi]. GSL
      // evaluates the bracket ends again; trials are deterministic, so a
      // cache answers those.
      std::vector<std::pair<double, double>> cache{{lo, f_lo}, {hi, f_hi}};
      SearchContext ctx{[&](double mu) {
        for (const auto& [m, f] : cache)
          if (m == mu) return f;
        const double f = trial(mu);
        cache.emplace_back(mu, f);
        return f;
      }};
      gsl_function fn{&call_search_function, &ctx};
      std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
          gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
      gsl_root_fsolver_set(solver.get(), &fn, lo, hi);
      for (int iter = 0; iter < 20 && best_error > tol; ++iter) {
        gsl_root_fsolver_iterate(solver.get());
        if (gsl_root_fsolver_x_upper(solver.get()) - gsl_root_fsolver_x_lower(solver.get()) < 0.01) break;
      }
      if (best_error > tol) report("the search closed in on mu_prep without meeting the tolerance");
    }
  }
  // Continue from the trial that met the target: stage 0 is done.
  if (!best && best_journal_mu) best.emplace(journal->load_best(*best_journal_mu));
  std::vector<double> mu = std::move(search_mu_), e = std::move(search_e_);
  const TriaxialScene scene = scene_;
  *this = std::move(*best);
  scene_ = scene;
  search_mu_ = std::move(mu);
  search_e_ = std::move(e);
  stop_after_preparation_ = false;
  enter_stage(TestStage::friction_switch);
  sim_.set_friction_angle(scene_.material.friction_angle_deg);
  settle_since_step_ = sim_.step_count();
  next_output_ = sim_.time();
}

double TriaxialTest::progress() const {
  if (stage_ == TestStage::done) return 1.0;
  if (stage_ < TestStage::loading) return 0.0;
  const double path_total = scene_.target_strain + (scene_.unload_at_strain > 0 ? 2 * scene_.unload_by_strain : 0.0);
  return std::clamp(strain_path_ / path_total, 0.0, 1.0);
}

double TriaxialTest::inertial_number() const {
  // I = strain rate x d50 x sqrt(rho / p)
  const double rate = scene_.loading_speed_m_s / scene_.side_m;
  const double d50 = 0.5 * (scene_.d_min_m + scene_.d_max_m);
  const double density = scene_.material.density_kg_m3 * scene_.loading_density_scaling;
  return rate * d50 * std::sqrt(density / scene_.confining_pressure_Pa);
}

void TriaxialTest::record_row() {
  const EnergySnapshot e = sim_.energy_state();
  const EnergyLedger& l = sim_.ledger();
  check_energy_health(e, l,
                      {series_.rows(), sim_.step_count(), scene_.track_energy, scene_.material.contact_modulus_Pa,
                       scene_.confining_pressure_Pa, scene_.max_overlap_fraction});
  const double contacts = static_cast<double>(sim_.contact_count());
  const WallBox& b = sim_.walls;
  auto mean_stress = [&](int axis) { return 0.5 * (b.normal_stress(2 * axis) + b.normal_stress(2 * axis + 1)); };
  series_.row()(sim_.time())(static_cast<double>(sim_.step_count()))(static_cast<double>(stage_))(eps1())(epsv())(
      mean_stress(2))(mean_stress(0))(mean_stress(1))(void_ratio())(void_ratio_interior())(
      contacts)(static_cast<double>(sim_.wall_contact_count()))(
      2.0 * contacts / static_cast<double>(sim_.grain_count()))(e.elastic_normal)(e.elastic_shear)(e.elastic_roll)(
      e.kinetic_trans)(e.kinetic_rot)(l.plastic_slide)(l.plastic_roll)(l.plastic())(l.damping)(l.boundary_work)(
      b.length(0))(b.length(1))(b.length(2))(sim_.material.friction_angle_deg);
}

// Time for a p-wave to cross the specimen (contact modulus, the masses of the
// current stage: density scaling slows the waves down).
double TriaxialTest::wave_crossing_s() const {
  return scene_.side_m / std::sqrt(scene_.material.contact_modulus_Pa / sim_.material.density_kg_m3);
}

// Settled: every wall stress within tolerance of sigma_c, and either the
// kinetic energy is negligible (E_kin < ratio E_el) or the box void ratio has
// changed by less than settle_void_ratio_change over the last window of
// settle_window_crossings p-wave crossings while E_kin < 10 ratio E_el.
// The second branch is for frictionless packings, whose slow creep modes keep
// E_kin/E_el near 1e-3 long after the void ratio has stopped moving.
bool TriaxialTest::settled() {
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
    if (std::abs(sim_.walls.normal_stress(w) - target) > scene_.settle_stress_tolerance * target) return false;
  const EnergySnapshot e = sim_.energy_state();
  if (e.kinetic() < scene_.settle_kinetic_ratio * e.elastic()) return true;
  return settle_void_ratio_steady_ && e.kinetic() < 10 * scene_.settle_kinetic_ratio * e.elastic();
}

// Stage 0 may use its own damping (preparation.local_damping): it only has to
// bring the packing to rest; stage 1 uses numerics.local_damping; the loading
// may use its own (loading.local_damping), so that runs differing only in it
// start from one specimen.
double TriaxialTest::stage_damping(TestStage stage) const {
  switch (stage) {
    case TestStage::compression:
      return scene_.preparation_damping;
    case TestStage::friction_switch:
      return scene_.local_damping;
    default:
      return scene_.loading_damping;
  }
}

void TriaxialTest::enter_stage(TestStage stage) {
  stage_ = stage;
  sim_.settings.damping = stage_damping(stage);
  settle_anchor_time_ = -1;
  settle_void_ratio_steady_ = false;
}

void TriaxialTest::set_platen_speed(double shortening_speed) {
  // Top and bottom move toward each other, each at half the shortening rate.
  sim_.walls.wall[kWallsZ[0]].velocity_m_s = 0.5 * shortening_speed;
  sim_.walls.wall[kWallsZ[1]].velocity_m_s = -0.5 * shortening_speed;
}

// A dilating specimen pushes each lateral wall out at up to about
// (1 + tan psi)/2 of the platen speed; twice the loading speed leaves room.
double TriaxialTest::lateral_speed_cap() const {
  return scene_.lateral_max_speed_m_s > 0 ? scene_.lateral_max_speed_m_s : 2.0 * scene_.loading_speed_m_s;
}

void TriaxialTest::begin_loading() {
  enter_stage(TestStage::loading);
  // Loading-stage numerics (one prepared specimen, several steps or masses):
  // from the preparation's masses to the loading's.
  sim_.scale_density(scene_.loading_density_scaling / scene_.preparation_density_scaling);
  sim_.set_time_step_safety_factor(scene_.loading_time_step_safety_factor);
  height0_ = sim_.walls.length(2);
  volume0_ = sim_.walls.volume();
  loading_void_ratio_ = void_ratio();
  for (int w : kWallsZ) {
    sim_.walls.wall[w].control = WallControl::velocity;
    sim_.set_wall_friction(w, scene_.top_bottom_friction_deg);
  }
  for (int w = 0; w < 4; ++w) sim_.set_wall_friction(w, scene_.lateral_friction_deg);
  sim_.walls.servo.max_speed_m_s = lateral_speed_cap();
  sim_.walls.servo.gain = scene_.loading_servo_gain;
  set_platen_speed(scene_.loading_speed_m_s);
  strain_path_ = 0;
  last_eps1_ = 0;
  loading_start_row_ = static_cast<std::int64_t>(series_.rows());
  record_row();
  next_output_ = scene_.output_interval_strain;
  next_snapshot_ = 0;
}

void TriaxialTest::take_snapshot() {
  Snapshot s;
  s.eps1 = eps1();
  s.time = sim_.time();
  s.step = sim_.step_count();
  for (int k = 0; k < 3; ++k) {
    s.box_min[k] = sim_.walls.wall[2 * k].position_m;
    s.box_max[k] = sim_.walls.wall[2 * k + 1].position_m;
  }
  const SphereStore& sp = sim_.spheres;
  s.position = sp.position;
  s.velocity = sp.velocity;
  s.angular_velocity = sp.angular_velocity;
  s.orientation = sp.orientation;
  s.radius = sp.radius;
  if (!sim_.clusters.empty()) s.cluster.assign(sp.owner.begin(), sp.owner.end());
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
  snapshots_.push_back(std::move(s));
  fluctuation_start_ = sp.position;
  fluctuation_box_min_ = snapshots_.back().box_min;
  fluctuation_box_max_ = snapshots_.back().box_max;
  fluctuation_end_step_ = sim_.step_count() + kFluctuationSteps;
}

void TriaxialTest::finish_fluctuation(Snapshot& s) {
  Vec3 lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = sim_.walls.wall[2 * k].position_m;
    hi[k] = sim_.walls.wall[2 * k + 1].position_m;
  }
  const Vec3 c0 = 0.5 * (fluctuation_box_min_ + fluctuation_box_max_), c1 = 0.5 * (lo + hi);
  const Vec3 stretch = (hi - lo).cwiseQuotient(fluctuation_box_max_ - fluctuation_box_min_);
  s.displacement_fluctuation.resize(fluctuation_start_.size());
  for (std::size_t i = 0; i < fluctuation_start_.size(); ++i) {
    const Vec3& x0 = fluctuation_start_[i];
    const Vec3 affine = c1 + (x0 - c0).cwiseProduct(stretch);
    s.displacement_fluctuation[i] = sim_.spheres.position[i] - affine;
  }
  s.fluctuation_steps = kFluctuationSteps;
  fluctuation_end_step_ = -1;
}

bool TriaxialTest::advance(std::int64_t max_steps) {
  for (std::int64_t n = 0; n < max_steps && stage_ != TestStage::done; ++n) {
    sim_.step();
    switch (stage_) {
      case TestStage::compression:
      case TestStage::friction_switch: {
        if (sim_.time() >= next_output_) {
          record_row();
          next_output_ += scene_.output_interval_preparation_s;
        }
        if (sim_.step_count() % kSettleCheckInterval != 0) break;
        // A settled state must also have lasted a few wave crossings after a
        // friction change (p-wave speed from the contact modulus).
        const double crossing = wave_crossing_s();
        const bool long_enough = sim_.time() - settle_since_step_ * sim_.time_step() > 3 * crossing;
        if (long_enough && settled()) {
          if (stage_ == TestStage::compression) {
            prepared_void_ratio_ = void_ratio();
            prepared_void_ratio_interior_ = void_ratio_interior();
            if (stop_after_preparation_) {
              record_row();
              stage_ = TestStage::done;
              return false;
            }

            enter_stage(TestStage::friction_switch);
            sim_.set_friction_angle(scene_.material.friction_angle_deg);
            settle_since_step_ = sim_.step_count();
          } else {
            begin_loading();
          }
        } else if (sim_.time() > scene_.preparation_max_time_s) {
          std::ostringstream m;
          const EnergySnapshot e = sim_.energy_state();
          m << "the " << test_stage_name(stage_)
            << " stage did not settle within preparation.max_time_s = " << scene_.preparation_max_time_s
            << " s (E_kin/E_el = " << e.kinetic() / std::max(e.elastic(), 1e-300) << ", wall stresses";
          for (int w = 0; w < kWallCount; ++w) m << " " << sim_.walls.normal_stress(w);
          m << " Pa)";
          throw SimulationError(m.str());
        }
        break;
      }
      case TestStage::loading: {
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
            set_platen_speed(-scene_.loading_speed_m_s);
          } else if (unload_phase_ == 1 && e1 <= scene_.unload_at_strain - scene_.unload_by_strain) {
            unload_phase_ = 2;
            set_platen_speed(scene_.loading_speed_m_s);
          }
        }
        if (unload_phase_ != 1 && e1 >= scene_.target_strain && fluctuation_end_step_ < 0) {
          record_row();
          stage_ = TestStage::done;
        }
        break;
      }
      case TestStage::done:
        break;
    }
  }
  return stage_ != TestStage::done;
}

TriaxialTest::DriverState TriaxialTest::driver_state() const {
  DriverState d;
  d.stage = static_cast<int>(stage_);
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
  d.search_mu = search_mu_;
  d.search_e = search_e_;
  return d;
}

void TriaxialTest::restore(const SimulationState& st, const DriverState& d, const SeriesRecorder& series,
                           const std::vector<Snapshot>& snapshots) {
  sim_.restore_state(st);
  stage_ = static_cast<TestStage>(d.stage);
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
  sim_.settings.damping = stage_damping(stage_);
  settle_anchor_time_ = d.settle_anchor_time;
  settle_anchor_void_ratio_ = d.settle_anchor_void_ratio;
  settle_void_ratio_steady_ = d.settle_void_ratio_steady != 0;
  unload_phase_ = d.unload_phase;
  grid_.grain_count = static_cast<std::size_t>(d.grain_count);
  grid_.cells_per_side = static_cast<int>(d.grid_cells);
  grid_.grid_spacing_m = d.grid_spacing;
  preparation_friction_deg_ = d.preparation_friction_deg;
  search_mu_ = d.search_mu;
  search_e_ = d.search_e;
  // Columns by name: a file lists them in its own order.
  for (auto& column : series_.columns()) {
    column.values.clear();
    for (const auto& saved : series.columns())
      if (saved.name == column.name) column.values = saved.values;
  }
  snapshots_ = snapshots;
  if (stage_ == TestStage::loading) {
    sim_.walls.servo.max_speed_m_s = lateral_speed_cap();
    sim_.walls.servo.gain = scene_.loading_servo_gain;
  }
}

void TriaxialTest::restore_prepared(const SimulationState& st, const DriverState& d) {
  SeriesRecorder empty = series_;
  restore(st, d, empty, {});
  // The prepared specimen ends stage 0: switch friction and settle (stage 1).
  enter_stage(TestStage::friction_switch);
  sim_.set_friction_angle(scene_.material.friction_angle_deg);
  settle_since_step_ = sim_.step_count();
  next_output_ = sim_.time();
}

}  // namespace triax
