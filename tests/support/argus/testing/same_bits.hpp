#pragma once
// Bit-exact comparison of doubles for round-trip tests: EXPECT_TRUE(same_bits(a, b)) says which
// values differ, to 17 digits, when they do not have identical bit patterns.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <bit>
#include <cstdint>
#include <optional>
#include <sstream>

namespace argus::testing {

inline ::testing::AssertionResult same_bits(double a, double b) {
  if (std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b)) {
    return ::testing::AssertionSuccess();
  }
  std::ostringstream out;
  out.precision(17);
  out << a << " != " << b;
  return ::testing::AssertionFailure() << out.str();
}

inline ::testing::AssertionResult same_bits(const std::optional<double>& a,
                                            const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) {
    return ::testing::AssertionFailure() << "presence differs";
  }
  return a ? same_bits(*a, *b) : ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  for (int i = 0; i < 3; ++i) {
    if (auto r = same_bits(a[i], b[i]); !r) {
      return r << " at " << i;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace argus::testing
