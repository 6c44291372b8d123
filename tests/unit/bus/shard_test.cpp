#include "argus/bus/shard.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <string>

namespace argus::bus {
namespace {

TEST(BusShard, Fnv1aMatchesThePublishedTestVectors) {
  // FNV-1a 64-bit test vectors of Fowler, Noll and Vo's reference (isthe.com/chongo/tech/comp/
  // fnv, "FNV test vectors"): the empty string is the offset basis.
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ULL);
}

TEST(BusShard, CatalogNumbersSpreadEvenlyOverTheShards) {
  // 10 000 consecutive catalog numbers over 4 shards: within 5 % of 2 500 each.
  std::array<int, 4> per_shard{};
  for (int number = 10000; number < 20000; ++number) {
    ++per_shard[shard_of(std::to_string(number), 4)];
  }
  for (const int n : per_shard) {
    EXPECT_NEAR(n, 2500, 125);
  }
  EXPECT_EQ(shard_of("25544", 1), 0u);
}

TEST(BusShard, ValidateRefusesAnIndexOutsideTheCount) {
  EXPECT_NO_THROW(validate({0, 1}));
  EXPECT_NO_THROW(validate({2, 3}));
  EXPECT_THROW(validate({0, 0}), std::invalid_argument);
  EXPECT_THROW(validate({3, 3}), std::invalid_argument);
}

}  // namespace
}  // namespace argus::bus
