// The contact-law seam. A law is a type with its parameters, static feature
// flags and the functions the step and its bookkeeping need; the step is
// instantiated on it once per scene (Simulation::step visits AnyContactLaw),
// so no contact pays for a virtual call or a branch on the law.
//
// To add a law: a header here with a type that satisfies ContactLaw, an
// alternative in AnyContactLaw and a case in make_contact_law, a scene choice
// for material.contact_law (laws/contact_types.hpp: kContactLaws), a closed-form test in tests/cpp.
#pragma once

#include <concepts>
#include <variant>

#include "hertz_mindlin_law.hpp"
#include "linear_contact_law.hpp"

namespace triax {

template <class L>
concept ContactLaw = requires(const L& law, const ContactKinematics& k, const ContactStiffness& s, ContactHistory& h,
                              double r, double x) {
  { L::kName } -> std::convertible_to<const char*>;
  { L::kHasMoment } -> std::convertible_to<bool>;
  // True when pair_stiffness does not depend on the overlap (the step then
  // computes it once per candidate pair).
  { L::kStiffnessOfRadiiOnly } -> std::convertible_to<bool>;
  // Stiffnesses of a sphere pair and of a sphere-wall contact at overlap x.
  { law.pair_stiffness(r, r, x) } -> std::same_as<ContactStiffness>;
  { law.wall_stiffness(r, x) } -> std::same_as<ContactStiffness>;
  // One touching contact (with and without energy tracking; the last
  // argument the lever of the twist cap); walls carry no moment.
  { law.template evaluate<true>(k, s, x, x, x, true, h, x) } -> std::same_as<ContactResult>;
  { law.template evaluate<false, false>(k, s, x, x, x, true, h) } -> std::same_as<ContactResult>;
  // Bookkeeping: stored energy, overlap from the normal force (the overlap
  // guard), the energy of an unseen overlap, the servo's and the critical
  // step's stiffnesses.
  { law.pair_elastic_energy(h, r, r) } -> std::same_as<ContactElasticEnergy>;
  { law.wall_elastic_energy(h, r) } -> std::same_as<ContactElasticEnergy>;
  { law.pair_overlap(x, r, r) } -> std::same_as<double>;
  { law.wall_overlap(x, r) } -> std::same_as<double>;
  { law.normal_energy(r, r, x) } -> std::same_as<double>;
  { law.wall_tangent_stiffness(r, x) } -> std::same_as<double>;
  { law.stiffest(r, r) } -> std::same_as<ContactStiffness>;
};

// The linear law without a moment, with one (twist in it: the default), with
// a bending-only moment and with bending and a separate twist spring.
// Each of the three also in the total (reversible) moment form.
using AnyContactLaw = std::variant<LinearContactLaw<false>, LinearContactLaw<true>,
                                   LinearContactLaw<true, Twisting::off>, LinearContactLaw<true, Twisting::separate>,
                                   HertzMindlinLaw, LinearContactLaw<true, Twisting::with_rolling, MomentForm::total>,
                                   LinearContactLaw<true, Twisting::off, MomentForm::total>,
                                   LinearContactLaw<true, Twisting::separate, MomentForm::total>>;

static_assert(ContactLaw<LinearContactLaw<false>> && ContactLaw<LinearContactLaw<true>> &&
              ContactLaw<LinearContactLaw<true, Twisting::off>> &&
              ContactLaw<LinearContactLaw<true, Twisting::separate>> && ContactLaw<HertzMindlinLaw> &&
              ContactLaw<LinearContactLaw<true, Twisting::separate, MomentForm::total>>);

// The law of a scene's material (max_overlap_fraction: the overlap guard,
// which bounds the stiffness of a nonlinear law).
inline AnyContactLaw make_contact_law(const GrainMaterial& m, double max_overlap_fraction) {
  switch (m.contact_law) {
    case ContactLawKind::hertz_mindlin:
      return HertzMindlinLaw(m, max_overlap_fraction);
    case ContactLawKind::linear:
      break;
  }
  if (!m.has_rolling_resistance()) return LinearContactLaw<false>(m, max_overlap_fraction);
  if (m.moment_form == MomentForm::total) {
    switch (m.twisting) {
      case Twisting::off:
        return LinearContactLaw<true, Twisting::off, MomentForm::total>(m, max_overlap_fraction);
      case Twisting::separate:
        return LinearContactLaw<true, Twisting::separate, MomentForm::total>(m, max_overlap_fraction);
      case Twisting::with_rolling:
        break;
    }
    return LinearContactLaw<true, Twisting::with_rolling, MomentForm::total>(m, max_overlap_fraction);
  }
  switch (m.twisting) {
    case Twisting::off:
      return LinearContactLaw<true, Twisting::off>(m, max_overlap_fraction);
    case Twisting::separate:
      return LinearContactLaw<true, Twisting::separate>(m, max_overlap_fraction);
    case Twisting::with_rolling:
      break;
  }
  return LinearContactLaw<true>(m, max_overlap_fraction);
}

}  // namespace triax
