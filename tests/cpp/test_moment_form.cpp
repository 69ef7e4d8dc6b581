// The two forms of the contact moment (material.moment_form) against closed
// forms: a pair rolled about a tangent axis to three times the cap's
// rotation and back to where it started. The incremental form (the paper's)
// keeps what it lost at the cap and ends at the opposite cap, having
// dissipated 3 M_cap theta_cap; the total form (YADE's default) comes back
// to no moment and no net dissipation. Then the same through a Simulation's
// contact loop, the ledger of a compressed packing and the scene key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

#include "laws/contact_law.hpp"
#include "scene/scene.hpp"
#include "scenes.hpp"

using namespace triax;
using namespace triax::testing;

namespace {
constexpr double kRa = 2e-3, kRb = 6e-3, kOverlap = 1e-5, kDt = 1e-6;

struct Loop {
  Vec3 at_far, at_end;  // the applied moment at 3 theta_cap and back at 0
  Vec3 spring_at_far;   // what the history holds at 3 theta_cap
  double dissipated_far = 0, dissipated = 0;
  double elastic_at_far = 0;  // the rolling spring's stored energy there
  double cap = 0, theta_cap = 0, kr = 0;
};

// b turned about x at a rate that reaches the cap in exactly n steps: 3n
// steps forward, 3n back, the contact frame still.
template <MomentForm Form>
Loop rolled_there_and_back(int n) {
  GrainMaterial m = sand_with_moments();
  m.moment_form = Form;
  const LinearContactLaw<true, Twisting::with_rolling, Form> law(m, 0.5);
  const ContactStiffness s = law.pair_stiffness(kRa, kRb, kOverlap);
  const double lever = moment_cap_lever(m.rolling_limit_coefficient, m.rolling_limit_radius, kRa, kRb);
  Loop out;
  out.kr = s.rolling;
  out.cap = lever * s.normal * kOverlap;
  out.theta_cap = out.cap / s.rolling;
  const double w = out.theta_cap / (n * kDt);
  ContactKinematics k = resting_contact(kOverlap, kRa, kRb);
  ContactHistory h;
  for (int i = 0; i < 6 * n; ++i) {
    k.angular_velocity_b = Vec3(i < 3 * n ? w : -w, 0, 0);
    const ContactResult r = law.template evaluate<true>(k, s, 0.3, lever, kDt, i == 0, h);
    out.dissipated += r.plastic_roll;
    if (i == 3 * n - 1) {
      out.at_far = r.moment_on_b;
      out.spring_at_far = h.moment;
      out.dissipated_far = out.dissipated;
      out.elastic_at_far = law.pair_elastic_energy(h, kRa, kRb).rolling;
    }
    out.at_end = r.moment_on_b;
  }
  return out;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST(MomentForm, IncrementalKeepsTheSlipAtTheCapAndDissipatesTheClosedForm) {
  const Loop l = rolled_there_and_back<MomentForm::incremental>(400);
  // Forward: elastic to theta_cap, then 2 theta_cap at the cap; back: 2
  // theta_cap elastic from -cap to +cap, then theta_cap at the cap.
  const double expected = 3 * l.cap * l.theta_cap;
  std::printf(
      "[ measured ] incremental: M at 3 theta_c %.12g (cap %.12g), at 0 %.12g; D = %.12g, 3 M_c theta_c = %.12g\n",
      l.at_far.x(), l.cap, l.at_end.x(), l.dissipated, expected);
  EXPECT_LT(rel(l.at_far.x(), -l.cap), 1e-9);
  EXPECT_LT(rel(l.at_end.x(), l.cap), 1e-9);
  EXPECT_LT(rel(l.dissipated_far, 2 * l.cap * l.theta_cap), 1e-9);
  EXPECT_LT(rel(l.dissipated, expected), 1e-9);
  EXPECT_EQ(l.spring_at_far, l.at_far);  // the history is the moment
}

TEST(MomentForm, TotalComesBackToNoMomentAndGivesBackWhatItTookBeyondTheCap) {
  const Loop l = rolled_there_and_back<MomentForm::total>(400);
  std::printf(
      "[ measured ] total: M at 3 theta_c %.12g (cap %.12g), spring %.12g (-Kr 3 theta_c = %.12g), at 0 %.3g; D at 3 "
      "theta_c %.12g (2 M_c theta_c = %.12g), after the loop %.3g; E_roll %.12g (M_c^2/2Kr = %.12g)\n",
      l.at_far.x(), l.cap, l.spring_at_far.x(), -3 * l.cap, l.at_end.x(), l.dissipated_far, 2 * l.cap * l.theta_cap,
      l.dissipated, l.elastic_at_far, 0.5 * l.cap * l.cap / l.kr);
  EXPECT_LT(rel(l.at_far.x(), -l.cap), 1e-9);
  EXPECT_LT(rel(l.spring_at_far.x(), -3 * l.cap), 1e-9);  // -Kr theta, uncapped
  EXPECT_LT(std::abs(l.at_end.x()), 1e-9 * l.cap);
  EXPECT_LT(rel(l.dissipated_far, 2 * l.cap * l.theta_cap), 1e-9);
  EXPECT_LT(std::abs(l.dissipated), 1e-9 * l.cap * l.theta_cap);
  EXPECT_LT(rel(l.elastic_at_far, 0.5 * l.cap * l.cap / l.kr), 1e-9);
}

TEST(MomentForm, BelowTheCapBothFormsAreOneSpringBitForBit) {
  GrainMaterial m = sand_with_moments();
  const LinearContactLaw<true> incremental(m, 0.5);
  m.moment_form = MomentForm::total;
  const LinearContactLaw<true, Twisting::with_rolling, MomentForm::total> total(m, 0.5);
  const ContactStiffness s = incremental.pair_stiffness(kRa, kRb, kOverlap);
  ContactKinematics k = resting_contact(kOverlap, kRa, kRb);
  k.angular_velocity_b = Vec3(3.0, 0, 1.0);
  k.angular_velocity_a = Vec3(0, -2.0, 0);
  ContactHistory hi, ht;
  ContactResult ri{}, rt{};
  for (int i = 0; i < 100; ++i) {
    ri = incremental.evaluate<true>(k, s, 0.3, 1e-3, kDt, i == 0, hi);
    rt = total.evaluate<true>(k, s, 0.3, 1e-3, kDt, i == 0, ht);
  }
  ASSERT_LT(ri.moment_on_b.norm(), 1e-3 * hi.normal_force);  // elastic
  EXPECT_EQ(ri.moment_on_b, rt.moment_on_b);
  EXPECT_EQ(hi.moment, ht.moment);
  EXPECT_EQ(rt.plastic_roll, 0.0);
}

namespace {
// The fixed pair of test_rolling_limit_radius.cpp through a Simulation's
// contact loop: b turned at `spin` about x for `steps`, then back as long.
Vec3 simulated_loop(MomentForm form, double spin, int steps) {
  Simulation sim;
  sim.material = sand_with_moments();
  sim.material.moment_form = form;
  sim.settings.damping = 0;
  sim.settings.time_step_s = kDt;
  place_held_pair(sim, kRa, kRb, kOverlap, spin);
  sim.initialise();
  for (int i = 0; i < 2 * steps; ++i) step_held_pair(sim, kRa, kRb, kOverlap, i < steps ? spin : -spin);
  // The moment the pair applies now, through the law's own energy: the
  // history holds the springs' moment in the total form.
  const ContactHistory& h = sim.pair_contacts().history.at(0);
  const double eta = sim.material.rolling_limit_coefficient;
  return form == MomentForm::total
             ? applied_moment<Twisting::with_rolling>(h.moment, h.normal, eta * 0.5 * (kRa + kRb) * h.normal_force, 0)
             : h.moment;
}
}  // namespace

TEST(MomentForm, TheSimulationsContactLoopFollowsTheScenesForm) {
  // 0.2 rad there and back: 30 times the cap's rotation.
  const Vec3 incremental = simulated_loop(MomentForm::incremental, 100.0, 2000);
  const Vec3 total = simulated_loop(MomentForm::total, 100.0, 2000);
  const double cap = 0.4 * 0.5 * (kRa + kRb) * 3e8 * 2 * kRa * kRb / (kRa + kRb) * kOverlap;
  std::printf("[ measured ] back at the start: incremental Mx = %.12g (cap %.12g), total Mx = %.3g\n", incremental.x(),
              cap, total.x());
  EXPECT_LT(rel(incremental.x(), cap), 1e-12);
  EXPECT_LT(std::abs(total.x()), 1e-9 * cap);
}

TEST(MomentForm, EnergyLedgerClosesInACompressedPackingWithTheTotalForm) {
  Simulation sim = grid_packing();
  sim.material.moment_form = MomentForm::total;
  sim.initialise();
  ASSERT_TRUE(
      (std::holds_alternative<LinearContactLaw<true, Twisting::with_rolling, MomentForm::total>>(sim.contact_law())));
  compress_to_stress(sim, 2e5, 60000);
  ASSERT_GT(sim.contact_count(), sim.spheres.size() / 2);
  compress(sim, 0.05, 20000);
  const EnergyLedger& l = sim.ledger();
  const EnergySnapshot e = sim.energy_state();
  const double closure = std::abs(ledger_closure_J(e, l));
  std::printf(
      "[ measured ] total form: energy closure |W - E| / W = %.3g (W = %.4g J); D_roll %.3g J, E_el_roll %.3g J\n",
      closure / l.boundary_work, l.boundary_work, l.plastic_roll, e.elastic_roll);
  EXPECT_LT(closure, 1e-3 * l.boundary_work) << "W = " << l.boundary_work;
  EXPECT_GT(e.elastic_roll, 0.0);
}

TEST(MomentForm, SceneKeyDefaultsToIncrementalAndIsRefusedWithoutMoments) {
  const std::string moments = "material: {rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4";
  EXPECT_EQ(parse_scene(moments + "}", "s.yaml").material.moment_form, MomentForm::incremental);
  EXPECT_EQ(GrainMaterial{}.moment_form, MomentForm::incremental);
  for (const NamedChoice<MomentForm>& f : kMomentForms)
    EXPECT_EQ(parse_scene(moments + ", moment_form: " + f.name + "}", "s.yaml").material.moment_form, f.kind);
  for (const std::string& bad :
       {moments + ", moment_form: reversible}", std::string("material: {moment_form: total}")}) {
    try {
      parse_scene(bad, "s.yaml");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("material.moment_form"), std::string::npos) << e.what();
    }
  }
  GrainMaterial m;  // no moment
  m.moment_form = MomentForm::total;
  Simulation sim;
  sim.material = m;
  walls_far_away(sim);
  sim.spheres.add(Vec3::Zero(), kRa, m.density_kg_m3);
  EXPECT_THROW(sim.initialise(), SimulationError);
}
