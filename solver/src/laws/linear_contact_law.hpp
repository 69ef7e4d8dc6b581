// The paper's contact law (spec section 1): linear normal spring without
// tension, incremental tangential spring with a Coulomb cap, and an optional
// contact moment (rolling resistance) with its own cap; the twist about the
// normal either part of that moment (the paper's law as written), free, or a
// spring with a cap of its own (YADE's CohFrict law).
//
// One function evaluates one contact; it is templated on the features so the
// contact loop carries no per-contact branch on them.
#pragma once

#include <cmath>

#include "../core_types.hpp"

namespace triax {

enum class ContactLawKind { linear, hertz_mindlin };

// What the contact moment does with the twist, the part of the relative
// rotation along the contact normal (material.twisting; solver/README.md):
//  with_rolling  one spring Kr and one cap on the whole relative rotation,
//                twist included (the paper's eq. 5 as written; the default)
//  off           Kr and its cap act on the bending part (tangent) only: the
//                twist is free (YADE's CohFrict with alphaKtw = 0)
//  separate      bending as in off, plus a twist spring Kt with a cap of its
//                own (YADE's CohFrict: ktw = alphaKtw Ks Ra Rb, etaTwist)
enum class Twisting { with_rolling, off, separate };

// How stiff a grain's contact with a wall is (walls.contact_stiffness):
//  virtual_sphere  the wall acts as a sphere of the grain's own radius, as in
//                  YADE (the paper's code): Kn = Ec R (the default)
//  flat            the Rb -> infinity limit of the pair law: Kn = 2 Ec R, and
//                  Ks, Kr, Kt in proportion (twice the virtual sphere's)
enum class WallContactStiffness { virtual_sphere, flat };

// Material of the grains (one material per scene). The initialisers are the
// scene schema's defaults (io/scene.cpp, the one source; a test checks that
// they agree), so a default material is the default scene's.
struct GrainMaterial {
  double contact_modulus_Pa = 3.0e8;         // Ec
  double stiffness_ratio = 0.3;              // nu_c = Ks / Kn
  double friction_angle_deg = 30.0;          // mu (inter-particle)
  double rolling_stiffness_coefficient = 0;  // beta: Kr = beta Ks Ra Rb
  double rolling_limit_coefficient = 0;      // eta: |M| <= eta (Ra+Rb)/2 |Fn|
  Twisting twisting = Twisting::with_rolling;
  double twisting_stiffness_coefficient = 0;  // separate: Kt = coefficient Ks Ra Rb
  double twisting_limit_coefficient = 0;      // separate: |Mt| <= coefficient (Ra+Rb)/2 |Fn|
  WallContactStiffness wall_contact_stiffness = WallContactStiffness::virtual_sphere;
  double density_kg_m3 = 2600.0;  // rho
  // Which law the contacts follow (laws/contact_law.hpp): the paper's linear
  // law, or Hertz-Mindlin (contact_modulus_Pa is then Young's modulus E).
  ContactLawKind contact_law = ContactLawKind::linear;
  double poisson_ratio = 0.25;  // nu of the grains' solid (Hertz-Mindlin only)

  bool has_rolling_resistance() const { return rolling_stiffness_coefficient > 0; }
};

// Stiffnesses of one contact between radii ra and rb.
struct ContactStiffness {
  double normal;    // Kn, N/m
  double shear;     // Ks, N/m
  double rolling;   // Kr, N m/rad
  double twisting;  // Kt, N m/rad (used by Twisting::separate only)
};

// Sphere-sphere: Kn = Ec 2 Ra Rb / (Ra + Rb) (paper eq. 3).
inline ContactStiffness pair_stiffness(const GrainMaterial& m, double ra, double rb) {
  const double kn = m.contact_modulus_Pa * 2.0 * ra * rb / (ra + rb);
  const double ks = m.stiffness_ratio * kn;
  return {kn, ks, m.rolling_stiffness_coefficient * ks * ra * rb, m.twisting_stiffness_coefficient * ks * ra * rb};
}

// Sphere-wall: by default the wall acts as a virtual sphere of the same
// radius, as in YADE, so Kn = Ec R; `flat` takes the Rb -> infinity limit,
// 2 Ec R, with every stiffness doubled alike (Ks/Kn and Kr/Ks unchanged).
inline ContactStiffness wall_stiffness(const GrainMaterial& m, double r) {
  ContactStiffness k = pair_stiffness(m, r, r);
  if (m.wall_contact_stiffness == WallContactStiffness::flat) {
    k.normal *= 2.0;
    k.shear *= 2.0;
    k.rolling *= 2.0;
    k.twisting *= 2.0;
  }
  return k;
}

// Persistent state of one contact (kept while the contact lasts).
struct ContactHistory {
  Vec3 shear_force = Vec3::Zero();  // Fs on body b, tangent to the normal, N
  Vec3 moment = Vec3::Zero();       // contact moment on body b, N m
  Vec3 normal = Vec3::Zero();       // unit normal a -> b at the previous step
  double normal_force = 0.0;        // |Fn|, N (0 when not touching)
};

// Inputs of one evaluation, in the global frame. The contact point (the
// middle of the overlap) lies on the line of centres: at lever_a n from the
// centre of a and at -lever_b n from the centre of b (a wall has lever 0).
struct ContactKinematics {
  Vec3 normal;              // unit, from a to b
  double overlap;           // U > 0
  double lever_a, lever_b;  // m, Ra - U/2 and Rb - U/2 for two spheres
  Vec3 velocity_a, velocity_b;
  Vec3 angular_velocity_a, angular_velocity_b;
};

struct ContactResult {
  Vec3 force_on_b;       // -force_on_a
  Vec3 moment_on_b;      // -moment_on_a (the contact moment only)
  double plastic_slide;  // J dissipated by Coulomb slip in this step
  double plastic_roll;   // J dissipated by rolling beyond the cap in this step (and by twisting beyond its own)
};

// Torques of one contact about the two centres. Only the shear force has a
// moment arm (the normal force acts along the line of centres), so one cross
// product n x Fs serves both bodies.
struct ContactTorques {
  Vec3 on_a, on_b;
};
[[gnu::always_inline]] inline ContactTorques contact_torques(const ContactKinematics& k, const ContactResult& r) {
  const Vec3 arm = k.normal.cross(r.force_on_b);  // = n x Fs
  return {-k.lever_a * arm - r.moment_on_b, -k.lever_b * arm + r.moment_on_b};
}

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

// Elastic energy stored in one contact (paper eq. 10), split in parts:
// rolling is the moment's spring Kr (with Twisting::with_rolling the whole
// moment, otherwise its bending part), twisting the twist spring Kt
// (Twisting::separate only; the ledger counts it with the rolling part).
struct ContactElasticEnergy {
  double normal, shear, rolling, twisting;
};
template <Twisting Twist = Twisting::with_rolling>
inline ContactElasticEnergy contact_elastic_energy(const ContactHistory& h, const ContactStiffness& s) {
  const double normal = 0.5 * h.normal_force * h.normal_force / s.normal,
               shear = 0.5 * h.shear_force.squaredNorm() / s.shear;
  if constexpr (Twist == Twisting::separate) {
    const double twist = h.moment.dot(h.normal);
    return {normal, shear, s.rolling > 0 ? 0.5 * (h.moment - twist * h.normal).squaredNorm() / s.rolling : 0.0,
            s.twisting > 0 ? 0.5 * twist * twist / s.twisting : 0.0};
  } else {
    // off keeps the moment tangent: all of it is bending.
    return {normal, shear, s.rolling > 0 ? 0.5 * h.moment.squaredNorm() / s.rolling : 0.0, 0.0};
  }
}

// The paper's law as a contact-law type (the ContactLaw concept of
// contact_law.hpp). Moment: the scene has rolling resistance, chosen once;
// Twist: what that moment does with the twist (a choice with a moment only).
// The stiffnesses do not depend on the overlap.
template <bool Moment, Twisting Twist = Twisting::with_rolling>
struct LinearContactLaw {
  static_assert(Moment || Twist == Twisting::with_rolling, "the twisting modes split a contact moment");
  static constexpr const char* kName = "linear";
  static constexpr bool kHasMoment = Moment;
  static constexpr Twisting kTwisting = Twist;
  // The pair stiffnesses depend on the radii only: the step computes them
  // once per candidate pair, when the lists are built.
  static constexpr bool kStiffnessOfRadiiOnly = true;
  GrainMaterial material;

  LinearContactLaw(const GrainMaterial& m, double /*max_overlap_fraction*/) : material(m) {}

  ContactStiffness pair_stiffness(double ra, double rb, double /*overlap*/) const {
    return triax::pair_stiffness(material, ra, rb);
  }
  ContactStiffness wall_stiffness(double r, double /*overlap*/) const { return triax::wall_stiffness(material, r); }
  // Walls (WithMoment false) carry no moment, so no twist either.
  template <bool Energy, bool WithMoment = Moment>
  [[gnu::always_inline]] ContactResult evaluate(const ContactKinematics& k, const ContactStiffness& s,
                                                double tan_friction, double rolling_limit, double dt, bool is_new,
                                                ContactHistory& h, double twisting_limit = 0.0) const {
    constexpr Twisting kTwist = WithMoment ? Twist : Twisting::with_rolling;
    return evaluate_contact<WithMoment, Energy, kTwist>(k, s, tan_friction, rolling_limit, dt, is_new, h,
                                                        twisting_limit);
  }
  ContactElasticEnergy pair_elastic_energy(const ContactHistory& h, double ra, double rb) const {
    return contact_elastic_energy<Twist>(h, triax::pair_stiffness(material, ra, rb));
  }
  ContactElasticEnergy wall_elastic_energy(const ContactHistory& h, double r) const {
    return contact_elastic_energy(h, triax::wall_stiffness(material, r));
  }
  // The overlap that carries normal force fn (for the overlap guard).
  double pair_overlap(double fn, double ra, double rb) const {
    return fn / triax::pair_stiffness(material, ra, rb).normal;
  }
  double wall_overlap(double fn, double r) const { return fn / triax::wall_stiffness(material, r).normal; }
  // Elastic energy of an overlap no evaluation has seen yet (a scene's start).
  double normal_energy(double ra, double rb, double u) const {
    return 0.5 * triax::pair_stiffness(material, ra, rb).normal * u * u;
  }
  // dFn/dU of a wall contact carrying fn: the wall servo's gain.
  double wall_tangent_stiffness(double r, double /*fn*/) const { return triax::wall_stiffness(material, r).normal; }
  // The stiffest a contact of a sphere of radius ra can be when rb is the
  // largest partner (critical step): the pair, or a flat wall (2 Ec ra, stiffer
  // than any pair); a virtual-sphere wall (Ec ra) never is.
  ContactStiffness stiffest(double ra, double rb) const {
    ContactStiffness k = triax::pair_stiffness(material, ra, rb);
    if (material.wall_contact_stiffness == WallContactStiffness::flat) {
      const ContactStiffness w = triax::wall_stiffness(material, ra);
      k = {std::max(k.normal, w.normal), std::max(k.shear, w.shear), std::max(k.rolling, w.rolling),
           std::max(k.twisting, w.twisting)};
    }
    return k;
  }
};

}  // namespace triax
