// Bodies renumbered in a spatial order (simulation/body_order.hpp): the
// bodies follow their cells' Morton keys with cluster members together, a
// round trip is the identity to the bit, and a renumbered state steps to the
// same motion, body by body, to round-off (only the order of the sums changes).
#include <gtest/gtest.h>

#include "scenes.hpp"
#include "simulation/body_order.hpp"

using namespace triax;

namespace {

// A grid packing squeezed by its walls until most grains touch (contacts
// with shear and moment history, and with the walls: one per two grains), fast: at 100 times
// the density, so the step is 10 times longer.
SimulationState squeezed_state(const std::vector<int>& cluster_shapes, int grains) {
  Simulation sim;
  sim.material = triax::testing::sand_with_moments();
  sim.settings.damping = 0.08;
  generate_grid_specimen(sim, Grading{}, cluster_shapes, grains * 8.18e-8, 0.008, 7);
  sim.initialise();
  sim.scale_density(100);
  triax::testing::random_velocities(sim, 0.02, 3);
  for (int k = 0; k < 20 && sim.contact_count() < static_cast<std::size_t>(grains / 2); ++k)
    triax::testing::compress(sim, 1.0, 200);
  triax::testing::stop_walls(sim);
  return sim.save_state();
}

int c6_index() {
  const auto& shapes = ShapeLibrary::instance().shapes();
  for (std::size_t k = 0; k < shapes.size(); ++k)
    if (shapes[k].name == "C6") return static_cast<int>(k);
  return -1;
}

Simulation restored(const SimulationState& st) {
  Simulation sim;
  sim.material = triax::testing::sand_with_moments();
  sim.settings.damping = 0.08;
  sim.restore_state(st);
  sim.scale_density(100, false);  // the saved state's masses (the state keeps its velocities and dt)
  return sim;
}

void expect_same_bits(const SimulationState& x, const SimulationState& y) {
  ASSERT_EQ(x.radius.size(), y.radius.size());
  for (std::size_t i = 0; i < x.radius.size(); ++i) {
    EXPECT_EQ(x.position[i], y.position[i]) << "sphere " << i;
    EXPECT_EQ(x.velocity[i], y.velocity[i]) << "sphere " << i;
    EXPECT_EQ(x.owner[i], y.owner[i]) << "sphere " << i;
  }
  EXPECT_EQ(x.cluster_position, y.cluster_position);
  ASSERT_EQ(x.pairs.size(), y.pairs.size());
  for (std::size_t p = 0; p < x.pairs.size(); ++p) {
    EXPECT_EQ(x.pairs.a[p], y.pairs.a[p]);
    EXPECT_EQ(x.pairs.b[p], y.pairs.b[p]);
    EXPECT_EQ(x.pairs.history[p].shear_force, y.pairs.history[p].shear_force);
    EXPECT_EQ(x.pairs.history[p].moment, y.pairs.history[p].moment);
  }
  EXPECT_EQ(x.wall_contacts.sphere, y.wall_contacts.sphere);
}

void check_order(const std::vector<int>& cluster_shapes, int grains) {
  const SimulationState st = squeezed_state(cluster_shapes, grains);
  ASSERT_GT(std::count(st.pairs.active.begin(), st.pairs.active.end(), 1), grains / 4)
      << st.pairs.size() << " candidates";
  const BodyPermutation order = spatial_order(st);
  const SimulationState sorted = permuted(st, order);
  // Members stay contiguous after their cluster, in the shape's order.
  for (std::size_t i = 1; i < sorted.owner.size(); ++i)
    if (sorted.owner[i - 1] >= 0) {
      EXPECT_GE(sorted.owner[i], sorted.owner[i - 1]) << "sphere " << i;
    }
  // Free spheres, then clusters, in the order of their cells' Morton keys.
  const std::size_t n_free = static_cast<std::size_t>(std::count(sorted.owner.begin(), sorted.owner.end(), -1));
  const std::vector<Vec3> free_centres(sorted.position.begin(),
                                       sorted.position.begin() + static_cast<std::ptrdiff_t>(n_free));
  const auto nondecreasing = [](const std::vector<std::uint64_t>& k) { return std::is_sorted(k.begin(), k.end()); };
  if (cluster_shapes.empty()) {
    double mean_d = 0;
    for (double r : st.radius) mean_d += 2 * r / static_cast<double>(st.radius.size());
    EXPECT_TRUE(nondecreasing(morton_keys(free_centres, mean_d)));
    EXPECT_FALSE(nondecreasing(morton_keys(st.position, mean_d)));  // the grid's rows are not that order
  } else {
    double mean_grain = 0;
    for (double d : st.cluster_diameter) mean_grain += d / static_cast<double>(st.cluster_diameter.size());
    EXPECT_TRUE(nondecreasing(morton_keys(sorted.cluster_position, mean_grain)));
    EXPECT_FALSE(nondecreasing(morton_keys(st.cluster_position, mean_grain)));
  }
  expect_same_bits(permuted(sorted, inverse(order)), st);

  // The same motion, body by body, to round-off.
  Simulation plain = restored(st), renumbered = restored(sorted);
  plain.run_steps(200);
  renumbered.run_steps(200);
  const SimulationState a = plain.save_state(), b = renumbered.save_state();
  double v_max = 0;
  for (const Vec3& v : a.velocity) v_max = std::max(v_max, v.norm());
  ASSERT_GT(v_max, 0);
  for (std::size_t i = 0; i < a.radius.size(); ++i) {
    const std::size_t j = static_cast<std::size_t>(order.sphere[i]);
    EXPECT_LT((a.position[i] - b.position[j]).norm(), 1e-12) << "sphere " << i;
    EXPECT_LT((a.velocity[i] - b.velocity[j]).norm(), 1e-8 * v_max) << "sphere " << i;
  }
  EXPECT_NEAR(plain.ledger().plastic(), renumbered.ledger().plastic(), 1e-9 * plain.ledger().plastic());
  EXPECT_EQ(plain.contact_count(), renumbered.contact_count());
}

}  // namespace

TEST(BodyOrder, SpheresCloserInMemoryAndTheSameMotion) { check_order({}, 270); }

TEST(BodyOrder, ClustersCloserInMemoryAndTheSameMotion) { check_order({c6_index()}, 100); }

TEST(BodyOrder, MortonKeysFollowTheCells) {
  // Cells (0,0,0) < (1,0,0) < (0,1,0) < (1,1,0) < (0,0,1): x is the lowest bit.
  const std::vector<Vec3> x = {Vec3(0, 0, 1.5), Vec3(1.5, 1.5, 0), Vec3(0, 1.5, 0), Vec3(1.5, 0, 0), Vec3(0, 0, 0)};
  const std::vector<std::uint64_t> k = morton_keys(x, 1.0);
  EXPECT_EQ(k[4], 0u);
  EXPECT_EQ(k[3], 1u);
  EXPECT_EQ(k[2], 2u);
  EXPECT_EQ(k[1], 3u);
  EXPECT_EQ(k[0], 4u);
}
