// The twist of a contact moment (material.twisting) against closed forms: two
// spheres in contact along z turned about the normal (twist), about x
// (bending) or both, with no slip and no turning of the contact frame, so
// the moment is the spring's answer to the summed rotation. Then the scene
// keys, the critical step, the energy ledger and a restored state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <variant>

#include "integration/time_step.hpp"
#include "laws/contact_law.hpp"
#include "scene/scene.hpp"
#include "scenes.hpp"

using namespace triax;
using namespace triax::testing;

namespace {
constexpr double kRa = 2e-3, kRb = 3e-3, kOverlap = 1e-5, kDt = 1e-6;

GrainMaterial with_twisting(Twisting t, double stiffness = 0, double limit = 0) {
  GrainMaterial m = sand_with_moments();  // beta 0.7, eta 0.4
  m.twisting = t;
  m.twisting_stiffness_coefficient = stiffness;
  m.twisting_limit_coefficient = limit;
  return m;
}

// Relative rotation rates: b turns at `bend` about x and the pair at `twist`
// about the normal, half each way (so the contact frame does not spin); b's
// translation cancels the slip its bending would give the contact point.
ContactKinematics turning(double bend, double twist) {
  ContactKinematics k = resting_contact(kOverlap, kRa, kRb);
  k.angular_velocity_a = Vec3(0, 0, -0.5 * twist);
  k.angular_velocity_b = Vec3(bend, 0, 0.5 * twist);
  k.velocity_b = k.lever_b * k.angular_velocity_b.cross(k.normal);
  return k;
}

// `steps` evaluations of the law of material m: the last result, the
// summed plastic dissipation, and the history.
struct Path {
  ContactResult last;
  double plastic_roll = 0, plastic_slide = 0;
  ContactHistory h;
};
template <Twisting T>
Path drive(const GrainMaterial& m, const ContactKinematics& k, int steps) {
  const LinearContactLaw<true, T> law(m, 0.5);
  const ContactStiffness s = law.pair_stiffness(kRa, kRb, kOverlap);
  const double half_reach = 0.5 * (kRa + kRb);
  Path p;
  for (int i = 0; i < steps; ++i) {
    p.last = law.template evaluate<true>(k, s, 0.3, m.rolling_limit_coefficient * half_reach, kDt, i == 0, p.h,
                                         m.twisting_limit_coefficient * half_reach);
    p.plastic_roll += p.last.plastic_roll;
    p.plastic_slide += p.last.plastic_slide;
  }
  return p;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST(Twisting, PairStiffnessHasKtOfTheSameFormAsKr) {
  const ContactStiffness s = pair_stiffness(with_twisting(Twisting::separate, 2.0, 0.4), kRa, kRb);
  EXPECT_DOUBLE_EQ(s.twisting, 2.0 * s.shear * kRa * kRb);
  EXPECT_DOUBLE_EQ(s.rolling, 0.7 * s.shear * kRa * kRb);
  EXPECT_EQ(pair_stiffness(sand_with_moments(), kRa, kRb).twisting, 0.0);
}

TEST(Twisting, WithRollingResistsTwistWithKrAsBefore) {
  const GrainMaterial m = with_twisting(Twisting::with_rolling);
  const ContactStiffness s = pair_stiffness(m, kRa, kRb);
  const double w = 10.0;  // rad/s of twist
  const int steps = 200;  // 2e-3 rad: elastic (the cap is reached at 7.9e-3 rad)
  const Path p = drive<Twisting::with_rolling>(m, turning(0, w), steps);
  const double theta = steps * w * kDt, expected = -s.rolling * theta;
  std::printf("[ measured ] with_rolling, pure twist: Mz = %.12g, -Kr theta = %.12g (rel. diff %.2g)\n",
              p.last.moment_on_b.z(), expected, rel(p.last.moment_on_b.z(), expected));
  EXPECT_LT(rel(p.last.moment_on_b.z(), expected), 1e-12);
  EXPECT_EQ(p.last.moment_on_b.head<2>().norm(), 0.0);
  // The default law type is today's: the same bits through evaluate_contact<true, true>.
  ContactHistory h;
  const ContactKinematics k = turning(0, w);
  ContactResult r{};
  for (int i = 0; i < steps; ++i)
    r = evaluate_contact<true, true>(k, s, 0.3, m.rolling_limit_coefficient * 0.5 * (kRa + kRb), kDt, i == 0, h);
  EXPECT_EQ(r.moment_on_b, p.last.moment_on_b);
}

TEST(Twisting, OffLeavesTwistFreeAndBendingAsWithRolling) {
  const GrainMaterial m = with_twisting(Twisting::off);
  const ContactStiffness s = pair_stiffness(m, kRa, kRb);
  const Path twist = drive<Twisting::off>(m, turning(0, 10.0), 500);
  EXPECT_EQ(twist.last.moment_on_b, Vec3::Zero());
  EXPECT_EQ(twist.plastic_roll, 0.0);
  // Pure bending, through the cap: the same bits as with_rolling.
  const int steps = 3000;
  const Path off = drive<Twisting::off>(m, turning(10.0, 0), steps);
  const Path all = drive<Twisting::with_rolling>(with_twisting(Twisting::with_rolling), turning(10.0, 0), steps);
  EXPECT_EQ(off.last.moment_on_b, all.last.moment_on_b);
  EXPECT_EQ(off.plastic_roll, all.plastic_roll);
  const Path elastic = drive<Twisting::off>(m, turning(10.0, 0), 200);
  const double expected = -s.rolling * 200 * 10.0 * kDt;
  std::printf("[ measured ] off, pure bending: Mx = %.12g, -Kr theta = %.12g (rel. diff %.2g); pure twist: M = 0\n",
              elastic.last.moment_on_b.x(), expected, rel(elastic.last.moment_on_b.x(), expected));
  EXPECT_LT(rel(elastic.last.moment_on_b.x(), expected), 1e-12);
}

TEST(Twisting, SeparateTwistsWithKtUpToItsCapThenSlidesDissipatingTheClosedForm) {
  const double alpha = 2.0, eta_t = 0.1;  // YADE's default alphaKtw, a cap below eta's
  const GrainMaterial m = with_twisting(Twisting::separate, alpha, eta_t);
  const ContactStiffness s = pair_stiffness(m, kRa, kRb);
  const double cap = eta_t * 0.5 * (kRa + kRb) * s.normal * kOverlap;
  // A rate that reaches the cap at the end of step n_elastic exactly.
  const int n_elastic = 400, steps = 1000;
  const double w = cap / (n_elastic * s.twisting * kDt), d_theta = w * kDt;
  const ContactKinematics k = turning(0, w);
  const Path below = drive<Twisting::separate>(m, k, n_elastic / 2);
  const double elastic = -s.twisting * (n_elastic / 2) * d_theta;
  std::printf("[ measured ] separate, twist below the cap: Mz = %.12g, -Kt theta = %.12g (rel. diff %.2g)\n",
              below.last.moment_on_b.z(), elastic, rel(below.last.moment_on_b.z(), elastic));
  EXPECT_LT(rel(below.last.moment_on_b.z(), elastic), 1e-12);
  EXPECT_EQ(below.plastic_roll, 0.0);

  const Path p = drive<Twisting::separate>(m, k, steps);
  const double theta = steps * d_theta, dissipated = cap * (theta - cap / s.twisting);
  std::printf(
      "[ measured ] separate, twist at the cap: Mz = %.12g (cap %.12g), D = %.12g, closed form %.12g (rel. diff "
      "%.2g)\n",
      p.last.moment_on_b.z(), cap, p.plastic_roll, dissipated, rel(p.plastic_roll, dissipated));
  EXPECT_LT(rel(p.last.moment_on_b.z(), -cap), 1e-12);
  EXPECT_EQ(p.last.moment_on_b.head<2>().norm(), 0.0);
  EXPECT_LT(rel(p.plastic_roll, dissipated), 1e-12);
  EXPECT_EQ(p.plastic_slide, 0.0);
  // What is stored is the twist spring's: 1/2 cap^2 / Kt.
  const ContactElasticEnergy e = contact_elastic_energy<Twisting::separate>(p.h, s);
  EXPECT_LT(rel(e.twisting, 0.5 * cap * cap / s.twisting), 1e-12);
  EXPECT_EQ(e.rolling, 0.0);
}

TEST(Twisting, AnOpeningContactLeavesNoTwistEnergyBehind) {
  // Twist elastically to 0.9 of the cap, then unload the normal spring to
  // 1e-4 of its overlap without turning: the cap follows Fn down, and what the
  // twist spring stored is dissipated, none of it left in the contact.
  const GrainMaterial m = with_twisting(Twisting::separate, 2.0, 0.1);
  const LinearContactLaw<true, Twisting::separate> law(m, 0.5);
  const ContactStiffness s = law.pair_stiffness(kRa, kRb, kOverlap);
  const double lever = 0.1 * 0.5 * (kRa + kRb), cap = lever * s.normal * kOverlap;
  const int n = 100;
  const double w = 0.9 * cap / (n * s.twisting * kDt);
  ContactHistory h;
  ContactKinematics k = turning(0, w);
  for (int i = 0; i < n; ++i) law.evaluate<true>(k, s, 0.3, 0.0, kDt, i == 0, h, lever);
  const double stored = contact_elastic_energy<Twisting::separate>(h, s).twisting;
  ASSERT_LT(rel(stored, 0.5 * 0.81 * cap * cap / s.twisting), 1e-12);
  k = turning(0, 0);
  double dissipated = 0;
  for (int i = 1; i <= 1000; ++i) {
    const double u = kOverlap * (1 - (1 - 1e-4) * i / 1000.0);
    k.overlap = u;
    dissipated += law.evaluate<true>(k, s, 0.3, 0.0, kDt, false, h, lever).plastic_roll;
  }
  const double left = contact_elastic_energy<Twisting::separate>(h, s).twisting;
  std::printf("[ measured ] opening contact: twist energy %.6g J stored, %.6g J dissipated, %.3g J left\n", stored,
              dissipated, left);
  EXPECT_LT(rel(left + dissipated, stored), 1e-12);
  EXPECT_LT(left, 1e-7 * stored);
  EXPECT_LT(std::abs(h.moment.z()), 1.0001e-4 * cap);
}

TEST(Twisting, ACombinedRotationSplitsIntoBendingAndTwistExactly) {
  const double alpha = 2.0, eta_t = 0.1;
  const GrainMaterial sep = with_twisting(Twisting::separate, alpha, eta_t);
  const ContactStiffness s = pair_stiffness(sep, kRa, kRb);
  const double bend = 10.0, twist = 4.0;
  const int steps = 100;  // both elastic
  const double tx = steps * bend * kDt, tz = steps * twist * kDt;
  const ContactKinematics k = turning(bend, twist);
  const Path p_sep = drive<Twisting::separate>(sep, k, steps);
  const Path p_off = drive<Twisting::off>(with_twisting(Twisting::off), k, steps);
  const Path p_all = drive<Twisting::with_rolling>(with_twisting(Twisting::with_rolling), k, steps);
  std::printf(
      "[ measured ] bend %.3g + twist %.3g rad: separate M = (%.12g, %.3g, %.12g), -Kr tx = %.12g, -Kt tz = %.12g\n",
      tx, tz, p_sep.last.moment_on_b.x(), p_sep.last.moment_on_b.y(), p_sep.last.moment_on_b.z(), -s.rolling * tx,
      -s.twisting * tz);
  EXPECT_LT(rel(p_sep.last.moment_on_b.x(), -s.rolling * tx), 1e-12);
  EXPECT_EQ(p_sep.last.moment_on_b.y(), 0.0);
  EXPECT_LT(rel(p_sep.last.moment_on_b.z(), -s.twisting * tz), 1e-12);
  EXPECT_LT(rel(p_off.last.moment_on_b.x(), -s.rolling * tx), 1e-12);
  EXPECT_EQ(p_off.last.moment_on_b.z(), 0.0);
  EXPECT_LT(rel(p_all.last.moment_on_b.x(), -s.rolling * tx), 1e-12);
  EXPECT_LT(rel(p_all.last.moment_on_b.z(), -s.rolling * tz), 1e-12);
  const ContactElasticEnergy e = contact_elastic_energy<Twisting::separate>(p_sep.h, s);
  EXPECT_LT(rel(e.rolling, 0.5 * s.rolling * tx * tx), 1e-12);
  EXPECT_LT(rel(e.twisting, 0.5 * s.twisting * tz * tz), 1e-12);

  // Beyond both caps each part sits on its own: |Mb| = eta (Ra+Rb)/2 Fn,
  // |Mt| = eta_t (Ra+Rb)/2 Fn; with_rolling holds the sum on the one cone.
  const double fn_lever = 0.5 * (kRa + kRb) * s.normal * kOverlap;
  const Path far_sep = drive<Twisting::separate>(sep, k, 20000);
  const Path far_all = drive<Twisting::with_rolling>(with_twisting(Twisting::with_rolling), k, 20000);
  EXPECT_LT(rel(-far_sep.last.moment_on_b.x(), sep.rolling_limit_coefficient * fn_lever), 1e-12);
  EXPECT_LT(rel(-far_sep.last.moment_on_b.z(), eta_t * fn_lever), 1e-12);
  EXPECT_LT(rel(far_all.last.moment_on_b.norm(), sep.rolling_limit_coefficient * fn_lever), 1e-12);
}

TEST(Twisting, TheCriticalStepCountsTheStifferOfKrAndKt) {
  Simulation sim = grid_packing();
  const AnyContactLaw plain = make_contact_law(sim.material, 0.5);
  const AnyContactLaw soft = make_contact_law(with_twisting(Twisting::separate, 0.5, 0.4), 0.5);
  const AnyContactLaw stiff = make_contact_law(with_twisting(Twisting::separate, 50.0, 0.4), 0.5);
  ASSERT_TRUE(std::holds_alternative<LinearContactLaw<true>>(plain));
  ASSERT_TRUE((std::holds_alternative<LinearContactLaw<true, Twisting::separate>>(soft)));
  ASSERT_TRUE((std::holds_alternative<LinearContactLaw<true, Twisting::off>>(
      make_contact_law(with_twisting(Twisting::off), 0.5))));
  auto dt = [&](const AnyContactLaw& law) {
    return std::visit([&](const auto& l) { return critical_time_step(sim.spheres, l, 12.0); }, law);
  };
  EXPECT_EQ(dt(soft), dt(plain));  // Kt < Kr: the bound is Kr's
  EXPECT_LT(dt(stiff), dt(plain));
}

namespace {
// The packing of EnergyBalance.CompressedPackingClosesWithinOnePerMille with
// a separate twist spring and a low twist cap.
Simulation twisting_packing() {
  Simulation sim = grid_packing();
  sim.material.twisting = Twisting::separate;
  sim.material.twisting_stiffness_coefficient = 0.7;
  sim.material.twisting_limit_coefficient = 0.05;
  sim.initialise();
  return sim;
}
// Contacts with a twist moment, and those of them at the twist cap.
std::pair<int, int> twisted_contacts(const Simulation& sim) {
  const PairContacts& pc = sim.pair_contacts();
  int twisted = 0, capped = 0;
  for (std::size_t p = 0; p < pc.size(); ++p) {
    if (!pc.active[p]) continue;
    const ContactHistory& h = pc.history[p];
    const double twist = std::abs(h.moment.dot(h.normal));
    const double reach = sim.spheres.radius[pc.a[p]] + sim.spheres.radius[pc.b[p]];
    const double cap = sim.material.twisting_limit_coefficient * 0.5 * reach * h.normal_force;
    twisted += twist > 0;
    capped += twist > (1 - 1e-12) * cap;
  }
  return {twisted, capped};
}
}  // namespace

TEST(Twisting, EnergyBalanceClosesWithASeparateTwistSpringAtItsCap) {
  Simulation sim = twisting_packing();
  compress_to_stress(sim, 2e5, 60000);
  ASSERT_GT(sim.contact_count(), sim.spheres.size() / 2);
  compress(sim, 0.05, 20000);
  const EnergyLedger& l = sim.ledger();
  const EnergySnapshot e = sim.energy_state();
  const double closure = std::abs(ledger_closure_J(e, l));
  const auto [twisted, capped] = twisted_contacts(sim);
  double twist_energy = 0;
  std::visit(
      [&](const auto& law) {
        const PairContacts& pc = sim.pair_contacts();
        for (std::size_t p = 0; p < pc.size(); ++p)
          if (pc.active[p])
            twist_energy +=
                law.pair_elastic_energy(pc.history[p], sim.spheres.radius[pc.a[p]], sim.spheres.radius[pc.b[p]])
                    .twisting;
      },
      sim.contact_law());
  std::printf(
      "[ measured ] separate twist: energy closure |W - E| / W = %.3g (W = %.4g J); %d of %zu contacts twisted, %d at "
      "the twist cap; E_el twist %.3g J of E_el_roll %.3g J\n",
      closure / l.boundary_work, l.boundary_work, twisted, sim.contact_count(), capped, twist_energy, e.elastic_roll);
  EXPECT_LT(closure, 1e-3 * l.boundary_work) << "W = " << l.boundary_work;
  EXPECT_GT(capped, 0);
  EXPECT_GT(twist_energy, 0.0);
  EXPECT_LT(twist_energy, e.elastic_roll);  // part of the moment's term
  EXPECT_GT(l.plastic_roll, 0.0);
}

TEST(Twisting, ARestoredStateContinuesBitForBit) {
  Simulation a = twisting_packing();
  compress_to_stress(a, 2e5, 20000);
  stop_walls(a);  // the servo's settings are the driver's, not the state's
  ASSERT_GT(twisted_contacts(a).first, 0);
  const SimulationState st = a.save_state();
  Simulation b;
  b.material = a.material;
  b.settings = a.settings;
  b.restore_state(st);
  a.run_steps(2000);
  b.run_steps(2000);
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_EQ(a.spheres.position[i], b.spheres.position[i]) << i;
    EXPECT_EQ(a.spheres.angular_velocity[i], b.spheres.angular_velocity[i]) << i;
  }
  EXPECT_EQ(a.ledger().plastic_roll, b.ledger().plastic_roll);
}

// --- scene keys --------------------------------------------------------------------------------

namespace {
const char* kMoments = "material: {rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4, ";
std::string scene_error(const std::string& material_tail) {
  try {
    parse_scene(std::string(kMoments) + material_tail + "}\n", "t.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

TEST(TwistingScene, KeysResolveIntoTheMaterial) {
  const TriaxialScene d = parse_scene("{}", "d.yaml");
  EXPECT_EQ(d.material.twisting, Twisting::with_rolling);
  const TriaxialScene s = parse_scene(std::string(kMoments) +
                                          "twisting: separate, twisting_stiffness_coefficient: 2.0, "
                                          "twisting_limit_coefficient: 0.3}\n",
                                      "s.yaml");
  EXPECT_EQ(s.material.twisting, Twisting::separate);
  EXPECT_EQ(s.material.twisting_stiffness_coefficient, 2.0);
  EXPECT_EQ(s.material.twisting_limit_coefficient, 0.3);
  EXPECT_EQ(parse_scene(std::string(kMoments) + "twisting: off}\n", "o.yaml").material.twisting, Twisting::off);
}

TEST(TwistingScene, WrongValuesAreRefusedNamingTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"twisting: sideways", "key 'material.twisting': 'sideways' is not one of: with_rolling, off, separate"},
      {"twisting_stiffness_coefficient: 2.0",
       "key 'material.twisting_stiffness_coefficient': is read only with material.twisting: separate (the scene has "
       "'with_rolling')"},
      {"twisting: off, twisting_limit_coefficient: 0.4",
       "key 'material.twisting_limit_coefficient': is read only with material.twisting: separate (the scene has "
       "'off')"},
      {"twisting: separate", "key 'material.twisting': 'separate' needs material.twisting_stiffness_coefficient > 0"},
      {"twisting: separate, twisting_stiffness_coefficient: 0",
       "key 'material.twisting_stiffness_coefficient': must be > 0 with material.twisting: separate"},
      {"twisting: separate, twisting_stiffness_coefficient: 2",
       "key 'material.twisting': 'separate' needs material.twisting_limit_coefficient > 0"},
      {"twisting: separate, twisting_stiffness_coefficient: 2, twisting_limit_coefficient: 0",
       "key 'material.twisting_limit_coefficient': must be > 0 with material.twisting: separate"},
      {"twisting: separate, twisting_stiffness_coefficient: 1, twisting_limit_coefficient: 11",
       "key 'material.twisting_limit_coefficient': value 11 is outside the allowed range [0, 10]"},
      {"twisting: separate, twisting_stiffness_coefficient: -1",
       "key 'material.twisting_stiffness_coefficient': value -1 is outside the allowed range [0, 100]"},
  };
  for (const auto& [tail, words] : cases) {
    const std::string msg = scene_error(tail);
    EXPECT_NE(msg.find(words), std::string::npos) << tail << "\n  gave: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  // off and separate split a moment: without one they are refused.
  try {
    parse_scene("material: {twisting: off}\n", "n.yaml");
    ADD_FAILURE() << "twisting: off without rolling resistance was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'material.twisting': 'off' splits the contact moment: it needs "
                                         "material.rolling_stiffness_coefficient > 0"),
              std::string::npos)
        << e.what();
  }
}
