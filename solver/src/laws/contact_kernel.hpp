// The frictional part every contact law shares: the incremental tangential
// spring with its Coulomb cap, the optional contact moment with its own cap,
// in one function templated on the features (so the contact loop carries no
// per-contact branch on them). A law supplies the stiffnesses
// (linear_contact_law.hpp: constant; hertz_mindlin_law.hpp: of the overlap).
#pragma once

#include <algorithm>
#include <cmath>

#include "contact_types.hpp"

namespace triax {

// Scales a trial force (or moment) back onto the cone |F| <= limit.
// The dissipation of the step is the work done on the spring minus the
// change of its elastic energy, with the work by the trapezoidal rule
// 1/2 (F_old + F_new) . du: the same rule the leapfrog kinetic energy obeys,
// so that the energy balance closes to second order in the time step (a
// plain F_new . du is first order).
template <bool TrackEnergy>
[[gnu::always_inline]] inline Vec3 cap_to_cone(const Vec3& old, const Vec3& trial, double limit, double stiffness,
                                               double& dissipated) {
  const double n2 = trial.squaredNorm();
  if (n2 <= limit * limit) return trial;
  const double norm = std::sqrt(n2);
  const Vec3 capped = norm > 0 ? Vec3(trial * (limit / norm)) : Vec3(Vec3::Zero());
  if constexpr (TrackEnergy)
    dissipated +=
        (0.5 * (old + capped).dot(trial - old) - 0.5 * (capped.squaredNorm() - old.squaredNorm())) / stiffness;
  return capped;
}

// The same for a scalar (the twist moment) on the interval |M| <= limit.
template <bool TrackEnergy>
[[gnu::always_inline]] inline double cap_to_interval(double old, double trial, double limit, double stiffness,
                                                     double& dissipated) {
  if (std::abs(trial) <= limit) return trial;
  const double capped = std::copysign(limit, trial);
  if constexpr (TrackEnergy)
    dissipated += (0.5 * (old + capped) * (trial - old) - 0.5 * (capped * capped - old * old)) / stiffness;
  return capped;
}

// The point of the cone |v| <= limit nearest to v along its own direction.
[[gnu::always_inline]] inline Vec3 onto_cone(const Vec3& v, double limit) {
  const double n2 = v.squaredNorm();
  if (n2 <= limit * limit) return v;
  const double norm = std::sqrt(n2);
  return norm > 0 ? Vec3(v * (limit / norm)) : Vec3(Vec3::Zero());
}

// MomentForm::total: the moment that springs holding `spring` (their -Kr theta)
// apply, each part capped on its own as the twisting mode splits them
// (rolling_cap and twisting_cap in N m; `off` holds no twist).
template <Twisting Twist>
[[gnu::always_inline]] inline Vec3 applied_moment(const Vec3& spring, const Vec3& n, double rolling_cap,
                                                  double twisting_cap) {
  if constexpr (Twist == Twisting::with_rolling) {
    return onto_cone(spring, rolling_cap);
  } else {
    const double twist = spring.dot(n);
    Vec3 m = onto_cone(spring - twist * n, rolling_cap);
    if constexpr (Twist == Twisting::separate) m += std::clamp(twist, -twisting_cap, twisting_cap) * n;
    return m;
  }
}

// MomentForm::total: the work done on the springs in one step (trapezoidal,
// as cap_to_cone's) minus the change of what the applied moment holds,
// 1/2 |M|^2 / K per part. It is the work beyond the cap, which this form
// gives back when the rotation returns: negative on the way back.
template <Twisting Twist>
[[gnu::always_inline]] inline double total_form_dissipation(const Vec3& applied_old, const Vec3& applied_new,
                                                            const Vec3& spring_old, const Vec3& spring_new,
                                                            const Vec3& n, const ContactStiffness& s) {
  const auto part = [](const Vec3& ao, const Vec3& an, const Vec3& d, double k) {
    return (0.5 * (ao + an).dot(d) - 0.5 * (an.squaredNorm() - ao.squaredNorm())) / k;
  };
  const Vec3 d = spring_new - spring_old;
  if constexpr (Twist == Twisting::with_rolling) {
    return part(applied_old, applied_new, d, s.rolling);
  } else {
    const auto bending = [&](const Vec3& v) { return Vec3(v - v.dot(n) * n); };
    double out = part(bending(applied_old), bending(applied_new), bending(d), s.rolling);
    if constexpr (Twist == Twisting::separate)
      out += part(applied_old.dot(n) * n, applied_new.dot(n) * n, d.dot(n) * n, s.twisting);
    return out;
  }
}

// Evaluate one touching contact and update its history.
//  tan_friction: tan(mu) of this contact (grain or wall friction)
//  rolling_limit: eta (Ra+Rb)/2, the lever of the rolling cap (m)
//  twisting_limit: eta_t (Ra+Rb)/2, the lever of the twist cap (m), read by
//    Twisting::separate only. Every part of the moment has a cap that vanishes
//    with Fn, so a contact that opens holds no elastic energy (an uncapped
//    twist spring, YADE's etaTwist < 0, would take its energy out of the
//    ledger when its contact opens).
template <bool Rolling, bool TrackEnergy, Twisting Twist = Twisting::with_rolling,
          MomentForm Form = MomentForm::incremental>
[[gnu::always_inline]] inline ContactResult evaluate_contact(const ContactKinematics& k, const ContactStiffness& s,
                                                             double tan_friction, double rolling_limit, double dt,
                                                             bool is_new, ContactHistory& h,
                                                             double twisting_limit = 0.0) {
  static_assert(Rolling || Twist == Twisting::with_rolling, "the twisting modes split a contact moment");
  static_assert(Rolling || Form == MomentForm::incremental, "the moment forms need a contact moment");
  ContactResult r{Vec3::Zero(), Vec3::Zero(), 0.0, 0.0};
  const Vec3& n = k.normal;
  if (is_new) {
    h.shear_force.setZero();
    h.moment.setZero();
    h.normal = n;
  }
  // Keep the stored shear force (and moment) attached to the contact frame:
  // rotate by the tilt of the normal and by the mean spin about it.
  const Vec3 tilt = h.normal.cross(n);
  const double spin = 0.5 * dt * (k.angular_velocity_a + k.angular_velocity_b).dot(n);
  const Vec3 frame_rotation = tilt + spin * n;
  {
    const double magnitude2 = h.shear_force.squaredNorm();
    Vec3 fs = h.shear_force - h.shear_force.cross(frame_rotation);
    fs -= fs.dot(n) * n;  // exactly tangent
    const double rotated2 = fs.squaredNorm();
    h.shear_force = rotated2 > 0 ? Vec3(fs * std::sqrt(magnitude2 / rotated2)) : Vec3(Vec3::Zero());
  }
  if constexpr (Rolling) h.moment -= h.moment.cross(frame_rotation);
  h.normal = n;

  // Normal force, no tension (U > 0 here). MomentForm::total's bookkeeping
  // needs the last step's cap.
  [[maybe_unused]] const double normal_force_before = h.normal_force;
  h.normal_force = s.normal * k.overlap;

  // Incremental tangential displacement of b relative to a at the contact point.
  // v_b - v_a at the point, with w x (lever n) for the spins: the spin parts
  // are tangent already, so one cross product gives both.
  const Vec3 v_centres = k.velocity_b - k.velocity_a;
  const Vec3 v_tangent =
      v_centres - v_centres.dot(n) * n - (k.lever_a * k.angular_velocity_a + k.lever_b * k.angular_velocity_b).cross(n);
  const Vec3 trial_shear = h.shear_force - s.shear * dt * v_tangent;
  h.shear_force =
      cap_to_cone<TrackEnergy>(h.shear_force, trial_shear, tan_friction * h.normal_force, s.shear, r.plastic_slide);
  r.force_on_b = h.normal_force * n + h.shear_force;

  if constexpr (Rolling) {
    // Contact moment from the incremental relative rotation (paper eq. 5).
    const Vec3 relative_rotation = dt * (k.angular_velocity_b - k.angular_velocity_a);
    if constexpr (Form == MomentForm::total) {
      // The springs take the whole increment, uncapped; the cap acts on what
      // they apply only (`off` keeps no twist in them).
      const Vec3 spring_old = Twist == Twisting::off ? Vec3(h.moment - h.moment.dot(n) * n) : h.moment;
      const double twist_rotation = relative_rotation.dot(n);
      Vec3 increment;
      if constexpr (Twist == Twisting::with_rolling)
        increment = -s.rolling * relative_rotation;
      else if constexpr (Twist == Twisting::off)
        increment = -s.rolling * (relative_rotation - twist_rotation * n);
      else
        increment = -s.rolling * (relative_rotation - twist_rotation * n) - s.twisting * twist_rotation * n;
      const Vec3 spring_new = spring_old + increment;
      r.moment_on_b =
          applied_moment<Twist>(spring_new, n, rolling_limit * h.normal_force, twisting_limit * h.normal_force);
      if constexpr (TrackEnergy) {
        const Vec3 applied_old = applied_moment<Twist>(spring_old, n, rolling_limit * normal_force_before,
                                                       twisting_limit * normal_force_before);
        // A step within the caps at both ends stores all its work (exactly: no round-off dissipation).
        if (applied_old != spring_old || r.moment_on_b != spring_new)
          r.plastic_roll += total_form_dissipation<Twist>(applied_old, r.moment_on_b, spring_old, spring_new, n, s);
      }
      h.moment = spring_new;
      return r;
    }
    if constexpr (Twist == Twisting::with_rolling) {
      const Vec3 trial_moment = h.moment - s.rolling * relative_rotation;
      h.moment =
          cap_to_cone<TrackEnergy>(h.moment, trial_moment, rolling_limit * h.normal_force, s.rolling, r.plastic_roll);
    } else {
      // Split the stored moment and the rotation into their parts along n
      // (twist) and tangent to it (bending); each part has its own spring.
      const double twist = h.moment.dot(n), twist_rotation = relative_rotation.dot(n);
      const Vec3 bending = h.moment - twist * n;
      const Vec3 trial_bending = bending - s.rolling * (relative_rotation - twist_rotation * n);
      h.moment =
          cap_to_cone<TrackEnergy>(bending, trial_bending, rolling_limit * h.normal_force, s.rolling, r.plastic_roll);
      if constexpr (Twist == Twisting::separate) {
        const double trial_twist = twist - s.twisting * twist_rotation;
        h.moment += cap_to_interval<TrackEnergy>(twist, trial_twist, twisting_limit * h.normal_force, s.twisting,
                                                 r.plastic_roll) *
                    n;
      }
    }
    r.moment_on_b = h.moment;
  }
  return r;
}

}  // namespace triax
