// Flexible membranes (boundaries/membranes.hpp): the pressure on a part, the
// volume they enclose, the confinement they give and the whole test with them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/result_file.hpp"
#include "io/state_file.hpp"
#include "scene/scene.hpp"
#include "scenes.hpp"
#include "triaxial/triaxial_driver.hpp"

namespace triax {
namespace {

// A 20 mm box with membranes of 1.1 x 2.5 mm spheres at 2.5 mm spacing.
struct BoxWithMembranes {
  WallBox box;
  Membranes membranes;
  static constexpr double side = 0.02, pressure = 2e5;
  BoxWithMembranes(int parts = 4, bool links = false) {
    for (int w = 0; w < kWallCount; ++w) box.wall[w].position_m = wall_is_min(w) ? 0.0 : side;
    membranes.set_box(&box);
    MembraneSettings s;
    s.sphere_diameter_m = 1.1 * 0.0025;
    s.spacing_m = 0.0025;
    s.grain_contact_modulus_Pa = 3e8;
    s.density_kg_m3 = 2600;
    s.confining_pressure_Pa = pressure;
    s.pressure_parts = parts;
    s.links = links;
    membranes.place(s);
  }
};

TEST(Membranes, PlacedFlatTheyEncloseTheBoxAndThePartsTileTheFaces) {
  BoxWithMembranes b;
  const double s = BoxWithMembranes::side;
  EXPECT_NEAR(b.membranes.enclosed_volume_m3(), s * s * s, 1e-12 * s * s * s);
  EXPECT_NEAR(b.membranes.mid_height_area_m2(), s * s, 1e-12 * s * s);
  for (int f = 0; f < 4; ++f) {
    Vec3 total = Vec3::Zero();
    for (int p = 0; p < 4; ++p) total += b.membranes.part_vector_area(f, p);
    Vec3 expected = Vec3::Zero();
    expected[f / 2] = (f % 2 == 0 ? 1.0 : -1.0) * s * s;  // inward
    EXPECT_NEAR((total - expected).norm(), 0, 1e-12 * s * s) << "face " << f;
  }
}

// Part 1 of face x_min tilted about its row axis (y) by 20 degrees: its
// spheres moved onto the tilted plane through the part's mid-height. The
// force sigma_c x area is along the plane's inward normal and its magnitude is
// sigma_c x width x (part height / cos 20 deg): the part is cut by the
// horizontal planes bounding it.
TEST(Membranes, PressureForceOnATiltedFlatPartIsSigmaTimesItsArea) {
  BoxWithMembranes b;
  const double s = BoxWithMembranes::side, tilt = degrees_to_radians(20);
  MembraneState st = b.membranes.state();
  const double z_mid = 1.5 * s / 4;  // mid-height of part 1 of 4
  for (std::size_t i = 0; i < st.position.size(); ++i) {
    if (st.face[i] != 0 || st.part[i] != 1) continue;
    // x grows with z: the plane x = x0 + tan(tilt) (z - z_mid)
    st.position[i].x() += std::tan(tilt) * (st.position[i].z() - z_mid);
  }
  b.membranes.restore(st);
  const Vec3 area = b.membranes.part_vector_area(0, 1);
  const double part_height = s / 4;
  const Vec3 normal(std::cos(tilt), 0, -std::sin(tilt));  // inward, perpendicular to the tilted plane
  const Vec3 force = BoxWithMembranes::pressure * area;
  const double expected = BoxWithMembranes::pressure * s * part_height / std::cos(tilt);
  EXPECT_NEAR(force.norm(), expected, 1e-9 * expected);
  EXPECT_NEAR(force.normalized().dot(normal), 1.0, 1e-12);
}

// A square barrel: every face's inner surface at a(z) = a0 + b sin(pi z / H)
// from the axis, uniform across the face. Exact volume
// int (2a)^2 dz = 4 (a0^2 H + 4 a0 b H / pi + b^2 H / 2).
TEST(Membranes, VolumeOfASyntheticBarrelWithinHalfAPercent) {
  BoxWithMembranes b(8);
  const double s = BoxWithMembranes::side, a0 = 0.5 * s, bulge = 0.1 * s, c = 0.5 * s;
  MembraneState st = b.membranes.state();
  for (std::size_t i = 0; i < st.position.size(); ++i) {
    const int f = st.face[i], axis = f / 2;
    const double out = f % 2 == 0 ? -1.0 : 1.0;
    const double a = a0 + bulge * std::sin(kPi * st.position[i].z() / s);
    st.position[i][axis] = c + out * (a + st.radius_m);  // inner surface at a
  }
  b.membranes.restore(st);
  const double exact = 4 * (a0 * a0 * s + 4 * a0 * bulge * s / kPi + bulge * bulge * s / 2);
  const double measured = b.membranes.enclosed_volume_m3();
  const double error = std::abs(measured - exact) / exact;
  RecordProperty("barrel_volume_relative_error", std::to_string(error));
  std::printf("barrel volume: measured %.6e exact %.6e relative error %.3e\n", measured, exact, error);
  EXPECT_LT(error, 5e-3);
}

// The pressure's horizontal resultant is zero on a shape whose part areas do
// not close (every sphere moved at random by up to 0.3 mm): the raw parts'
// forces do not cancel, the applied ones do, to rounding.
TEST(Membranes, PressureResultantIsZeroOnAnIrregularShape) {
  BoxWithMembranes b(4, true);
  MembraneState st = b.membranes.state();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3e-4, 3e-4);
  for (Vec3& x : st.position) x += Vec3(u(rng), u(rng), u(rng));
  b.membranes.restore(st);
  b.membranes.set_pressure_fraction(1);  // placed for seating at 0
  Vec3 raw = Vec3::Zero();
  for (int f = 0; f < 4; ++f)
    for (int p = 0; p < 4; ++p) raw += BoxWithMembranes::pressure * b.membranes.part_vector_area(f, p);
  std::vector<Vec3> force;
  b.membranes.pressure_forces(force);
  Vec3 sum = Vec3::Zero();
  double scale = 0;
  for (const Vec3& f : force) sum += f, scale += f.head<2>().norm();
  std::printf("pressure resultant: raw %.3e N, applied %.3e N (sum of |f| %.3e N)\n", raw.head<2>().norm(),
              sum.head<2>().norm(), scale);
  EXPECT_GT(raw.head<2>().norm(), 1e-6 * scale);  // the parts alone do not close
  EXPECT_LT(sum.head<2>().norm(), 1e-13 * scale);
}

// The affine rule: with the platens moving (and no grain), every membrane
// sphere keeps its height fraction (z - z_bottom) / (z_top - z_bottom), and
// the bottom and top rows stay clear of the platens.
TEST(Membranes, HeightsFollowThePlatensAffinely) {
  BoxWithMembranes b(4, true);
  MembraneState st = b.membranes.state();
  st.confining_pressure_Pa = 0;  // no grains to push on: the spheres stay on their faces
  b.membranes.restore(st);
  const std::vector<double> s0 = b.membranes.height_fractions();
  SphereStore grains;
  const AnyContactLaw law{LinearContactLaw<false>(GrainMaterial{}, 0.5)};
  b.membranes.build_candidates(grains, 1e-4);
  b.box.wall[4].velocity_m_s = 0.3;  // the bottom up
  b.box.wall[5].velocity_m_s = -0.1;
  EnergyLedger ledger;
  const double dt = 1e-5;
  for (int k = 0; k < 2000; ++k) {
    const BoundaryStepInputs in{grains, law, dt, 0.2, true, 1000};
    b.membranes.control(in, ledger);
    b.box.advance(dt);
  }
  const double z0 = b.box.wall[4].position_m, z1 = b.box.wall[5].position_m;
  ASSERT_NEAR(z1 - z0, 0.02 - 2000 * dt * 0.4, 1e-12);
  const auto& x = b.membranes.positions();
  double worst = 0, clearance = 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, std::abs((x[i].z() - z0) / (z1 - z0) - s0[i]));
    clearance = std::min({clearance, x[i].z() - z0, z1 - x[i].z()});
  }
  std::printf("affine heights after 40 %% shortening: worst fraction change %.2e, clearance %.3e m\n", worst,
              clearance);
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(clearance, 0.5 * b.membranes.radius_m());  // (1 - 0.4) of a radius
}

// Bonded: each row is a ring (neighbours along it, the four corners), no
// links between rows, and a link pushed shorter carries nothing.
TEST(Membranes, LinksAreTensionOnlyRingsAroundTheRows) {
  BoxWithMembranes b(4, true);
  MembraneState st = b.membranes.state();
  std::size_t expected = 0;
  for (std::size_t i = 0; i + 1 < st.position.size(); ++i)
    expected += st.face[i + 1] == st.face[i] && st.row[i + 1] == st.row[i];
  expected += 4 * static_cast<std::size_t>(st.rows);
  EXPECT_EQ(st.link_a.size(), expected);
  for (std::size_t l = 0; l < st.link_a.size(); ++l) EXPECT_EQ(st.row[st.link_a[l]], st.row[st.link_b[l]]) << l;
  EXPECT_EQ(b.membranes.own_elastic_energy(), 0.0);
  // Sphere 1 of the first row toward sphere 0: one link shorter, one longer.
  const Vec3 along = (st.position[1] - st.position[0]).normalized();
  st.position[1] -= 1e-4 * along;
  b.membranes.restore(st);
  const double k = 0.01 * 3e8 * b.membranes.radius_m();
  EXPECT_NEAR(b.membranes.own_elastic_energy(), 0.5 * k * 1e-8, 1e-6 * 0.5 * k * 1e-8);
  EXPECT_EQ(BoxWithMembranes(4, false).membranes.link_count(), 0u);
}

TEST(Membranes, MorePressurePartsThanRowsIsRefusedNamingTheKey) {
  try {
    BoxWithMembranes b(40);
    FAIL() << "placed 40 parts on " << b.membranes.state().rows << " rows";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("membranes.pressure_parts"), std::string::npos) << e.what();
  }
}

// The small test scene: 1.5 cm cube of 1.25-3.75 mm spheres with moments
// (tests/data/tiny.yaml), membranes in 4 parts.
// The scene's default variant (membranes.links), as the solver reads it.
bool default_links() { return parse_scene("walls: {lateral: membranes}\n", "d.yaml").membrane_links; }

std::string membrane_scene(bool links, double target_strain) {
  return testing::tiny_scene_head() +
         "numerics: {max_overlap_fraction: 3}\n"
         "loading: {speed_m_s: 0.2, target_strain: " +
         std::to_string(target_strain) +
         "}\n"
         "walls: {lateral: membranes}\n"
         "membranes: {pressure_parts: 4, links: " +
         (links ? "true" : "false") +
         "}\n"
         "output: {interval_strain: 0.0005, snapshot_strains: []}\n";
}

// The stress the grains carry: Love's average over the grains,
// sigma = (1/V) sum over grains, over each grain's contacts, of
// -f (x) (x_contact - x_grain) (compression positive): the grain-grain
// contacts give f (x) the branch vector (f on the second grain), the
// boundary's (membrane spheres, platens) the force on the grain times its
// centre-to-contact vector; V is the volume the membranes enclose.
// The pressure is applied to the membrane spheres; this reads what reached
// the grains. (Without the boundary terms the estimate is low by about a
// grain diameter over the width: 20 % on this 6 d50 specimen.)
Vec3 stress_in_grains(const Simulation& sim) {
  const PairContacts& pc = sim.pair_contacts();
  const SphereStore& sp = sim.spheres;
  Vec3 sum = Vec3::Zero(), boundary = Vec3::Zero();
  for (std::size_t p = 0; p < pc.size(); ++p) {
    if (!pc.active[p]) continue;
    const ContactHistory& h = pc.history[p];
    const Vec3 f = h.normal_force * h.normal + h.shear_force;
    sum += f.cwiseProduct(Vec3(sp.position[pc.b[p]] - sp.position[pc.a[p]]));
  }
  const WallContacts& wc = sim.wall_contacts();
  for (std::size_t q = 0; q < wc.size(); ++q) {
    if (!wc.active[q]) continue;
    const Vec3 n = wc.history[q].normal;  // from the grain toward the wall
    boundary += wc.load[q].force_on_sphere.cwiseProduct(Vec3(sp.radius[wc.sphere[q]] * n));
  }
  // Membrane contacts, recomputed by their law (Membranes::evaluate_contacts).
  const Membranes& m = sim.membranes();
  const MembraneState st = m.state();
  for (std::size_t g = 0; g < sp.size(); ++g)
    for (const Vec3& xm : m.positions()) {
      const Vec3 d = xm - sp.position[g];
      const double rg = sp.radius[g], overlap = rg + m.radius_m() - d.norm();
      if (overlap <= 0) continue;
      const double fn = st.contact_modulus_Pa * 2 * rg * m.radius_m() / (rg + m.radius_m()) * overlap;
      const Vec3 u = d.normalized();
      boundary += (-fn * u).cwiseProduct(Vec3((rg - 0.5 * overlap) * u));
    }
  return (sum - boundary) / m.enclosed_volume_m3();
}

// The membrane's own share: Love's sum over its taut ring links,
// (1/V) sum T d (x) d / |d| (tension positive). Tension-only links ratchet:
// grains push the row spheres along the row both ways, only the pulls are
// resisted, so some links stay taut and the ring carries a hoop stress that
// adds to the confinement (a real triaxial test corrects for its membrane's
// stiffness the same way).
Vec3 stress_in_links(const Simulation& sim) {
  const Membranes& m = sim.membranes();
  const MembraneState st = m.state();
  const double k_link = st.contact_modulus_Pa * m.radius_m();
  Vec3 sum = Vec3::Zero();
  for (std::size_t l = 0; l < st.link_a.size(); ++l) {
    const Vec3 d = m.positions()[st.link_b[l]] - m.positions()[st.link_a[l]];
    const double len = d.norm();
    if (len > st.link_rest_m[l]) sum += k_link * (len - st.link_rest_m[l]) / len * d.cwiseProduct(d);
  }
  return sum / m.enclosed_volume_m3();
}

// Isotropic: the membranes seated, the platens (nearly) held. The grains
// carry about sigma_c on all three axes (the pressure reaches them whole: no
// clamped row takes a share) and sigma1, the grains' push on the platens, is
// sigma_c (the membrane carries no axial load). The volume is the one the
// grains' contact surface encloses (Membranes::contact_depth_m: the grains
// touch 0.4 mm beyond the spheres' inner tips on this specimen; measured
// from the tips the lateral excess was +15 % instead of +10 %). Measured on
// this 6 d50 specimen: vertical +3 %, sigma1 +4 %, lateral +8 to +10 %, not
// the 2 % hoped for: the ring links' hoop stress is +13 % of sigma_c here
// (printed), the ends of each row a third of its spheres. The same test on
// a 3 cm specimen (12 d50, 8 parts, run by hand): lateral +5.6/+4.6 %,
// vertical +1.8 %, sigma1 +1.2 %, the hoop stress 7.5 %: the excess halves
// with the width. (The clamped membrane gave -43 %; the unbonded one
// collapses.)
TEST(Membranes, AnIsotropicStateHoldsSigma) {
  TriaxialScene scene = parse_scene(membrane_scene(default_links(), 1e-4), "iso.yaml");
  scene.loading_speed_m_s = 1e-7;  // the platens stay put: an isotropic state
  TriaxialDriver d(scene);
  d.start();
  while (d.stage() != TestStage::loading || d.simulation().membranes().seating()) d.advance(200);
  Vec3 worst = Vec3::Zero();
  double worst_sigma1 = 0;
  const double p = scene.confining_pressure_Pa;
  for (int k = 0; k < 10; ++k) {
    d.advance(1000);
    const Vec3 s = stress_in_grains(d.simulation());
    const Vec3 links = stress_in_links(d.simulation());
    std::printf("  grains' stress %.4g %.4g %.4g Pa (the links' hoop %.3g %.3g), sigma1 %.4g Pa, volume %.4g m3\n",
                s.x(), s.y(), s.z(), links.x(), links.y(), d.axial_stress(),
                d.simulation().membranes().enclosed_volume_m3());
    for (int a = 0; a < 3; ++a) worst[a] = std::max(worst[a], std::abs(s[a] - p) / p);
    worst_sigma1 = std::max(worst_sigma1, std::abs(d.axial_stress() - p) / p);
  }
  std::printf("isotropic: worst deviation x %.1f %%, y %.1f %%, z %.1f %%, sigma1 %.1f %%\n", 100 * worst.x(),
              100 * worst.y(), 100 * worst.z(), 100 * worst_sigma1);
  EXPECT_LT(worst.x(), 0.12);
  EXPECT_LT(worst.y(), 0.12);
  EXPECT_LT(worst.z(), 0.05);
  EXPECT_LT(worst_sigma1, 0.05);
}

struct LoadedRun {
  std::size_t worst_escaped = 0;
  double worst_closure = 0;
  std::size_t rows = 0;
  double worst_drift = 0;  // of the grains' horizontal centre from its start, m
  double coordination_start = 0, coordination_end = 0;
};
LoadedRun load_with_membranes(bool links, double target) {
  TriaxialDriver d(parse_scene(membrane_scene(links, target), "m.yaml"));
  d.start();
  LoadedRun out;
  std::size_t rows_seen = 0;
  double w0 = 0, e0 = 0;
  auto total = [&](const Simulation& sim) {
    const EnergySnapshot e = sim.energy_state();
    const EnergyLedger& l = sim.ledger();
    return e.elastic() + e.kinetic() + l.plastic() + l.damping;
  };
  auto centre = [](const Simulation& sim) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& x : sim.spheres.position) c += x;
    return Vec3(c / static_cast<double>(sim.spheres.size()));
  };
  Vec3 c0 = Vec3::Zero();
  bool loading_seen = false;
  while (d.advance(100)) {
    if (d.stage() != TestStage::loading) continue;
    const Simulation& sim = d.simulation();
    if (!loading_seen) {  // the balance over the loading stage, seating included
      loading_seen = true;
      w0 = sim.ledger().boundary_work;
      e0 = total(sim);
      c0 = centre(sim);
    }
    out.worst_drift = std::max(out.worst_drift, (centre(sim) - c0).head<2>().norm());
    if (d.series().rows() == rows_seen) continue;  // a new row (or several) since the last look
    rows_seen = d.series().rows();
    ++out.rows;
    out.worst_escaped = std::max(out.worst_escaped, sim.membranes().escaped_grains(sim.spheres));
    const double w = sim.ledger().boundary_work - w0;
    if (w > 0) out.worst_closure = std::max(out.worst_closure, std::abs(w - (total(sim) - e0)) / w);
  }
  auto column = [&](const std::string& name) -> const std::vector<double>& {
    for (const auto& c : d.series().columns())
      if (c.name == name) return c.values;
    throw std::logic_error("no column " + name);
  };
  const std::vector<double>& coordination = column("coordination");
  const std::vector<double>& stage = column("stage");
  for (std::size_t i = 0; i < stage.size(); ++i)
    if (stage[i] == 2) {
      out.coordination_start = coordination[i];
      break;
    }
  out.coordination_end = coordination.back();
  return out;
}

TEST(Membranes, EnergyBalanceClosesBelowOnePercentWithMembranes) {
  const LoadedRun r = load_with_membranes(default_links(), 0.03);
  std::printf("membranes to 3 %%: %zu rows, worst closure %.2e, centre drift %.2e m\n", r.rows, r.worst_closure,
              r.worst_drift);
  EXPECT_GT(r.rows, 20u);  // rows seen between advance() calls of 100 steps
  EXPECT_LT(r.worst_closure, 0.01);
}

// The default membrane: no grain beyond the outermost membrane centres of a
// face (or a platen) at any row, the balance closes and the specimen stays
// where it is (no net pressure force; d50 is 2.5 mm).
TEST(Membranes, LoadedToFifteenPercentNoGrainEscapes) {
  const LoadedRun r = load_with_membranes(default_links(), 0.15);
  std::printf(
      "membranes to 15 %%: %zu rows, worst escaped %zu, worst closure %.2e, centre drift %.2e m, coordination %.2f -> "
      "%.2f\n",
      r.rows, r.worst_escaped, r.worst_closure, r.worst_drift, r.coordination_start, r.coordination_end);
  EXPECT_GT(r.rows, 100u);
  EXPECT_EQ(r.worst_escaped, 0u);
  EXPECT_LT(r.worst_closure, 0.01);
  EXPECT_LT(r.worst_drift, 0.1 * 0.0025);
}

// A state file written during the seating and one written during the
// loading resume to the same bits as the run that went on (/state/membranes).
TEST(Membranes, StateFilesDuringSeatingAndLoadingResumeBitForBit) {
  const TriaxialScene scene = parse_scene(membrane_scene(default_links(), 0.01), "r.yaml");
  TriaxialDriver d(scene);
  d.start();
  while (d.stage() != TestStage::loading) d.advance(200);
  ASSERT_TRUE(d.simulation().membranes().seating());
  const std::string dir = ::testing::TempDir();
  d.advance(1000);  // into the hand-over
  write_state_file(dir + "/seating.h5", d, "checkpoint", 0, "");
  while (d.simulation().membranes().seating()) d.advance(200);
  d.advance(3000);
  write_state_file(dir + "/loading.h5", d, "checkpoint", 0, "");
  while (d.advance(1000)) {
  }
  for (const char* name : {"/seating.h5", "/loading.h5"}) {
    const LoadedState st = read_state_file(dir + name);
    TriaxialDriver r(scene);
    r.restore(st.simulation, st.driver, st.series, st.snapshots);
    while (r.advance(1000)) {
    }
    ASSERT_EQ(r.series().rows(), d.series().rows()) << name;
    for (std::size_t c = 0; c < d.series().columns().size(); ++c)
      EXPECT_EQ(r.series().columns()[c].values, d.series().columns()[c].values)
          << name << " " << d.series().columns()[c].name;
    EXPECT_EQ(r.simulation().membranes().positions(), d.simulation().membranes().positions()) << name;
  }
}

}  // namespace
}  // namespace triax
