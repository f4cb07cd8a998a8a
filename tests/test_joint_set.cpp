// The joint set keeps each pair's plane at its key's index however pairs are added: checked
// against a map from key to plane over random batches (repeats, unsorted, overlapping).
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "contact/joint_set.hpp"
#include "core/error.hpp"

namespace demdfn {
namespace {

TEST(JointSet, PlanesFollowTheirKeysThroughRandomAdds) {
  std::mt19937_64 rng(20261217);
  std::uniform_int_distribution<std::uint64_t> key(0, 400);
  JointSet set;
  std::map<std::uint64_t, JointPlane> oracle;  // recorded planes only
  std::size_t expected_size = 0;
  std::map<std::uint64_t, bool> present;
  for (int round = 0; round < 200; ++round) {
    std::vector<std::uint64_t> batch(1 + rng() % 12);
    for (auto& k : batch) k = key(rng);
    std::size_t fresh = 0;
    for (std::uint64_t k : batch)
      if (!present[k]) {
        present[k] = true;
        ++fresh;
      }
    expected_size += fresh;
    EXPECT_EQ(set.add(batch), fresh);
    ASSERT_EQ(set.size(), expected_size);
    ASSERT_EQ(set.planes().size(), set.size());
    // Record a plane for one pair of the batch, unless it has one (the first plane stays).
    const std::uint64_t k = batch[rng() % batch.size()];
    const JointPlane plane{1.0, static_cast<double>(round), 0.5};
    set.record_plane(*set.find(k), plane);
    oracle.emplace(k, plane);
    for (std::size_t i = 0; i < set.size(); ++i) {
      if (i > 0) {
        ASSERT_LT(set.keys()[i - 1], set.keys()[i]);
      }
      const auto it = oracle.find(set.keys()[i]);
      if (it == oracle.end()) {
        EXPECT_FALSE(set.plane(i).recorded());
      } else {
        EXPECT_EQ(set.plane(i).ny, it->second.ny);
      }
    }
  }
  EXPECT_FALSE(set.contains(401));
  EXPECT_FALSE(set.find(401).has_value());
}

TEST(JointSet, AssignRefusesUnsortedKeysAndMisalignedPlanes) {
  JointSet set;
  EXPECT_THROW(set.assign({3, 1}), Error);
  EXPECT_THROW(set.assign({1, 1}), Error);
  EXPECT_THROW(set.assign({1, 3}, {JointPlane{}}), Error);
  set.assign({1, 3});
  EXPECT_EQ(set.planes().size(), 2u);
  EXPECT_FALSE(set.plane(1).recorded());
  set.clear();
  EXPECT_TRUE(set.empty());
  EXPECT_TRUE(set.planes().empty());
}

}  // namespace
}  // namespace demdfn
