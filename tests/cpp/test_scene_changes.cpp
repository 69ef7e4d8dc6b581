// Which scene keys differ between two texts, and which may change on resume.
#include <gtest/gtest.h>

#include "core/core_types.hpp"
#include "scene/scene_changes.hpp"

using namespace triax;

TEST(SceneChanges, FindsChangedAddedAndRemovedKeysButNotRewording) {
  const std::string a =
      "seed: 1\nloading: {speed_m_s: 0.01, target_strain: 0.1}\noutput:\n  snapshot_strains: [0, 0.1]\n";
  // Same keys and values, other layout and comments: no change.
  EXPECT_TRUE(scene_changes(a,
                            "# note\nseed: 1\nloading:\n  target_strain: 0.1\n  speed_m_s: 0.01\n"
                            "output: {snapshot_strains: [0, 0.1]}\n")
                  .empty());
  const auto c = scene_changes(a,
                               "seed: 1\nloading: {speed_m_s: 0.02}\noutput:\n  snapshot_strains: [0, 0.2]\n"
                               "threads: 2\n");
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(describe(c),
            "loading.speed_m_s: 0.01 -> 0.02; loading.target_strain: 0.1 -> (absent); "
            "output.snapshot_strains: [0, 0.1] -> [0, 0.2]; threads: (absent) -> 2");
  EXPECT_THROW(scene_changes(a, "loading: [unclosed"), SceneError);
}

TEST(SceneChanges, OnlyKeysThatDoNotShapeTheStateMayChangeOnResume) {
  for (const char* k : {"output.interval_strain", "output.checkpoint_interval_s", "threads", "loading.target_strain",
                        "preparation.max_time_s", "preparation.settle_kinetic_ratio"})
    EXPECT_TRUE(changeable_on_resume(k)) << k;
  for (const char* k : {"seed", "loading.speed_m_s", "loading.density_scaling", "material.friction_angle_deg",
                        "preparation.friction_angle_deg", "numerics.local_damping", "specimen.void_ratio", "outputs"})
    EXPECT_FALSE(changeable_on_resume(k)) << k;
}
