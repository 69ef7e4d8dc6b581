// The contact laws' shared vocabulary: the material of the grains, the
// state one contact carries between steps, the inputs and outputs of one
// evaluation, and the table of laws a scene can name (material.contact_law),
// with what each can do. Every law (linear_contact_law.hpp,
// hertz_mindlin_law.hpp), the contact stores and the scene read these; none
// of them needs another law's header.
#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../core/core_types.hpp"
#include "../core/named_choice.hpp"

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
inline constexpr std::array<NamedChoice<Twisting>, 3> kTwistings = {{
    {Twisting::with_rolling, "with_rolling"},
    {Twisting::off, "off"},
    {Twisting::separate, "separate"},
}};
constexpr const auto& choice_table(Twisting) { return kTwistings; }

// How stiff a grain's contact with a wall is (walls.contact_stiffness):
//  virtual_sphere  the wall acts as a sphere of the grain's own radius, as in
//                  YADE (the paper's code): Kn = Ec R (the default)
//  flat            the Rb -> infinity limit of the pair law: Kn = 2 Ec R, and
//                  Ks, Kr, Kt in proportion (twice the virtual sphere's)
enum class WallContactStiffness { virtual_sphere, flat };
inline constexpr std::array<NamedChoice<WallContactStiffness>, 2> kWallContactStiffnesses = {{
    {WallContactStiffness::virtual_sphere, "virtual_sphere"},
    {WallContactStiffness::flat, "flat"},
}};
constexpr const auto& choice_table(WallContactStiffness) { return kWallContactStiffnesses; }

// Which radius sets the lever of the contact moment's caps
// (material.rolling_limit_radius; the twist cap of Twisting::separate too):
//  mean  (Ra + Rb)/2: the paper's eq. 7, |M| <= eta (Ra+Rb)/2 |Fn| (the default)
//  min   min(Ra, Rb): YADE's CohFrictPhys, maxRollPl = min(etaRoll Ra, etaRoll Rb)
//        (Ip2_CohFrictMat_CohFrictMat_CohFrictPhys), for one material
// They agree for equal radii; for a radius ratio k the min cap is 2/(1+k) of
// the mean one (half at SM's widest pair, k = 3).
enum class RollingLimitRadius { mean, min };
inline constexpr std::array<NamedChoice<RollingLimitRadius>, 2> kRollingLimitRadii = {{
    {RollingLimitRadius::mean, "mean"},
    {RollingLimitRadius::min, "min"},
}};
constexpr const auto& choice_table(RollingLimitRadius) { return kRollingLimitRadii; }
// The lever of a moment cap of coefficient eta between radii ra and rb (m):
// the cap is lever |Fn|. `mean` is written as the contact loop always wrote
// it, eta 0.5 (ra + rb), so that its bits stay the same.
[[gnu::always_inline]] inline double moment_cap_lever(double eta, RollingLimitRadius radius, double ra, double rb) {
  return radius == RollingLimitRadius::min ? eta * std::min(ra, rb) : eta * 0.5 * (ra + rb);
}

// How the contact moment remembers (material.moment_form):
//  incremental  M <- M - Kr dtheta, capped, and the capped value kept: what is
//               lost at the cap is lost (the paper's eq. 5 and 7; YADE's
//               useIncrementalForm = true; the default)
//  total        M = -Kr theta, theta the relative rotation since the contact
//               formed, capped each step but never kept capped: a rotation
//               that comes back brings the moment back along the same curve
//               (reversible; YADE's Law2_ScGeom6D_CohFrictPhys_CohesionMoment
//               default, useIncrementalForm = false, which warns that it does
//               not reproduce irreversibility). Here theta is summed from the
//               increments and turned with the contact frame, as the
//               incremental moment is (YADE takes it from the orientations:
//               the same to first order in the rotation).
enum class MomentForm { incremental, total };
inline constexpr std::array<NamedChoice<MomentForm>, 2> kMomentForms = {{
    {MomentForm::incremental, "incremental"},
    {MomentForm::total, "total"},
}};
constexpr const auto& choice_table(MomentForm) { return kMomentForms; }

// Material of the grains (one material per scene). The initialisers are the
// scene schema's defaults (scene/scene.cpp, the one source; a test checks that
// they agree), so a default material is the default scene's.
struct GrainMaterial {
  double contact_modulus_Pa = 3.0e8;         // Ec
  double stiffness_ratio = 0.3;              // nu_c = Ks / Kn
  double friction_angle_deg = 30.0;          // mu (inter-particle)
  double rolling_stiffness_coefficient = 0;  // beta: Kr = beta Ks Ra Rb
  double rolling_limit_coefficient = 0;      // eta: |M| <= eta (Ra+Rb)/2 |Fn| (rolling_limit_radius)
  RollingLimitRadius rolling_limit_radius = RollingLimitRadius::mean;
  MomentForm moment_form = MomentForm::incremental;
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

// Persistent state of one contact (kept while the contact lasts).
struct ContactHistory {
  Vec3 shear_force = Vec3::Zero();  // Fs on body b, tangent to the normal, N
  Vec3 moment = Vec3::Zero();  // contact moment on body b, N m (MomentForm::total: the springs' -Kr theta, uncapped)
  Vec3 normal = Vec3::Zero();  // unit normal a -> b at the previous step
  double normal_force = 0.0;   // |Fn|, N (0 when not touching)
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

// Elastic energy stored in one contact (paper eq. 10), split in parts:
// rolling is the moment's spring Kr (with Twisting::with_rolling the whole
// moment, otherwise its bending part), twisting the twist spring Kt
// (Twisting::separate only; the ledger counts it with the rolling part).
struct ContactElasticEnergy {
  double normal, shear, rolling, twisting;
};

// The laws a scene can name, one row each: the one table the scene schema's
// choices, the parse (name to kind) and the material check read. A law added
// here and not to make_contact_law (contact_law.hpp) does not compile (its
// switch has no default); a name not here is refused by the parse.
struct ContactLawInfo {
  ContactLawKind kind;
  const char* name;            // material.contact_law
  bool carries_moment;         // material.rolling_* (rolling resistance, twisting)
  bool wall_stiffness_choice;  // walls.contact_stiffness (virtual sphere or flat)
  bool reads_poisson_ratio;    // material.poisson_ratio
  bool membranes;              // walls.lateral: membranes (their contacts are the law's normal part)
};
inline constexpr std::array<ContactLawInfo, 2> kContactLaws = {{
    {ContactLawKind::linear, "linear", true, true, false, true},
    {ContactLawKind::hertz_mindlin, "hertz_mindlin", false, false, true, false},
}};

inline const ContactLawInfo& contact_law_info(ContactLawKind kind) {
  for (const ContactLawInfo& l : kContactLaws)
    if (l.kind == kind) return l;
  throw SimulationError("contact law kind " + std::to_string(static_cast<int>(kind)) + " is not in kContactLaws");
}
// The scene's names of the laws (core/named_choice.hpp: choice_kind, choice_names).
constexpr const auto& choice_table(ContactLawKind) { return kContactLaws; }
// The names of the laws with a capability, "a or b", for messages.
template <class Has>
std::string contact_law_names(Has has) {
  std::string out;
  for (const ContactLawInfo& l : kContactLaws)
    if (has(l)) out += (out.empty() ? "" : " or ") + std::string(l.name);
  return out;
}

// A material the law cannot follow, as {key, what is wrong}; {"", ""} if it
// can. One check for the scene's parse and for Simulation::initialise.
struct MaterialProblem {
  std::string key, what;
  explicit operator bool() const { return !key.empty(); }
};
inline MaterialProblem material_problem(const GrainMaterial& m) {
  const ContactLawInfo& law = contact_law_info(m.contact_law);
  if (!law.carries_moment && m.has_rolling_resistance())
    return {"material.contact_law",
            std::string(law.name) + " carries no contact moment: material.rolling_stiffness_coefficient must be 0"};
  return {};
}

}  // namespace triax
