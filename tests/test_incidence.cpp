#include <gtest/gtest.h>

#include "core/incidence.hpp"

namespace demdfn {

TEST(Incidence, EntriesSortedPerParticleAndTwoSided) {
  Incidence inc;
  const std::vector<std::int32_t> i{0, 1, 0}, j{1, 2, -1};
  inc.build(3, i, j);
  ASSERT_EQ(inc.offsets, (std::vector<std::uint32_t>{0, 2, 4, 5}));
  EXPECT_EQ(inc.entries, (std::vector<std::uint32_t>{0, 4, 1, 2, 3}));
}

}  // namespace demdfn
