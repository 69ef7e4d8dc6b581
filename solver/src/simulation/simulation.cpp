#include "simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "../integration/local_damping.hpp"
#include "../integration/time_step.hpp"
#include "../measurements/deterministic_sum.hpp"
#include "body_order.hpp"

namespace triax {

namespace {
class StageClock {
 public:
  explicit StageClock(std::array<double, kStageCount>& acc) : acc_(acc), t_(std::chrono::steady_clock::now()) {}
  void lap(Stage s) {
    const auto now = std::chrono::steady_clock::now();
    acc_[s] += std::chrono::duration<double>(now - t_).count();
    t_ = now;
  }

 private:
  std::array<double, kStageCount>& acc_;
  std::chrono::steady_clock::time_point t_;
};
}  // namespace

std::size_t Simulation::add_cluster(int shape_index, double d, const Vec3& x, const Quat& q) {
  const ClusterShape& shape = ShapeLibrary::instance().shapes().at(static_cast<std::size_t>(shape_index));
  const UnionMassProperties& u = shape.mass();  // unit diameter, unit density
  const double rho = material.density_kg_m3;
  const std::size_t c = clusters.size();
  if (clusters.member_begin.empty()) clusters.member_begin.push_back(static_cast<std::int32_t>(spheres.size()));
  clusters.position.push_back(x);
  clusters.velocity.push_back(Vec3::Zero());
  clusters.angular_momentum.push_back(Vec3::Zero());
  clusters.orientation.push_back(q.normalized());
  clusters.shape.push_back(shape_index);
  clusters.grain_diameter.push_back(d);
  const double volume = u.volume * d * d * d;
  clusters.volume.push_back(volume);
  clusters.mass.push_back(rho * volume);
  clusters.inverse_mass.push_back(1.0 / (rho * volume));
  const Vec3 inertia = rho * std::pow(d, 5) * u.principal_moments;
  clusters.principal_inertia.push_back(inertia);
  clusters.inverse_principal_inertia.push_back(inertia.cwiseInverse());
  clusters.force.push_back(Vec3::Zero());
  clusters.torque.push_back(Vec3::Zero());
  // Members in the principal frame of the computed union (the library's
  // frame is principal only to the precision of its stored digits).
  for (const MemberSphere& m : shape.members) {
    const Vec3 offset = d * (u.principal_axes.transpose() * (m.centre - u.centre_of_mass));
    clusters.member_offset.push_back(offset);
    spheres.add(x + clusters.orientation[c] * offset, d * m.radius, rho, static_cast<std::int32_t>(c));
  }
  clusters.member_begin.push_back(static_cast<std::int32_t>(spheres.size()));
  return c;
}

// The critical step of the current bodies (spheres, and clusters if any).
double Simulation::critical_step() const {
  return std::visit(
      [&](const auto& law) {
        double dt = critical_time_step(spheres, law, settings.coordination_bound, settings.collision_steps);
        if (!clusters.empty())
          dt = std::min(dt, critical_time_step(clusters, spheres, law, settings.coordination_bound));
        return dt;
      },
      law_);
}

void Simulation::initialise() {
  if (spheres.size() == 0) throw SimulationError("the scene has no bodies");
  if (const MaterialProblem p = material_problem(material)) throw SimulationError(p.key + ": " + p.what);
  if (material.twisting != Twisting::with_rolling && !material.has_rolling_resistance())
    throw SimulationError("material.twisting off or separate splits the contact moment: it needs rolling resistance");
  if (material.moment_form != MomentForm::incremental && !material.has_rolling_resistance())
    throw SimulationError("material.moment_form total is a form of the contact moment: it needs rolling resistance");
  if (material.twisting == Twisting::separate &&
      !(material.twisting_stiffness_coefficient > 0 && material.twisting_limit_coefficient > 0))
    throw SimulationError("material.twisting separate needs twisting stiffness and limit coefficients > 0");
  law_ = make_contact_law(material, settings.max_overlap_fraction);

  dt_ = settings.time_step_s > 0 ? settings.time_step_s : settings.time_step_safety_factor * critical_step();
  volume_weight_.assign(spheres.size(), 1.0);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    double members = 0;
    for (std::int32_t i = clusters.member_begin[c]; i < clusters.member_begin[c + 1]; ++i)
      members += 4.0 / 3.0 * kPi * std::pow(spheres.radius[i], 3);
    for (std::int32_t i = clusters.member_begin[c]; i < clusters.member_begin[c + 1]; ++i)
      volume_weight_[i] = clusters.volume[c] / members;
  }
  cluster_damping_work_.assign(clusters.size(), 0.0);
  cluster_damping_after_t_.assign(clusters.size(), 0.0);
  neighbors_.set_skin(settings.skin_m > 0 ? settings.skin_m : settings.skin_fraction * spheres.min_radius());
  neighbors_.set_parallel_minimum(settings.parallel_minimum);
  set_friction_angle(material.friction_angle_deg);
  for (int w = 0; w < kWallCount; ++w) walls.set_friction(w, walls.wall[w].friction_angle_deg);
  body_damping_work_.assign(spheres.size(), 0.0);
  body_damping_after_t_.assign(spheres.size(), 0.0);
  rebuild_neighbors();
  initialised_ = true;
  // Energy the scene starts with: kinetic plus the elastic energy of any
  // initial overlaps (no contact has been evaluated yet).
  double elastic = 0;
  std::visit(
      [&](const auto& law) {
        for (std::size_t p = 0; p < pairs_.size(); ++p) {
          const double ra = spheres.radius[pairs_.a[p]], rb = spheres.radius[pairs_.b[p]];
          const double u = ra + rb - (spheres.position[pairs_.b[p]] - spheres.position[pairs_.a[p]]).norm();
          if (u > 0) elastic += law.normal_energy(ra, rb, u);
        }
      },
      law_);
  energy_supplied_floor_ = elastic + kinetic_energy();
}

void Simulation::set_skin(double skin_m) {
  if (!initialised_) initialise();
  settings.skin_m = skin_m;
  neighbors_.set_skin(skin_m);
  rebuild_neighbors();
}

void Simulation::scale_density(double factor, bool keep_kinetic_energy) {
  if (!initialised_) initialise();
  if (factor == 1.0) return;
  // Without keep_kinetic_energy (a restored state) the velocities stay as saved.
  const double slow = keep_kinetic_energy ? 1.0 / std::sqrt(factor) : 1.0;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    spheres.mass[i] *= factor;
    spheres.inertia[i] *= factor;
    spheres.inverse_mass[i] /= factor;
    spheres.inverse_inertia[i] /= factor;
  }
  for (std::size_t i = 0; i < spheres.first_member(); ++i) {
    spheres.velocity[i] *= slow;
    spheres.angular_velocity[i] *= slow;
  }
  material.density_kg_m3 *= factor;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    clusters.mass[c] *= factor;
    clusters.inverse_mass[c] /= factor;
    clusters.principal_inertia[c] *= factor;
    clusters.inverse_principal_inertia[c] /= factor;
    clusters.velocity[c] *= slow;
    if (keep_kinetic_energy) clusters.angular_momentum[c] *= factor * slow;  // L = I w: I x f, w / sqrt(f)
    place_members(c, clusters.orientation[c]);
  }
  // A restored state carries its own dt; otherwise the critical step has
  // grown by sqrt(factor) and the step follows (unless it is fixed).
  if (keep_kinetic_energy && settings.time_step_s <= 0) dt_ = settings.time_step_safety_factor * critical_step();
}

void Simulation::set_time_step_safety_factor(double safety_factor) {
  if (!initialised_) initialise();
  if (safety_factor <= 0) return;
  settings.time_step_safety_factor = safety_factor;
  dt_ = safety_factor * critical_step();
}

void Simulation::set_friction_angle(double degrees) {
  material.friction_angle_deg = degrees;
  tan_friction_ = std::tan(degrees_to_radians(degrees));
}

void Simulation::set_wall_friction(int w, double degrees) { walls.set_friction(w, degrees); }

void Simulation::add_boundary(std::unique_ptr<Boundary> b) {
  if (!initialised_) initialise();
  added_boundaries_.items.push_back(std::move(b));
  rebuild_neighbors();
}

void Simulation::retire_lateral_walls() {
  for (int w = 0; w < kWallCount; ++w)
    if (wall_axis(w) != 2) walls.wall[w].control = WallControl::retired;
  rebuild_neighbors();  // drops their contacts
}

// The candidate lists and, with them, the per-entry loads (zero until a
// pair touches: the next contact stage writes every touching pair's).
void Simulation::rebuild_neighbors() {
  neighbors_.build(spheres, pairs_);
  for (Boundary* b : boundaries()) b->build_candidates(spheres, neighbors_.skin_m());
  pair_load_.assign(neighbors_.body_pair_entry.size(), BodyLoad{});
  pair_stiffness_.clear();
  std::visit(
      [&](const auto& law) {
        if constexpr (std::decay_t<decltype(law)>::kStiffnessOfRadiiOnly) {
          pair_stiffness_.resize(pairs_.size());
          for (std::size_t p = 0; p < pairs_.size(); ++p)
            pair_stiffness_[p] = law.pair_stiffness(spheres.radius[pairs_.a[p]], spheres.radius[pairs_.b[p]], 0.0);
        }
      },
      law_);
}

void Simulation::step() {
  if (!initialised_) initialise();
  std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        settings.track_energy ? step_impl<Law, true>(law) : step_impl<Law, false>(law);
      },
      law_);
  if (settings.stability_check_interval > 0 && step_ % settings.stability_check_interval == 0) check_stability();
}

BoundaryStepInputs Simulation::boundary_inputs() const {
  return {spheres, law_, dt_, settings.damping, settings.track_energy, settings.parallel_minimum};
}

template <class Law, bool Energy>
void Simulation::step_impl(const Law& law) {
  StageClock clock(stage_seconds_);
  const double moved = neighbors_.max_displacement(spheres);
  bool rebuild = neighbors_.needs_rebuild(moved);
  for (const Boundary* b : boundaries()) rebuild = rebuild || b->needs_rebuild(moved, neighbors_.skin_m());
  if (rebuild) rebuild_neighbors();
  clock.lap(kNeighbors);
  evaluate_pair_contacts<Law, Energy>(law);
  const BoundaryStepInputs in = boundary_inputs();
  for (Boundary* b : boundaries()) b->evaluate_contacts(in);
  clock.lap(kContacts);
  // The number of boundaries is a compile-time count in the assembly loop
  // for the usual ones (0: counted at run time).
  switch (boundaries().size()) {
    case 1:
      assemble_forces<Energy, 1>();
      break;
    case 2:
      assemble_forces<Energy, 2>();
      break;
    default:
      assemble_forces<Energy, 0>();
  }
  clock.lap(kAssemble);
  for (Boundary* b : boundaries()) b->control(in, ledger_);
  clock.lap(kWalls);
  integrate<Energy>();
  for (Boundary* b : boundaries()) b->advance(dt_);
  clock.lap(kIntegrate);
  time_ += dt_;
  ++step_;
}

template <class Law, bool Energy>
[[gnu::flatten]] void Simulation::evaluate_pair_contacts(const Law& law) {
  const std::size_t np = pairs_.size();
  // Plain pointers: the loops below store through other pointers, which the
  // compiler could not otherwise tell apart from the vectors' own fields.
  const Vec3* x = spheres.position.data();
  const Vec3* v = spheres.velocity.data();
  const Vec3* w = spheres.angular_velocity.data();
  const double* rad = spheres.radius.data();
  const BodyId* pair_a = pairs_.a.data();
  const BodyId* pair_b = pairs_.b.data();
  ContactHistory* history = pairs_.history.data();
  std::uint8_t* active = pairs_.active.data();
  const double dt = dt_, tan_mu = tan_friction_, eta = material.rolling_limit_coefficient;
  const double eta_twist = material.twisting_limit_coefficient;  // read by Twisting::separate only
  const RollingLimitRadius cap_radius = material.rolling_limit_radius;
  const std::int32_t* slot = neighbors_.pair_entry_slot.data();
  BodyLoad* load = pair_load_.data();
  const ContactStiffness* stiffness = pair_stiffness_.data();
  // The pairs go in blocks: each block first lists its touching pairs, in
  // order, then runs the law on that list. Listing without a branch (every
  // pair is written, the count advances by 0 or 1) spares the mispredicted
  // jump that a test per candidate costs: near half of them do not touch, in
  // no pattern a predictor can learn. Each pair's result is its own, so
  // neither the blocks nor the threads change any bit.
  constexpr std::size_t kBlock = 256;
  const std::size_t blocks = (np + kBlock - 1) / kBlock;
  const std::size_t parallel_minimum = settings.parallel_minimum;
  if constexpr (Energy) block_opening_.assign(2 * blocks, 0.0);
#pragma omp parallel for schedule(static) if (np >= parallel_minimum)
  for (std::size_t block = 0; block < blocks; ++block) {
    const std::size_t begin = block * kBlock, end = std::min(np, begin + kBlock);
    std::array<std::int32_t, kBlock> list, opened;
    std::size_t count = 0, n_opened = 0;
    for (std::size_t p = begin; p < end; ++p) {
      const BodyId a = pair_a[p], b = pair_b[p];
      const double reach = rad[a] + rad[b];
      // Not touching: d.d >= reach^2 (so a NaN distance counts as touching, as it always has).
      const unsigned touches = !((x[b] - x[a]).squaredNorm() >= reach * reach);
      list[count] = static_cast<std::int32_t>(p);
      count += touches;
      // Pairs that were touching and are not any more, listed the same way.
      opened[n_opened] = static_cast<std::int32_t>(p);
      n_opened += active[p] & (touches ^ 1u);
    }
    // A contact that opens is reset once: a pair that is not touching
    // already holds zeros.
    double opening_slide = 0, opening_roll = 0;
    for (std::size_t k = 0; k < n_opened; ++k) {
      const std::size_t p = static_cast<std::size_t>(opened[k]);
      if constexpr (Energy) {
        // Its tangential and moment springs: their caps (mu Fn, eta R Fn)
        // fall to zero with the normal force as the contact opens, so what
        // they held is dissipated by slip (and leaves E_el here).
        const auto e = law.pair_elastic_energy(history[p], rad[pair_a[p]], rad[pair_b[p]]);
        opening_slide += e.shear;
        opening_roll += e.rolling + e.twisting;
      }
      active[p] = 0;
      history[p].normal_force = 0;
      load[slot[2 * p]] = BodyLoad{};
      load[slot[2 * p + 1]] = BodyLoad{};
    }
    if constexpr (Energy) {
      block_opening_[2 * block] = opening_slide;
      block_opening_[2 * block + 1] = opening_roll;
    }
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = static_cast<std::size_t>(list[k]);
      const BodyId a = pair_a[p], b = pair_b[p];
      const Vec3 d = x[b] - x[a];
      const double reach = rad[a] + rad[b];
      const double dist = std::sqrt(d.squaredNorm());
      ContactKinematics kin;
      kin.normal = d / dist;
      kin.overlap = reach - dist;
      kin.lever_a = rad[a] - 0.5 * kin.overlap;
      kin.lever_b = rad[b] - 0.5 * kin.overlap;
      kin.velocity_a = v[a];
      kin.velocity_b = v[b];
      kin.angular_velocity_a = w[a];
      kin.angular_velocity_b = w[b];
      const bool is_new = !active[p];
      active[p] = 1;
      ContactHistory& h = history[p];
      ContactStiffness s;
      if constexpr (Law::kStiffnessOfRadiiOnly)
        s = stiffness[p];  // the same bits: the same function of the same radii
      else
        s = law.pair_stiffness(rad[a], rad[b], kin.overlap);
      const ContactResult r =
          law.template evaluate<Energy>(kin, s, tan_mu, moment_cap_lever(eta, cap_radius, rad[a], rad[b]), dt, is_new,
                                        h, moment_cap_lever(eta_twist, cap_radius, rad[a], rad[b]));
      const ContactTorques t = contact_torques(kin, r);
      BodyLoad& on_a = load[slot[2 * p]];
      BodyLoad& on_b = load[slot[2 * p + 1]];
      on_a.force = -r.force_on_b;
      on_b.force = r.force_on_b;
      on_a.torque = t.on_a;
      on_b.torque = t.on_b;
      if constexpr (Energy) {  // half to each body
        on_a.plastic_slide = on_b.plastic_slide = 0.5 * r.plastic_slide;
        on_a.plastic_roll = on_b.plastic_roll = 0.5 * r.plastic_roll;
      }
    }
  }
  if constexpr (Energy) {
    ledger_.plastic_slide += deterministic_sum(blocks, [&](std::size_t k) { return block_opening_[2 * k]; });
    ledger_.plastic_roll += deterministic_sum(blocks, [&](std::size_t k) { return block_opening_[2 * k + 1]; });
  }
}

template <bool Energy, int Boundaries>
[[gnu::flatten]] void Simulation::assemble_forces() {
  const std::size_t n = spheres.size();
  const auto& off = neighbors_.body_pair_offset;
  const BodyLoad* load = pair_load_.data();
  // The boundaries' slots as plain arrays, read after the pair loads.
  std::conditional_t<(Boundaries > 0), std::array<BoundaryLoadView, Boundaries>, std::vector<BoundaryLoadView>>
      boundary_load{};
  if constexpr (Boundaries == 0) boundary_load.resize(boundaries().size());
  const int count = Boundaries > 0 ? Boundaries : static_cast<int>(boundary_load.size());
  for (int k = 0; k < count; ++k) boundary_load[k] = boundaries()[k]->loads();
  std::vector<double>& slide = body_plastic_slide_;
  std::vector<double>& roll = body_plastic_roll_;
  if constexpr (Energy) {
    slide.resize(n);
    roll.resize(n);
  }
  const std::size_t parallel_minimum = settings.parallel_minimum;
#pragma omp parallel for schedule(static) if (n >= parallel_minimum)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    double ds = 0, dr = 0;
    // In increasing pair order; pairs not touching add exact zeros.
    for (std::int32_t e = off[i]; e < off[i + 1]; ++e) {
      f += load[e].force;
      t += load[e].torque;
      if constexpr (Energy) {
        ds += load[e].plastic_slide;
        dr += load[e].plastic_roll;
      }
    }
    for (int k = 0; k < count; ++k) {
      const BoundaryLoadView& bl = boundary_load[k];
      for (std::int32_t q = bl.sphere_offset[i]; q < bl.sphere_offset[i + 1]; ++q) {
        if (!bl.active[q]) continue;
        const BoundaryLoad& r = bl.load[q];
        f += r.force_on_sphere;
        t += r.torque_on_sphere;
        if constexpr (Energy) ds += r.dissipation_slide;
      }
    }
    spheres.force[i] = f;
    spheres.torque[i] = t;
    if constexpr (Energy) {
      slide[i] = ds;
      roll[i] = dr;
    }
  }
  if constexpr (Energy) {
    ledger_.plastic_slide += deterministic_sum(n, [&](std::size_t i) { return slide[i]; });
    ledger_.plastic_roll += deterministic_sum(n, [&](std::size_t i) { return roll[i]; });
  }
}

template <bool Energy, bool Orientation>
[[gnu::flatten]] void Simulation::integrate_spheres() {
  const std::size_t n = spheres.first_member();
  const double dt = dt_, alpha = settings.damping;
  auto& x = spheres.position;
  auto& v = spheres.velocity;
  auto& w = spheres.angular_velocity;
  const std::size_t parallel_minimum = settings.parallel_minimum;
#pragma omp parallel for schedule(static) if (n >= parallel_minimum)
  for (std::size_t i = 0; i < n; ++i) {
    const double im = spheres.inverse_mass[i], ii = spheres.inverse_inertia[i];
    const Vec3 f = spheres.force[i], t = spheres.torque[i];
    Vec3 fd, td;
    // Local non-viscous damping, per component, against the sign of the
    // velocity at time t (estimated from the half-step velocity).
    for (int k = 0; k < 3; ++k) {
      fd[k] = f[k] - local_damping(alpha, f[k], v[i][k] + 0.5 * dt * im * f[k]);
      td[k] = t[k] - local_damping(alpha, t[k], w[i][k] + 0.5 * dt * ii * t[k]);
    }
    const Vec3 v_new = v[i] + dt * im * fd;
    const Vec3 w_new = w[i] + dt * ii * td;
    if constexpr (Energy) {
      body_damping_work_[i] = -0.5 * dt * ((fd - f).dot(v[i] + v_new) + (td - t).dot(w[i] + w_new));
      body_damping_after_t_[i] = -0.5 * dt * ((fd - f).dot(v_new) + (td - t).dot(w_new));
    }
    v[i] = v_new;
    w[i] = w_new;
    x[i] += dt * v_new;
    if constexpr (Orientation) {
      // Orientation: rotate by the angle w dt about w (first-order quaternion
      // increment, renormalised; a sphere's physics does not depend on it).
      const Vec3 half = 0.5 * dt * w_new;
      Quat q = Quat(1.0, half.x(), half.y(), half.z()) * spheres.orientation[i];
      q.normalize();
      spheres.orientation[i] = q;
    }
    // Keep the damped resultants: they give the velocities before the kick,
    // which the kinetic energy at time t needs.
    spheres.force[i] = fd;
    spheres.torque[i] = td;
  }
  if constexpr (Energy) {
    ledger_.damping += deterministic_sum(n, [&](std::size_t i) { return body_damping_work_[i]; });
    damping_after_t_J_ = deterministic_sum(n, [&](std::size_t i) { return body_damping_after_t_[i]; });
  }
}

template <bool Energy>
void Simulation::integrate() {
  settings.track_sphere_orientation ? integrate_spheres<Energy, true>() : integrate_spheres<Energy, false>();
  if (!clusters.empty()) integrate_clusters<Energy>();
}

namespace {
// Rotation by the rotation vector theta (angle |theta| about its direction).
// A grain turns by far less than 1e-2 rad in a step: there the series of
// cos(x/2) and sin(x/2)/x to x^4 are exact to rounding (the next terms are
// below 3e-17 relative) and cost no sin or cos.
inline Quat rotation(const Vec3& theta) {
  const double x2 = theta.squaredNorm();
  if (x2 < 1e-4) {
    const double c = 1.0 - x2 / 8.0 + x2 * x2 / 384.0;
    const double s = 0.5 - x2 / 48.0 + x2 * x2 / 3840.0;  // sin(x/2) / x
    return Quat(c, s * theta.x(), s * theta.y(), s * theta.z());
  }
  const double angle = std::sqrt(x2);
  return Quat(Eigen::AngleAxisd(angle, theta / angle));
}
}  // namespace

// Rigid clusters: resultants about the centre of mass, local damping on
// their components, then leapfrog for the momentum and angular momentum L
// (global frame). The orientation advances by the angular velocity at the
// half step, I^-1 L at an orientation predicted to t + dt/2 (second order;
// a torque-free cluster keeps L exactly and its energy to O(dt^2)).
template <bool Energy>
void Simulation::integrate_clusters() {
  const std::size_t nc = clusters.size();
  const double dt = dt_, alpha = settings.damping;
  ClusterStore& c = clusters;
  const std::size_t parallel_minimum = settings.parallel_minimum;
#pragma omp parallel for schedule(static) if (nc >= parallel_minimum)
  for (std::size_t k = 0; k < nc; ++k) {
    const Vec3 X = c.position[k];
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (std::int32_t i = c.member_begin[k]; i < c.member_begin[k + 1]; ++i) {
      f += spheres.force[i];
      t += spheres.torque[i] + (spheres.position[i] - X).cross(spheres.force[i]);
    }
    const double im = c.inverse_mass[k];
    const Vec3& inv_i = c.inverse_principal_inertia[k];
    const Quat q = c.orientation[k];
    const Mat3 R = q.toRotationMatrix();  // one matrix serves the angular velocities at q
    const Vec3 v = c.velocity[k], L = c.angular_momentum[k];
    const Vec3 v_mid = v + 0.5 * dt * im * f;
    const Vec3 w_mid = ClusterStore::angular_velocity(R, inv_i, L + 0.5 * dt * t);
    Vec3 fd, td;
    for (int a = 0; a < 3; ++a) {
      fd[a] = f[a] - local_damping(alpha, f[a], v_mid[a]);
      td[a] = t[a] - local_damping(alpha, t[a], w_mid[a]);
    }
    const Vec3 v_new = v + dt * im * fd;
    const Vec3 L_new = L + dt * td;
    if constexpr (Energy) {
      const Vec3 w_old = ClusterStore::angular_velocity(R, inv_i, L);
      const Vec3 w_new = ClusterStore::angular_velocity(R, inv_i, L_new);
      cluster_damping_work_[k] = -0.5 * dt * ((fd - f).dot(v + v_new) + (td - t).dot(w_old + w_new));
      cluster_damping_after_t_[k] = -0.5 * dt * ((fd - f).dot(v_new) + (td - t).dot(w_new));
    }
    const Quat q_half =
        (rotation(0.5 * dt * ClusterStore::angular_velocity(R, inv_i, L + 0.5 * dt * td)) * q).normalized();
    const Mat3 R_half = q_half.toRotationMatrix();
    const Vec3 w_half = ClusterStore::angular_velocity(R_half, inv_i, L_new);
    const Quat q_new = (rotation(dt * w_half) * q).normalized();
    c.velocity[k] = v_new;
    c.angular_momentum[k] = L_new;
    c.position[k] = X + dt * v_new;
    c.orientation[k] = q_new;
    c.force[k] = fd;
    c.torque[k] = td;
    place_members(k, q_new.toRotationMatrix(), R_half, w_half);
  }
  if constexpr (Energy) {
    ledger_.damping += deterministic_sum(nc, [&](std::size_t k) { return cluster_damping_work_[k]; });
    damping_after_t_J_ += deterministic_sum(nc, [&](std::size_t k) { return cluster_damping_after_t_[k]; });
  }
}

// Members at the cluster's new pose; their velocities are the rigid-body
// field of the half-step velocities (lever arms at the half-step pose).
void Simulation::place_members(std::size_t k, const Quat& q_for_velocity) {
  const ClusterStore& c = clusters;
  place_members(k, c.orientation[k].toRotationMatrix(), q_for_velocity.toRotationMatrix(),
                ClusterStore::angular_velocity(q_for_velocity, c.inverse_principal_inertia[k], c.angular_momentum[k]));
}

// R_pose: rotation of the cluster's pose; R_velocity: of the pose the lever
// arms of the velocities are taken at; w: the cluster's angular velocity.
void Simulation::place_members(std::size_t k, const Mat3& R_pose, const Mat3& R_velocity, const Vec3& w) {
  const ClusterStore& c = clusters;
  const std::int32_t first = c.member_begin[0];
  const Vec3 X = c.position[k], v = c.velocity[k];
  const Quat q = c.orientation[k];
  for (std::int32_t i = c.member_begin[k]; i < c.member_begin[k + 1]; ++i) {
    const Vec3& offset = c.member_offset[i - first];
    spheres.position[i] = X + R_pose * offset;
    spheres.velocity[i] = v + w.cross(R_velocity * offset);
    spheres.angular_velocity[i] = w;
    spheres.orientation[i] = q;
  }
}

SimulationState Simulation::save_solver_order_state() const {
  SimulationState st;
  st.position = spheres.position;
  st.velocity = spheres.velocity;
  st.angular_velocity = spheres.angular_velocity;
  st.orientation = spheres.orientation;
  st.force = spheres.force;
  st.torque = spheres.torque;
  st.radius = spheres.radius;
  st.owner = spheres.owner;
  st.cluster_shape = clusters.shape;
  st.cluster_diameter = clusters.grain_diameter;
  st.cluster_position = clusters.position;
  st.cluster_velocity = clusters.velocity;
  st.cluster_angular_momentum = clusters.angular_momentum;
  st.cluster_orientation = clusters.orientation;
  st.cluster_force = clusters.force;
  st.cluster_torque = clusters.torque;
  st.pairs = pairs_;
  st.wall_contacts = walls.contacts();
  st.walls = walls.wall;
  for (const auto& b : added_boundaries_.items) st.boundaries.push_back({b->kind(), b->save_state()});
  st.ledger = ledger_;
  st.time = time_;
  st.time_step = dt_;
  st.friction_angle_deg = material.friction_angle_deg;
  st.energy_supplied_floor = energy_supplied_floor_;
  st.step = step_;
  return st;
}

void Simulation::restore_solver_order_state(const SimulationState& st) {
  spheres = SphereStore{};
  clusters = ClusterStore{};
  const std::size_t n_free =
      st.owner.empty() ? st.radius.size() : static_cast<std::size_t>(std::count(st.owner.begin(), st.owner.end(), -1));
  for (std::size_t i = 0; i < n_free; ++i) spheres.add(st.position[i], st.radius[i], material.density_kg_m3);
  // Clusters are rebuilt from shape and diameter (same properties, bit for
  // bit), then given their saved state.
  for (std::size_t c = 0; c < st.cluster_shape.size(); ++c)
    add_cluster(st.cluster_shape[c], st.cluster_diameter[c], st.cluster_position[c], st.cluster_orientation[c]);
  if (spheres.size() != st.radius.size()) throw SimulationError("state: cluster members do not match the spheres");
  clusters.position = st.cluster_position;
  clusters.velocity = st.cluster_velocity;
  clusters.angular_momentum = st.cluster_angular_momentum;
  clusters.orientation = st.cluster_orientation;
  clusters.force = st.cluster_force;
  clusters.torque = st.cluster_torque;
  spheres.position = st.position;
  spheres.velocity = st.velocity;
  spheres.angular_velocity = st.angular_velocity;
  if (st.orientation.size() == st.radius.size()) spheres.orientation = st.orientation;
  spheres.force = st.force;
  spheres.torque = st.torque;
  walls.wall = st.walls;
  added_boundaries_.items.clear();
  for (const SimulationState::BoundaryState& b : st.boundaries) {
    std::unique_ptr<Boundary> x = b.kind->make();
    x->attach(walls);
    x->restore_state(b.record);
    added_boundaries_.items.push_back(std::move(x));
  }
  initialise();
  dt_ = st.time_step;
  time_ = st.time;
  step_ = st.step;
  ledger_ = st.ledger;
  energy_supplied_floor_ = st.energy_supplied_floor;
  set_friction_angle(st.friction_angle_deg);
  pairs_ = st.pairs;
  walls.set_contacts(st.wall_contacts);
  rebuild_neighbors();
}

SimulationState Simulation::save_state() const {
  SimulationState st = save_solver_order_state();
  if (sphere_order_.empty()) return st;
  st = permuted(st, inverse(BodyPermutation{sphere_order_, cluster_order_}));
  st.sphere_order = sphere_order_;
  st.cluster_order = cluster_order_;
  return st;
}

void Simulation::restore_state(const SimulationState& st) {
  BodyPermutation order{st.sphere_order, st.cluster_order};
  if (order.sphere.empty() && settings.spatial_body_order) order = spatial_order(st);
  if (order.sphere.empty()) {
    sphere_order_.clear();
    cluster_order_.clear();
    restore_solver_order_state(st);
    return;
  }
  SimulationState solver_order = permuted(st, order);
  solver_order.sphere_order.clear();
  solver_order.cluster_order.clear();
  restore_solver_order_state(solver_order);
  sphere_order_ = std::move(order.sphere);
  cluster_order_ = std::move(order.cluster);
}

void Simulation::order_bodies_spatially() {
  if (!initialised_) initialise();
  SimulationState st = save_state();  // the bodies as the files number them
  const BodyPermutation order = spatial_order(st);
  st.sphere_order = order.sphere;
  st.cluster_order = order.cluster;
  restore_state(st);
}

EnergySnapshot Simulation::energy_state() const {
  const std::size_t n = spheres.size();
  const auto& off = neighbors_.body_pair_offset;
  const auto& entry = neighbors_.body_pair_entry;
  // Each boundary's contact energies, read per sphere below.
  const int n_boundaries = static_cast<int>(boundaries().size());
  std::vector<BoundaryLoadView> boundary_load(n_boundaries);
  std::vector<std::vector<ContactElasticEnergy>> boundary_energy(n_boundaries);
  for (int b = 0; b < n_boundaries; ++b) {
    boundary_load[b] = boundaries()[b]->loads();
    boundaries()[b]->contact_elastic_energies(spheres, law_, boundary_energy[b]);
  }
  // Per body: half of each of its pair contacts' energy and all of its
  // boundary contacts', in the fixed incidence order, then a deterministic
  // sum over bodies.
  std::vector<std::array<double, 5>> per_body(n);
  const std::size_t parallel_minimum = settings.parallel_minimum;
  std::visit(
      [&](const auto& law) {
#pragma omp parallel for schedule(static) if (n >= parallel_minimum)
        for (std::size_t i = 0; i < n; ++i) {
          std::array<double, 5> e{};
          for (std::int32_t k = off[i]; k < off[i + 1]; ++k) {
            const std::size_t p = static_cast<std::size_t>(entry[k] >> 1);
            if (!pairs_.active[p]) continue;
            const auto c =
                law.pair_elastic_energy(pairs_.history[p], spheres.radius[pairs_.a[p]], spheres.radius[pairs_.b[p]]);
            e[0] += 0.5 * c.normal;
            e[1] += 0.5 * c.shear;
            e[2] += 0.5 * (c.rolling + c.twisting);  // the contact moment's springs
          }
          for (int b = 0; b < n_boundaries; ++b) {
            const BoundaryLoadView& bl = boundary_load[b];
            for (std::int32_t q = bl.sphere_offset[i]; q < bl.sphere_offset[i + 1]; ++q) {
              if (!bl.active[q]) continue;
              e[0] += boundary_energy[b][q].normal;
              e[1] += boundary_energy[b][q].shear;
            }
          }
          const auto k = kinetic_energy_of(i);
          e[3] = k[0];
          e[4] = k[1];
          per_body[i] = e;
        }
      },
      law_);
  EnergySnapshot s;
  s.elastic_normal = deterministic_sum(n, [&](std::size_t i) { return per_body[i][0]; });
  s.elastic_shear = deterministic_sum(n, [&](std::size_t i) { return per_body[i][1]; });
  s.elastic_roll = deterministic_sum(n, [&](std::size_t i) { return per_body[i][2]; });
  s.kinetic_trans = deterministic_sum(n, [&](std::size_t i) { return per_body[i][3]; }) +
                    deterministic_sum(clusters.size(), [&](std::size_t c) { return cluster_kinetic_energy_of(c)[0]; });
  s.kinetic_rot = deterministic_sum(n, [&](std::size_t i) { return per_body[i][4]; }) +
                  deterministic_sum(clusters.size(), [&](std::size_t c) { return cluster_kinetic_energy_of(c)[1]; });
  for (const Boundary* b : boundaries()) b->add_own_energies(dt_, s);
  return s;
}

// Kinetic energy at the time t of the last force evaluation, as the product
// of the half-step velocities, 1/2 m v(t - dt/2) . v(t + dt/2): with it the
// elastic energy at t and the work done up to t balance exactly for linear
// springs (the plain 1/2 m v(t + dt/2)^2 is off by half a step of work).
std::array<double, 2> Simulation::kinetic_energy_of(std::size_t i) const {
  if (spheres.owner[i] >= 0) return {0.0, 0.0};  // counted by its cluster
  const Vec3& v = spheres.velocity[i];
  const Vec3& w = spheres.angular_velocity[i];
  if (step_ == 0) return {0.5 * spheres.mass[i] * v.squaredNorm(), 0.5 * spheres.inertia[i] * w.squaredNorm()};
  const Vec3 v_before = v - dt_ * spheres.inverse_mass[i] * spheres.force[i];
  const Vec3 w_before = w - dt_ * spheres.inverse_inertia[i] * spheres.torque[i];
  return {0.5 * spheres.mass[i] * v.dot(v_before), 0.5 * spheres.inertia[i] * w.dot(w_before)};
}

// The same product form for a cluster: 1/2 m v- . v+ and 1/2 L- . I^-1 L+
// (inverse inertia at the current orientation).
std::array<double, 2> Simulation::cluster_kinetic_energy_of(std::size_t k) const {
  const ClusterStore& c = clusters;
  const Vec3& v = c.velocity[k];
  const Vec3& L = c.angular_momentum[k];
  const Vec3 w = ClusterStore::angular_velocity(c.orientation[k], c.inverse_principal_inertia[k], L);
  if (step_ == 0) return {0.5 * c.mass[k] * v.squaredNorm(), 0.5 * L.dot(w)};
  const Vec3 v_before = v - dt_ * c.inverse_mass[k] * c.force[k];
  const Vec3 L_before = L - dt_ * c.torque[k];
  return {0.5 * c.mass[k] * v.dot(v_before), 0.5 * L_before.dot(w)};
}

EnergyLedger Simulation::ledger() const {
  EnergyLedger l = ledger_;
  for (const Boundary* b : boundaries()) l.boundary_work -= b->work_after_t_J(dt_);
  l.damping -= damping_after_t_J_;
  return l;
}

double Simulation::kinetic_energy() const {
  return deterministic_sum(spheres.size(),
                           [&](std::size_t i) {
                             const auto k = kinetic_energy_of(i);
                             return k[0] + k[1];
                           }) +
         deterministic_sum(clusters.size(), [&](std::size_t c) {
           const auto k = cluster_kinetic_energy_of(c);
           return k[0] + k[1];
         });
}

std::size_t Simulation::contact_count() const {
  std::size_t c = 0;
  for (auto a : pairs_.active) c += a;
  return c;
}

std::size_t Simulation::wall_contact_count() const {
  std::size_t c = 0;
  for (const Boundary* b : boundaries()) c += b->contact_count();
  return c;
}

void Simulation::check_stability() const {
  auto fail = [&](const std::string& what) {
    std::ostringstream m;
    m << "unstable at step " << step_ << " (t = " << time_ << " s, dt = " << dt_ << " s): " << what
      << "; lower numerics.time_step_safety_factor (or set numerics.time_step_s), or check the stiffness";
    throw SimulationError(m.str());
  };
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    if (!spheres.position[i].allFinite() || !spheres.velocity[i].allFinite() ||
        !spheres.angular_velocity[i].allFinite())
      fail("body " + std::to_string(i) + " has a non-finite position or velocity");
  }
  for (std::size_t c = 0; c < clusters.size(); ++c)
    if (!clusters.angular_momentum[c].allFinite() || !clusters.orientation[c].coeffs().allFinite())
      fail("cluster " + std::to_string(c) + " has a non-finite orientation or angular momentum");
  std::visit(
      [&](const auto& law) {
        for (std::size_t p = 0; p < pairs_.size(); ++p) {
          if (!pairs_.active[p]) continue;
          const double ra = spheres.radius[pairs_.a[p]], rb = spheres.radius[pairs_.b[p]];
          const double overlap = law.pair_overlap(pairs_.history[p].normal_force, ra, rb);
          if (overlap > settings.max_overlap_fraction * std::min(ra, rb)) {
            std::ostringstream m;
            m << "bodies " << pairs_.a[p] << " and " << pairs_.b[p] << " overlap by "
              << 100.0 * overlap / std::min(ra, rb) << " % of the smaller radius (limit "
              << 100.0 * settings.max_overlap_fraction << " %)";
            fail(m.str());
          }
        }
      },
      law_);
  for (const Boundary* b : boundaries()) {
    const std::string violation = b->overlap_violation(spheres, law_, settings.max_overlap_fraction);
    if (!violation.empty()) fail(violation);
  }
  // Energy cannot appear from nothing: kinetic energy beyond twice what the
  // scene started with plus the work the walls have done means blow-up.
  const double supplied = energy_supplied_floor_ + std::max(0.0, ledger_.boundary_work);
  const double ek = kinetic_energy();
  if (ek > 2.0 * supplied + 1e-12) {
    std::ostringstream m;
    m << "kinetic energy " << ek << " J exceeds twice the energy supplied (" << supplied << " J)";
    fail(m.str());
  }
}

}  // namespace triax
