#include "wall_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../contacts/merge_history.hpp"
#include "../measurements/deterministic_sum.hpp"

namespace triax {

void WallBox::set_friction(int w, double degrees) {
  wall[w].friction_angle_deg = degrees;
  wall[w].tan_friction = std::tan(degrees_to_radians(degrees));
}

// A sphere may have moved d toward a wall that moved its own travel toward
// it: the pair can close by d + travel, which the skin must cover.
bool WallBox::needs_rebuild(double max_sphere_displacement_m, double skin_m) const {
  if (builds_ == 0) return true;
  double travel = 0;
  for (int w = 0; w < kWallCount; ++w) travel = std::max(travel, std::abs(wall[w].position_m - position_at_build_[w]));
  return max_sphere_displacement_m + travel > skin_m;
}

void WallBox::build_candidates(const SphereStore& s, double skin_m) {
  const std::size_t n = s.size();
  ++builds_;
  for (int w = 0; w < kWallCount; ++w) position_at_build_[w] = wall[w].position_m;
  WallContacts fresh;
  sphere_offset_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (int w = 0; w < kWallCount; ++w) {
      if (wall[w].control == WallControl::retired) continue;
      const double gap = inward_sign(w) * (s.position[i][wall_axis(w)] - wall[w].position_m) - s.radius[i];
      if (gap < skin_m) {
        fresh.sphere.push_back(static_cast<BodyId>(i));
        fresh.wall.push_back(static_cast<std::int8_t>(w));
      }
    }
    sphere_offset_[i + 1] = static_cast<std::int32_t>(fresh.sphere.size());
  }
  const std::size_t n_wall = fresh.sphere.size();
  {
    auto sphere = std::move(fresh.sphere);
    auto wall_of = std::move(fresh.wall);
    fresh.resize(n_wall);
    fresh.sphere = std::move(sphere);
    fresh.wall = std::move(wall_of);
  }
  const auto key = [](const WallContacts& c, std::size_t p) {
    return static_cast<std::uint64_t>(c.sphere[p]) * 8 + static_cast<std::uint64_t>(c.wall[p]);
  };
  merge_history(
      contacts_.size(), n_wall, [&](std::size_t i) { return key(contacts_, i); },
      [&](std::size_t p) { return key(fresh, p); },
      [&](std::size_t i, std::size_t p) {
        fresh.history[p] = contacts_.history[i];
        fresh.active[p] = contacts_.active[i];
      });
  contacts_ = std::move(fresh);
}

// Frictionless walls (the paper's smooth platens and lateral walls) carry a
// normal force only: the tangential law would cap every trial force to zero.
template <class Law, bool Energy, bool Friction>
[[gnu::flatten]] void WallBox::evaluate(const Law& law, const BoundaryStepInputs& in) {
  const SphereStore& spheres = in.spheres;
  WallContacts& wc = contacts_;
  const std::size_t nw = wc.size();
  const double dt = in.dt;
  if constexpr (Energy && Friction) opening_.assign(nw, 0.0);
#pragma omp parallel for schedule(static) if (nw >= in.parallel_minimum)
  for (std::size_t q = 0; q < nw; ++q) {
    const BodyId i = wc.sphere[q];
    const int wi = wc.wall[q];
    const Wall& w = wall[wi];
    const int axis = wall_axis(wi);
    const double inward = inward_sign(wi);
    const double r = spheres.radius[i];
    const double overlap = r - inward * (spheres.position[i][axis] - w.position_m);
    ContactHistory& h = wc.history[q];
    if (overlap <= 0) {
      if (wc.active[q]) {  // reset once, when the contact opens
        // What its tangential spring held is dissipated by slip as the cap
        // mu Fn falls to zero (the pairs' rule: Simulation).
        if constexpr (Energy && Friction) opening_[q] = law.wall_elastic_energy(h, r).shear;
        wc.active[q] = 0;
        h.normal_force = 0;
      }
      continue;
    }
    if constexpr (!Friction) {
      wc.active[q] = 1;
      const double fn = law.wall_stiffness(r, overlap).normal * overlap;
      h.normal_force = fn;
      h.shear_force.setZero();
      h.normal = Vec3::Zero();
      h.normal[axis] = -inward;
      BoundaryLoad& out = wc.load[q];
      out.force_on_sphere.setZero();
      out.force_on_sphere[axis] = inward * fn;  // pushed back into the specimen
      out.torque_on_sphere.setZero();
      out.dissipation_slide = 0;
      continue;
    }
    ContactKinematics k;
    k.normal = Vec3::Zero();
    k.normal[axis] = -inward;  // from the sphere toward the wall
    k.overlap = overlap;
    k.lever_a = r - 0.5 * overlap;
    k.lever_b = 0;
    k.velocity_a = spheres.velocity[i];
    k.velocity_b = Vec3::Zero();
    k.velocity_b[axis] = w.velocity_m_s;
    k.angular_velocity_a = spheres.angular_velocity[i];
    k.angular_velocity_b = Vec3::Zero();
    const bool is_new = !wc.active[q];
    wc.active[q] = 1;
    // No contact moment at walls: the walls are flat platens, not grains.
    const ContactResult res =
        law.template evaluate<Energy, false>(k, law.wall_stiffness(r, overlap), w.tan_friction, 0.0, dt, is_new, h);
    BoundaryLoad& out = wc.load[q];
    out.force_on_sphere = -res.force_on_b;
    out.torque_on_sphere = contact_torques(k, res).on_a;
    out.dissipation_slide = Energy ? res.plastic_slide : 0.0;
  }
  if constexpr (Energy && Friction)
    opening_slide_J_ = deterministic_sum(nw, [&](std::size_t q) { return opening_[q]; });
}

void WallBox::evaluate_contacts(const BoundaryStepInputs& in) {
  const bool friction = std::any_of(wall.begin(), wall.end(), [](const Wall& w) { return w.tan_friction > 0; });
  std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        if (in.track_energy)
          friction ? evaluate<Law, true, true>(law, in) : evaluate<Law, true, false>(law, in);
        else
          friction ? evaluate<Law, false, true>(law, in) : evaluate<Law, false, false>(law, in);
      },
      in.law);
}

template <class Law>
void WallBox::measure_forces(const Law& law, const SphereStore& spheres) {
  for (auto& w : wall) {
    w.force_N.setZero();
    w.contact_stiffness_N_m = 0;
  }
  for (std::size_t q = 0; q < contacts_.size(); ++q) {
    if (!contacts_.active[q]) continue;
    Wall& w = wall[contacts_.wall[q]];
    w.force_N -= contacts_.load[q].force_on_sphere;
    w.contact_stiffness_N_m +=
        law.wall_tangent_stiffness(spheres.radius[contacts_.sphere[q]], contacts_.history[q].normal_force);
  }
}

void WallBox::control(const BoundaryStepInputs& in, EnergyLedger& ledger) {
  std::visit([&](const auto& law) { measure_forces(law, in.spheres); }, in.law);
  ledger.plastic_slide += opening_slide_J_;
  opening_slide_J_ = 0;
  const double dt = in.dt;
  for (int wi = 0; wi < kWallCount; ++wi) {
    Wall& w = wall[wi];
    switch (w.control) {
      case WallControl::fixed:
      case WallControl::retired:
        w.velocity_m_s = 0;
        break;
      case WallControl::velocity:
        break;  // set by the test driver
      case WallControl::stress: {
        // Move by the fraction `gain` of the displacement that would cancel
        // the force error through the wall's current contact stiffness, on
        // top of the feed-forward (ServoSettings).
        const double error_N = normal_push(wi) - w.target_stress_Pa * area(wi);
        double cap = servo.max_speed_m_s, outward_cap = cap;
        if (servo.layer_areal_mass_kg_m2 > 0) {
          cap =
              std::max(cap, std::abs(w.previous_velocity_m_s) + w.target_stress_Pa * dt / servo.layer_areal_mass_kg_m2);
          outward_cap = std::numeric_limits<double>::infinity();
        }
        double outward = w.contact_stiffness_N_m > 0 ? servo.gain * error_N / w.contact_stiffness_N_m / dt : -cap;
        if (servo.feed_forward_time_s > 0) {
          if (w.contact_stiffness_N_m > 0) outward += w.servo_feed_forward_m_s;
          outward = std::clamp(outward, -cap, outward_cap);
          // The mean of the speed it moves at (clamped: no wind-up), over
          // at least 4 steps (ServoSettings).
          const double weight = std::min(kServoFeedForwardMaxWeight, dt / servo.feed_forward_time_s);
          w.servo_feed_forward_m_s += weight * (outward - w.servo_feed_forward_m_s);
        } else {
          outward = std::clamp(outward, -cap, outward_cap);
          w.servo_feed_forward_m_s = 0;
        }
        w.velocity_m_s = wall_is_min(wi) ? -outward : outward;
        break;
      }
    }
    // Work of the wall on the grains over this step (force at t, mean of the
    // velocities before and after t, as the leapfrog kinetic energy counts it).
    const double mean_velocity = 0.5 * (w.previous_velocity_m_s + w.velocity_m_s);
    ledger.boundary_work += -w.force_N[wall_axis(wi)] * mean_velocity * dt;
  }
}

void WallBox::advance(double dt) {
  for (auto& w : wall) {
    w.position_m += dt * w.velocity_m_s;
    w.previous_velocity_m_s = w.velocity_m_s;
  }
}

// The force at t over the half step after t (advance() has made the
// velocity of that step the previous one).
double WallBox::work_after_t_J(double dt) const {
  double work = 0;
  for (int wi = 0; wi < kWallCount; ++wi) work += -wall[wi].force_N[wall_axis(wi)] * wall[wi].previous_velocity_m_s;
  return 0.5 * dt * work;
}

std::size_t WallBox::contact_count() const {
  std::size_t c = 0;
  for (auto a : contacts_.active) c += a;
  return c;
}

void WallBox::contact_elastic_energies(const SphereStore& spheres, const AnyContactLaw& any_law,
                                       std::vector<ContactElasticEnergy>& out) const {
  out.assign(contacts_.size(), ContactElasticEnergy{0, 0, 0, 0});
  std::visit(
      [&](const auto& law) {
        for (std::size_t q = 0; q < contacts_.size(); ++q)
          if (contacts_.active[q])
            out[q] = law.wall_elastic_energy(contacts_.history[q], spheres.radius[contacts_.sphere[q]]);
      },
      any_law);
}

std::string WallBox::overlap_violation(const SphereStore& spheres, const AnyContactLaw& any_law,
                                       double max_overlap_fraction) const {
  return std::visit(
      [&](const auto& law) -> std::string {
        for (std::size_t q = 0; q < contacts_.size(); ++q) {
          if (!contacts_.active[q]) continue;
          const double r = spheres.radius[contacts_.sphere[q]];
          if (law.wall_overlap(contacts_.history[q].normal_force, r) > max_overlap_fraction * r)
            return "body " + std::to_string(contacts_.sphere[q]) + " penetrates wall " + wall_name(contacts_.wall[q]) +
                   " beyond the overlap limit";
        }
        return "";
      },
      any_law);
}

std::array<Vec3, 2> WallBox::bounds_m() const {
  std::array<Vec3, 2> b;
  for (int k = 0; k < 3; ++k) {
    b[0][k] = wall[2 * k].position_m;
    b[1][k] = wall[2 * k + 1].position_m;
  }
  return b;
}

}  // namespace triax
