// The frictional part every contact law shares: the incremental tangential
// spring with its Coulomb cap, the optional contact moment with its own cap,
// in one function templated on the features (so the contact loop carries no
// per-contact branch on them). A law supplies the stiffnesses
// (linear_contact_law.hpp: constant; hertz_mindlin_law.hpp: of the overlap).
#pragma once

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

// Evaluate one touching contact and update its history.
//  tan_friction: tan(mu) of this contact (grain or wall friction)
//  rolling_limit: eta (Ra+Rb)/2, the lever of the rolling cap (m)
//  twisting_limit: eta_t (Ra+Rb)/2, the lever of the twist cap (m), read by
//    Twisting::separate only. Every part of the moment has a cap that vanishes
//    with Fn, so a contact that opens holds no elastic energy (an uncapped
//    twist spring, YADE's etaTwist < 0, would take its energy out of the
//    ledger when its contact opens).
template <bool Rolling, bool TrackEnergy, Twisting Twist = Twisting::with_rolling>
[[gnu::always_inline]] inline ContactResult evaluate_contact(const ContactKinematics& k, const ContactStiffness& s,
                                                             double tan_friction, double rolling_limit, double dt,
                                                             bool is_new, ContactHistory& h,
                                                             double twisting_limit = 0.0) {
  static_assert(Rolling || Twist == Twisting::with_rolling, "the twisting modes split a contact moment");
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

  // Normal force, no tension (U > 0 here).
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
