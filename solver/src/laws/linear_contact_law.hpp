// The paper's contact law (spec section 1): linear normal spring without
// tension, incremental tangential spring with a Coulomb cap, and an optional
// contact moment (rolling resistance) with its own cap; the twist about the
// normal either part of that moment (the paper's law as written), free, or a
// spring with a cap of its own (YADE's CohFrict law). Its stiffnesses depend
// on the radii only; the evaluation is contact_kernel.hpp's.
#pragma once

#include <algorithm>
#include <cmath>

#include "contact_kernel.hpp"
#include "contact_types.hpp"

namespace triax {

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

// Elastic energy stored in one contact (paper eq. 10) of springs of stiffness s.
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
// Form: how the moment remembers (material.moment_form; a moment only).
template <bool Moment, Twisting Twist = Twisting::with_rolling, MomentForm Form = MomentForm::incremental>
struct LinearContactLaw {
  static_assert(Moment || Twist == Twisting::with_rolling, "the twisting modes split a contact moment");
  static_assert(Moment || Form == MomentForm::incremental, "the moment forms need a contact moment");
  static constexpr const char* kName = "linear";
  static constexpr bool kHasMoment = Moment;
  static constexpr Twisting kTwisting = Twist;
  static constexpr MomentForm kMomentForm = Form;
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
    constexpr MomentForm kForm = WithMoment ? Form : MomentForm::incremental;
    return evaluate_contact<WithMoment, Energy, kTwist, kForm>(k, s, tan_friction, rolling_limit, dt, is_new, h,
                                                               twisting_limit);
  }
  ContactElasticEnergy pair_elastic_energy(const ContactHistory& h, double ra, double rb) const {
    if constexpr (Form == MomentForm::total) {
      // The springs hold -Kr theta; what they store is the capped moment's 1/2 |M|^2 / Kr.
      ContactHistory applied = h;
      const RollingLimitRadius radius = material.rolling_limit_radius;
      applied.moment = applied_moment<Twist>(
          h.moment, h.normal, moment_cap_lever(material.rolling_limit_coefficient, radius, ra, rb) * h.normal_force,
          moment_cap_lever(material.twisting_limit_coefficient, radius, ra, rb) * h.normal_force);
      return contact_elastic_energy<Twist>(applied, triax::pair_stiffness(material, ra, rb));
    } else {
      return contact_elastic_energy<Twist>(h, triax::pair_stiffness(material, ra, rb));
    }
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
