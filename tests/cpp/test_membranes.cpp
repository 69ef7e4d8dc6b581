// Flexible membranes (boundaries/membranes.hpp): the pressure on a part, the
// volume they enclose, the confinement they give and the whole test with them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <utility>

#include "io/result_file.hpp"
#include "io/state_file.hpp"
#include "scene/scene.hpp"
#include "scenes.hpp"
#include "triaxial/triaxial_driver.hpp"

namespace triax {
namespace {

// The membranes of a scene once placed (the test fails where there are none).
const Membranes& membranes_of(const Simulation& sim) {
  const Membranes* m = sim.find_boundary<Membranes>();
  if (!m) throw std::logic_error("no membranes placed");
  return *m;
}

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
// links between rows. A sphere moved along its row, the ring's perimeter
// unchanged: the spacing spring resists both links (the shortened one too),
// energy 1/2 k_s a (eps^2) for each, k_s = 10 Ec_m r x the ring's mean link.
TEST(Membranes, LinksAreRingsAroundTheRowsResistingBothWays) {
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
  const double a = (st.position[1] - st.position[0]).norm(), delta = 1e-5;
  st.position[1] -= delta * along;
  b.membranes.restore(st);
  double ring = 0;
  int links = 0;
  for (std::size_t l = 0; l < st.link_a.size(); ++l)
    if (st.row[st.link_a[l]] == 0) ring += st.link_rest_m[l], ++links;
  const double k_s = 10 * 0.01 * 3e8 * b.membranes.radius_m() * ring / links;  // kSpacingStiffness = 10
  const double expected_energy = 2 * 0.5 * k_s * a * (delta / a) * (delta / a);
  EXPECT_NEAR(b.membranes.own_elastic_energy(), expected_energy, 1e-6 * expected_energy);
  std::vector<double> t;
  b.membranes.ring_tensions(t);
  EXPECT_NEAR(t[0], -k_s * delta / a, 1e-6 * k_s * delta / a);  // the shortened link pushes
  EXPECT_NEAR(t[1], k_s * delta / a, 1e-6 * k_s * delta / a);
  EXPECT_EQ(BoxWithMembranes(4, false).membranes.link_count(), 0u);
}

// With membranes.link_contacts a grain meets the bonded membrane's ring
// links' capsules, not only the spheres: in a ring stretched so that two
// neighbours are a small grain's diameter and more apart (a quarter's
// widening of the paper-size specimen opened its rows so), the grain in the
// gap is pushed back by k (rg + r - D), D its centre's distance from the
// link, k the sphere law's stiffness, the force shared by the two spheres by
// its place along the link; the spheres alone (the default, or unbonded)
// let it through untouched. The force is the gradient of the contact's
// energy (the ledger sees what the force does).
TEST(Membranes, AGrainInAStretchedRingsGapMeetsTheLink) {
  for (const auto [links, link_contacts] : {std::pair{true, true}, {true, false}, {false, true}}) {
    BoxWithMembranes b(4, links);
    b.membranes.set_link_contacts(link_contacts);
    MembraneState st = b.membranes.state();
    st.confining_pressure_Pa = 0;
    // Face y_min (2), row 0: spheres 2 and 3 (not row ends); sphere 3 and
    // the rest of the row moved along +x so 2-3 are 2r + 2 mm apart.
    int i = -1;
    for (std::size_t k = 0; k < st.position.size(); ++k)
      if (st.face[k] == 2 && st.row[k] == 0 && st.column_end[k] == 0) {
        i = static_cast<int>(k) + 1;
        break;
      }
    ASSERT_GE(i, 0);
    const double r = b.membranes.radius_m(), spacing = 2 * r + 2e-3;
    const double shift = spacing - (st.position[i + 1].x() - st.position[i].x());
    for (std::size_t k = i + 1; k < st.position.size() && st.face[k] == 2 && st.row[k] == 0; ++k)
      st.position[k].x() += shift;
    b.membranes.restore(st);
    // The grain's centre 0.3 mm inside the link's line, 0.4 of the way from
    // sphere i: beyond the reach of either sphere and of the next row.
    const double rg = 0.4e-3, t = 0.4, D = 0.3e-3;
    SphereStore grains;
    grains.add(Vec3(st.position[i].x() + t * spacing, st.position[i].y() + D, st.position[i].z()), rg, 2600);
    const AnyContactLaw law{LinearContactLaw<false>(GrainMaterial{}, 0.5)};
    b.membranes.build_candidates(grains, 1e-4);
    const BoundaryStepInputs in{grains, law, 1e-6, 0.7, true, 1000};
    b.membranes.evaluate_contacts(in);
    Vec3 force = Vec3::Zero();
    for (const auto& c : b.membranes.grain_contacts(grains)) force += c.force_on_grain;
    const double k = 0.01 * 3e8 * 2 * rg * r / (rg + r);
    if (!links || !link_contacts) {
      EXPECT_EQ(force.norm(), 0.0);  // through the gap untouched
      continue;
    }
    EXPECT_NEAR(force.y(), k * (rg + r - D), 1e-9 * k * r);
    EXPECT_NEAR(force.x(), 0.0, 1e-9 * k * r);
    // The energy's gradient: -dE/dy by central differences.
    auto energy = [&](double dy) {
      SphereStore g = grains;
      g.position[0].y() += dy;
      b.membranes.evaluate_contacts(BoundaryStepInputs{g, law, 1e-6, 0.7, true, 1000});
      std::vector<ContactElasticEnergy> e;
      b.membranes.contact_elastic_energies(g, law, e);
      double sum = 0;
      for (const auto& x : e) sum += x.normal;
      return sum;
    };
    const double h = 1e-7;
    EXPECT_NEAR(-(energy(h) - energy(-h)) / (2 * h), force.y(), 1e-6 * force.y());
    // Shared 3:2 by the two spheres: their velocities after one step from rest.
    b.membranes.evaluate_contacts(in);
    EnergyLedger ledger;
    b.membranes.control(in, ledger);
    const MembraneState after = b.membranes.state();
    EXPECT_NEAR(after.velocity[i].y() / after.velocity[i + 1].y(), (1 - t) / t, 1e-9);
    EXPECT_LT(after.velocity[i].y(), 0.0);  // pushed out
  }
}

// The membranes alone (no grains), stepped as in a run: damping 0.7.
void step_alone(BoxWithMembranes& b, EnergyLedger& ledger, int steps, double dt = 1e-5) {
  static const SphereStore grains;
  static const AnyContactLaw law{LinearContactLaw<false>(GrainMaterial{}, 0.5)};
  b.membranes.build_candidates(grains, 1e-4);
  for (int k = 0; k < steps; ++k) b.membranes.control(BoundaryStepInputs{grains, law, dt, 0.7, true, 1000}, ledger);
}

// Perimeter strain of ring j from the placed link lengths.
double ring_strain(const Membranes& m, int row) {
  const MembraneState st = m.state();
  double now = 0, placed = 0;
  for (std::size_t l = 0; l < st.link_a.size(); ++l)
    if (st.row[st.link_a[l]] == row) {
      now += (st.position[st.link_b[l]] - st.position[st.link_a[l]]).norm();
      placed += st.link_rest_m[l];
    }
  return now / placed - 1;
}

// A ring under pressure: the cell pressure turned outward (-p), no grains,
// so the rings alone hold it. At rest the force balance of half a square
// ring of width W gives the tension T = p W b / 2 (b the ring's band), the
// square's p R (as sigma_theta = p R / t of a thin cylinder), so the latex
// hoop strain is T / (E_m t_m b) = p W / (2 E_m t_m); the links' hoop
// stress (the membrane correction) is the pressure they hold, p. (With
// parts of unequal row counts a ring takes its part's share, not its band's.)
TEST(Membranes, RingUnderPressureCarriesTheClosedFormHoopTension) {
  BoxWithMembranes b(3, true);  // 9 rows, 3 to a part: each ring takes the pressure of its band
  MembraneState st = b.membranes.state();
  const double p = 2000;  // hoop strain about 5 %
  st.confining_pressure_Pa = -p;
  st.pressure_fraction = 1;
  b.membranes.restore(st);
  EnergyLedger ledger;
  step_alone(b, ledger, 60000);
  const auto bounds = b.membranes.bounds_m();
  const double width = 0.5 * (bounds[1].x() - bounds[0].x() + bounds[1].y() - bounds[0].y());
  const double expected = p * width / (2 * st.latex_modulus_Pa * st.latex_thickness_m);
  const int mid = static_cast<int>(st.rows) / 2;
  const double strain = ring_strain(b.membranes, mid);
  const double hoop = 0.5 * (b.membranes.hoop_stress_Pa(0) + b.membranes.hoop_stress_Pa(1));
  const double kinetic = b.membranes.own_kinetic_energy(1e-5), elastic = b.membranes.own_elastic_energy();
  // The cut: the link of the mid ring nearest the middle of face y_min, its
  // force along x against p W_x b / 2.
  std::vector<double> t;
  b.membranes.ring_tensions(t);
  const auto& x = b.membranes.positions();
  const double centre_x = 0.5 * (bounds[0].x() + bounds[1].x());
  std::size_t cut = 0;
  double best = 1e300;
  for (std::size_t l = 0; l < st.link_a.size(); ++l) {
    const int a = st.link_a[l], c = st.link_b[l];
    if (st.row[a] != mid || st.face[a] != 2 || st.face[c] != 2) continue;
    const double off = std::abs(0.5 * (x[a].x() + x[c].x()) - centre_x);
    if (off < best) best = off, cut = l;
  }
  const Vec3 d = x[st.link_b[cut]] - x[st.link_a[cut]];
  const double cut_force = t[cut] * std::abs(d.x()) / d.norm();
  const double band = (b.box.wall[5].position_m - b.box.wall[4].position_m) / static_cast<double>(st.rows);
  const double closed = p * (bounds[1].x() - bounds[0].x()) * band / 2;
  std::printf(
      "ring under %.0f Pa: width %.4f m, tension at the cut %.4f N (closed form %.4f), hoop strain %.4f (closed form "
      "%.4f), hoop stress %.1f Pa, E_kin/E_el %.1e\n",
      p, width, cut_force, closed, strain, expected, hoop, kinetic / elastic);
  ASSERT_LT(kinetic, 1e-6 * elastic);  // at rest
  EXPECT_NEAR(cut_force, closed, 0.01 * closed);
  // The faces bow out between the corners, so the tension varies a little
  // around the ring: its mean strain within 5 % of the uniform ring's.
  EXPECT_NEAR(strain, expected, 0.05 * expected);
  EXPECT_NEAR(hoop, p, 0.03 * p);
  // The work of the pressure is the links' energy plus what the damping took.
  const double closure = std::abs(ledger.boundary_work - elastic - kinetic - ledger.damping) / ledger.boundary_work;
  EXPECT_LT(closure, 1e-3);
}

// No ratchet: spheres bunched along their rows, the rings' perimeters
// unchanged, carry no hoop stress (the spacing spring's length-weighted
// tension is zero), where tension-only links at the same stiffness, only
// their pulls resisted, would confine the specimen at first order.
TEST(Membranes, BunchedRowSpheresCarryNoHoopStress) {
  BoxWithMembranes b(4, true);
  MembraneState st = b.membranes.state();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-2e-5, 2e-5);
  for (std::size_t i = 0; i < st.position.size(); ++i) {
    if (st.column_end[i] != 0) continue;  // the row ends stay: each face's row keeps its length
    const int t = 1 - st.face[i] / 2;     // the axis along the row
    st.position[i][t] += u(rng);
  }
  b.membranes.restore(st);
  const double k = 10 * 0.01 * 3e8 * b.membranes.radius_m();  // the spacing spring's stiffness
  double tension_only = 0;
  for (std::size_t l = 0; l < st.link_a.size(); ++l) {
    const Vec3 d = st.position[st.link_b[l]] - st.position[st.link_a[l]];
    if (d.norm() > st.link_rest_m[l]) tension_only += k * (d.norm() - st.link_rest_m[l]) * d.x() * d.x() / d.norm();
  }
  tension_only /= b.membranes.enclosed_volume_m3();
  const double hoop = b.membranes.hoop_stress_Pa(0);
  std::printf("bunched rows: hoop stress %.3g Pa, tension-only links %.3g Pa\n", hoop, tension_only);
  EXPECT_GT(tension_only, 100.0);
  EXPECT_LT(std::abs(hoop), 0.02 * tension_only);
}

// A load cycle: the outward pressure on, off, on again. Unloaded the rings
// come back to no hoop stress, and the second loading reaches the first's
// hoop stress: nothing is left over from the cycle. The end of the seating
// in between (a ring in tension: its hoop reference reset, the energy
// released booked as the boundary's work) keeps the ledger closed.
TEST(Membranes, LoadCycleLeavesNoHoopStressAndTheLedgerCloses) {
  BoxWithMembranes b(4, true);
  MembraneState st = b.membranes.state();
  const double p = 2000;
  st.confining_pressure_Pa = -p;
  st.pressure_fraction = 1;
  b.membranes.restore(st);
  EnergyLedger ledger;
  auto hoop = [&] { return 0.5 * (b.membranes.hoop_stress_Pa(0) + b.membranes.hoop_stress_Pa(1)); };
  auto closure = [&] {
    const double e = b.membranes.own_elastic_energy() + b.membranes.own_kinetic_energy(1e-5);
    return std::abs(ledger.boundary_work - e - ledger.damping) / ledger.damping;
  };
  step_alone(b, ledger, 40000);
  const double first = hoop();
  b.membranes.set_pressure_fraction(0);
  step_alone(b, ledger, 40000);
  const double unloaded = hoop();
  b.membranes.set_pressure_fraction(1);
  step_alone(b, ledger, 40000);
  const double second = hoop();
  const double before_reset = closure();
  const double elastic = b.membranes.own_elastic_energy();
  b.membranes.end_seating();  // the hoop reference is the stretched ring now
  const double after_reset = closure();
  step_alone(b, ledger, 1);  // books the released energy
  std::printf("load cycle: hoop %.1f -> %.3g -> %.1f Pa; closure %.1e, at the reset %.1e, after %.1e\n", first,
              unloaded, second, before_reset, after_reset, closure());
  EXPECT_NEAR(second, first, 1e-3 * first);
  EXPECT_LT(std::abs(unloaded), 1e-3 * first);
  EXPECT_LT(before_reset, 1e-3);
  EXPECT_LT(after_reset, 1e-3);
  EXPECT_LT(closure(), 1e-3);
  EXPECT_LT(b.membranes.own_elastic_energy(), 0.2 * elastic);  // the latex part released
  // Reset at the stretched state, the ring's hoop tension is gone.
  EXPECT_LT(hoop(), 0.2 * second);
}

// The hoop stress column: declared with membranes, absent with rigid walls
// (their files keep the columns and bits they had), in Pa.
// So is the count of escaped grains (Membranes::escaped_grains, every row).
TEST(Membranes, HoopStressColumnOnlyWithMembranes) {
  auto has = [](const std::string& text, const char* name, const char* unit) {
    const TriaxialDriver d(parse_scene(text, "c.yaml"));
    for (const auto& c : d.series().columns())
      if (c.name == std::string(name)) return c.unit == std::string(unit);
    return false;
  };
  const std::string with = testing::tiny_scene_head() + "walls: {lateral: membranes}\nmembranes: {pressure_parts: 4}\n";
  EXPECT_TRUE(has(with, "membrane_hoop_stress", "Pa"));
  EXPECT_FALSE(has(testing::tiny_scene_head(), "membrane_hoop_stress", "Pa"));
  EXPECT_TRUE(has(with, "membrane_escaped_grains", "1"));
  EXPECT_FALSE(has(testing::tiny_scene_head(), "membrane_escaped_grains", "1"));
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
  // Membrane contacts (spheres, or the ring links' capsules), as the step evaluated them.
  const Membranes& m = membranes_of(sim);
  for (const Membranes::GrainContact& c : m.grain_contacts(sp)) boundary += c.force_on_grain.cwiseProduct(c.branch_m);
  return (sum - boundary) / m.enclosed_volume_m3();
}

// Isotropic: the membranes seated, the platens (nearly) held. The grains
// carry sigma_c plus the links' hoop stress laterally (the membrane
// correction, Membranes::hoop_stress_Pa) and sigma_c vertically, and
// sigma1, the grains' push on the platens, is sigma_c (the membrane carries
// no axial load). The volume is the one the grains' contact surface
// encloses (Membranes::contact_depth_m). Returns the worst relative
// deviations over 10 looks 1000 steps apart: lateral x, y (from sigma_c and
// from the corrected sigma3), vertical, sigma1, and the worst hoop stress.
// Before the latex rings (tension-only stiff links: they ratcheted, hoop
// 13 % of sigma_c) the lateral excess was +9.7/+8.4 % on the 6 d50 specimen
// and +5.6/+4.6 % on the 12 d50 one.
// Starts `d` on its scene's prepared specimen. With TRIAX_SPECIMEN_DIR set
// (bench/membranes_isotropic.sh sets it), from the state file `name` there,
// written by the first run that needs it (`triax prepare`'s kind, its
// specimen key checked), so that reruns and other builds skip the
// preparation (most of the 12 d50 test's time); else prepared here. The
// seating and what follows run the same code either way (`triax run
// --specimen`).
void start_from_specimen(TriaxialDriver& d, const TriaxialScene& scene, const std::string& name) {
  const char* dir = std::getenv("TRIAX_SPECIMEN_DIR");
  if (!dir || !*dir) {
    d.start();
    return;
  }
  const std::string path = std::string(dir) + "/" + name;
  if (!std::ifstream(path).good()) {
    TriaxialDriver p(scene);
    p.stop_after_preparation();
    p.start();
    while (p.advance(1000)) {
    }
    write_state_file(path, p, "specimen", 0, "");
  }
  const LoadedState st = read_state_file(path);
  if (st.kind != "specimen" || st.specimen_key != specimen_key(scene))
    throw std::runtime_error(path + ": not a specimen of this scene (remove it to prepare it anew)");
  d.restore_prepared(st.simulation, st.driver);
}

struct Isotropic {
  Vec3 worst = Vec3::Zero(), worst_corrected = Vec3::Zero();
  double worst_sigma1 = 0, worst_hoop = 0;
};
Isotropic isotropic_state(double side_m, int parts) {
  std::string text = membrane_scene(default_links(), 1e-4);
  const std::string from = "side_m: 0.015";
  if (side_m != 0.015) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("the test scene has no " + from);
    text.replace(at, from.size(), "side_m: " + std::to_string(side_m));
    const std::string four = "pressure_parts: 4";
    text.replace(text.find(four), four.size(), "pressure_parts: " + std::to_string(parts));
  }
  TriaxialScene scene = parse_scene(text, "iso.yaml");
  scene.loading_speed_m_s = 1e-7;  // the platens stay put: an isotropic state
  TriaxialDriver d(scene);
  start_from_specimen(d, scene, "isotropic_" + std::to_string(side_m) + ".h5");
  while (d.stage() != TestStage::loading) d.advance(200);  // seated
  Isotropic out;
  const double p = scene.confining_pressure_Pa;
  for (int k = 0; k < 10; ++k) {
    d.advance(1000);
    const Vec3 s = stress_in_grains(d.simulation());
    const Membranes& m = membranes_of(d.simulation());
    const double hx = m.hoop_stress_Pa(0), hy = m.hoop_stress_Pa(1);
    std::printf("  grains' stress %.4g %.4g %.4g Pa (the links' hoop %.3g %.3g), sigma1 %.4g Pa, volume %.4g m3\n",
                s.x(), s.y(), s.z(), hx, hy, d.axial_stress(), m.enclosed_volume_m3());
    for (int a = 0; a < 3; ++a) out.worst[a] = std::max(out.worst[a], std::abs(s[a] - p) / p);
    out.worst_corrected.x() = std::max(out.worst_corrected.x(), std::abs(s.x() - p - hx) / p);
    out.worst_corrected.y() = std::max(out.worst_corrected.y(), std::abs(s.y() - p - hy) / p);
    out.worst_corrected.z() = out.worst.z();
    out.worst_sigma1 = std::max(out.worst_sigma1, std::abs(d.axial_stress() - p) / p);
    out.worst_hoop = std::max({out.worst_hoop, std::abs(hx) / p, std::abs(hy) / p});
  }
  std::printf(
      "isotropic %.3f m: worst deviation from sigma_c x %.1f %%, y %.1f %%, z %.1f %%, sigma1 %.1f %%; from the "
      "corrected sigma3 x %.1f %%, y %.1f %%; hoop stress at most %.2f %% of sigma_c\n",
      side_m, 100 * out.worst.x(), 100 * out.worst.y(), 100 * out.worst.z(), 100 * out.worst_sigma1,
      100 * out.worst_corrected.x(), 100 * out.worst_corrected.y(), 100 * out.worst_hoop);
  return out;
}

// The 6 d50 test specimen (1.5 cm, 4 parts). Measured (2026-12-24, the
// seating ended when the membrane is balanced and the platens are at
// sigma_c): worst of the 10 looks lateral x 2.0 %, y 4.1 % (the links' hoop
// stress, +-2.5 % of sigma_c, is most of it: 2.3 and 2.8 % from the
// corrected sigma3), vertical 1.0 %, sigma1 1.0 %, hoop stress at most
// 2.5 % of sigma_c. With the seating ended on E_kin alone (3 crossings
// after the hand-over, the grains still at 1.2 sigma_c laterally, relaxing
// against the held platens afterwards): 2.5, 6.2, 7.6 and 8.4 %. With the
// spacing spring at 1 Ec_m r (and the old end): 1.2, 3.5, 3.3 and 2.3 %, but
// a grain got out at 13 % in the 15 % test.
TEST(Membranes, AnIsotropicStateHoldsSigma) {
  const Isotropic r = isotropic_state(0.015, 4);
  EXPECT_LT(r.worst.x(), 0.06);
  EXPECT_LT(r.worst.y(), 0.06);
  EXPECT_LT(r.worst.z(), 0.03);
  EXPECT_LT(r.worst_sigma1, 0.03);
  EXPECT_LT(r.worst_hoop, 0.04);
}

// The 12 d50 specimen (3 cm, 1,722 grains, 8 parts; its preparation is
// 60,400 steps, minutes on one core: run by bench/membranes_isotropic.sh,
// which keeps the specimen for reruns): within 2 % of sigma_c on every axis.
// Measured (2026-12-24): lateral x 1.6 %, y 0.9 %, vertical 1.8 %, sigma1
// 1.4 %, hoop at most 1.2 % of sigma_c (the seating ended on E_kin alone:
// 1.5, 0.6, 1.1, 1.1 and 1.1 %).
TEST(Membranes, DISABLED_AnIsotropicStateHoldsSigmaAtTwelveGrainDiameters) {
  const Isotropic r = isotropic_state(0.03, 8);
  EXPECT_LT(r.worst.x(), 0.02);
  EXPECT_LT(r.worst.y(), 0.02);
  EXPECT_LT(r.worst.z(), 0.02);
  EXPECT_LT(r.worst_sigma1, 0.02);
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
    if (d.stage() != TestStage::seating && d.stage() != TestStage::loading) continue;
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
    out.worst_escaped = std::max(out.worst_escaped, membranes_of(sim).escaped_grains(sim.spheres));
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
  while (d.stage() != TestStage::seating) d.advance(200);
  ASSERT_TRUE(membranes_of(d.simulation()).seating());
  const std::string dir = ::testing::TempDir();
  d.advance(1000);  // into the hand-over
  write_state_file(dir + "/seating.h5", d, "checkpoint", 0, "");
  while (membranes_of(d.simulation()).seating()) d.advance(200);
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
    EXPECT_EQ(membranes_of(r.simulation()).positions(), membranes_of(d.simulation()).positions()) << name;
  }
}

}  // namespace
}  // namespace triax
