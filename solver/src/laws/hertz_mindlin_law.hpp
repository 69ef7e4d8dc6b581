// Hertz-Mindlin without rolling resistance: a second contact law, the one
// most DEM codes offer beside the linear one. It proves the contact-law seam
// (contact_law.hpp) and is checked against Hertz's closed forms.
//   normal:     Fn = 4/3 E* sqrt(R*) U^(3/2), no tension
//   tangential: incremental, stiffness Kt = 8 G* a with a = sqrt(R* U) the
//               contact radius (Mindlin's no-slip stiffness), Coulomb cap
// For two grains of one solid (Young's modulus E = material.contact_modulus_Pa,
// Poisson's ratio nu = material.poisson_ratio): E* = E / (2 (1 - nu^2)),
// G* = E / (4 (2 - nu) (1 + nu)); R* = Ra Rb / (Ra + Rb), and R* = R at a flat
// wall. ContactStiffness.normal holds the secant Fn / U, so the evaluation is
// the linear law's with overlap-dependent stiffnesses. Energy: the normal
// spring stores 2/5 Fn U exactly; the shear spring 1/2 |Fs|^2 / Kt, which is
// exact only while U does not change (the stiffness of a loaded shear spring
// changes with U without work: the ledger's closure is second order in the
// normal motion of sheared contacts).
#pragma once

#include <algorithm>
#include <cmath>

#include "contact_kernel.hpp"
#include "contact_types.hpp"

namespace triax {

struct HertzMindlinLaw {
  static constexpr const char* kName = "hertz_mindlin";
  static constexpr bool kHasMoment = false;
  // The stiffnesses grow with the overlap: computed per contact and step.
  static constexpr bool kStiffnessOfRadiiOnly = false;
  double effective_modulus_Pa;        // E*
  double effective_shear_modulus_Pa;  // G*
  double max_overlap_fraction;        // the overlap guard bounds U, so the stiffness

  HertzMindlinLaw(const GrainMaterial& m, double max_overlap)
      : effective_modulus_Pa(m.contact_modulus_Pa / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio))),
        effective_shear_modulus_Pa(m.contact_modulus_Pa / (4.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio))),
        max_overlap_fraction(max_overlap) {}

  static double effective_radius(double ra, double rb) { return ra * rb / (ra + rb); }
  // Secant normal and tangent shear stiffness at overlap u.
  ContactStiffness stiffness_at(double r_eff, double u) const {
    const double a = std::sqrt(r_eff * u);
    return {4.0 / 3.0 * effective_modulus_Pa * a, 8.0 * effective_shear_modulus_Pa * a, 0.0, 0.0};
  }
  double overlap_at(double r_eff, double fn) const {
    const double c = 4.0 / 3.0 * effective_modulus_Pa * std::sqrt(r_eff);
    return std::cbrt((fn / c) * (fn / c));
  }
  ContactElasticEnergy elastic_energy_at(const ContactHistory& h, double r_eff) const {
    const double u = overlap_at(r_eff, h.normal_force);
    const ContactStiffness s = stiffness_at(r_eff, u);
    return {0.4 * h.normal_force * u, s.shear > 0 ? 0.5 * h.shear_force.squaredNorm() / s.shear : 0.0, 0.0, 0.0};
  }

  ContactStiffness pair_stiffness(double ra, double rb, double u) const {
    return stiffness_at(effective_radius(ra, rb), u);
  }
  ContactStiffness wall_stiffness(double r, double u) const { return stiffness_at(r, u); }
  template <bool Energy, bool WithMoment = false>
  [[gnu::always_inline]] ContactResult evaluate(const ContactKinematics& k, const ContactStiffness& s,
                                                double tan_friction, double /*rolling_limit*/, double dt, bool is_new,
                                                ContactHistory& h, double /*twisting_limit*/ = 0.0) const {
    static_assert(!WithMoment, "Hertz-Mindlin here carries no contact moment");
    return evaluate_contact<false, Energy>(k, s, tan_friction, 0.0, dt, is_new, h);
  }
  ContactElasticEnergy pair_elastic_energy(const ContactHistory& h, double ra, double rb) const {
    return elastic_energy_at(h, effective_radius(ra, rb));
  }
  ContactElasticEnergy wall_elastic_energy(const ContactHistory& h, double r) const { return elastic_energy_at(h, r); }
  double pair_overlap(double fn, double ra, double rb) const { return overlap_at(effective_radius(ra, rb), fn); }
  double wall_overlap(double fn, double r) const { return overlap_at(r, fn); }
  // 8/15 E* sqrt(R*) U^(5/2), the work of the normal force from 0 to U.
  double normal_energy(double ra, double rb, double u) const {
    return 8.0 / 15.0 * effective_modulus_Pa * std::sqrt(effective_radius(ra, rb)) * std::pow(u, 2.5);
  }
  // dFn/dU = 3/2 Fn / U.
  double wall_tangent_stiffness(double r, double fn) const {
    const double u = overlap_at(r, fn);
    return u > 0 ? 1.5 * fn / u : 0.0;
  }
  // Tangent stiffnesses at the largest overlap the guard lets a run reach.
  ContactStiffness stiffest(double ra, double rb) const {
    const double r_eff = effective_radius(ra, rb);
    const double a = std::sqrt(r_eff * max_overlap_fraction * std::min(ra, rb));
    return {2.0 * effective_modulus_Pa * a, 8.0 * effective_shear_modulus_Pa * a, 0.0, 0.0};
  }
};

}  // namespace triax
