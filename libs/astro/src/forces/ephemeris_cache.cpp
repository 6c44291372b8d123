// Interpolated Sun and Moon positions (see ephemeris_cache.hpp).
#include "forces/ephemeris_cache.hpp"

#include <array>
#include <cstdint>

#include "argus/astro/forces/third_body.hpp"

namespace argus::astro::detail {
namespace {

constexpr std::int64_t kSpacing_ns = 3'600'000'000'000LL;
constexpr int kCacheSize = 32;

using Ephemeris = Eigen::Vector3d (*)(Epoch);

struct Node {
  std::int64_t index = INT64_MIN;
  Eigen::Vector3d position;
};

template <Ephemeris kEphemeris>
const EphemerisPoint& interpolated(Epoch epoch) {
  thread_local std::array<Node, kCacheSize> cache;
  auto node = [](std::int64_t index) -> const Eigen::Vector3d& {
    Node& slot = cache[static_cast<std::size_t>(((index % kCacheSize) + kCacheSize) % kCacheSize)];
    if (slot.index != index) {
      slot.index = index;
      slot.position = kEphemeris(Epoch::from_tai_ns(index * kSpacing_ns));
    }
    return slot.position;
  };
  // The drag's bulge and the Sun's own term ask for the same stage epoch in a row.
  thread_local std::int64_t last_ns = INT64_MIN;
  thread_local EphemerisPoint last;
  const std::int64_t ns = epoch.tai_ns();
  if (ns == last_ns) return last;
  std::int64_t j = ns / kSpacing_ns;
  std::int64_t rem = ns % kSpacing_ns;
  if (rem < 0) {
    rem += kSpacing_ns;
    --j;
  }
  if (rem > kSpacing_ns / 2) {
    rem -= kSpacing_ns;
    ++j;
  }
  const double u = static_cast<double>(rem) / static_cast<double>(kSpacing_ns);
  // Quadratic Lagrange interpolation on nodes j-1, j, j+1.
  last.position_m = (0.5 * u * (u - 1.0)) * node(j - 1) + (1.0 - u * u) * node(j) +
                    (0.5 * u * (u + 1.0)) * node(j + 1);
  const double norm = last.position_m.norm();
  last.position_over_cube_m2 = last.position_m / (norm * norm * norm);
  last_ns = ns;
  return last;
}

}  // namespace

const EphemerisPoint& sun_point_fast(Epoch epoch) {
  return interpolated<&sun_position_gcrf>(epoch);
}
const EphemerisPoint& moon_point_fast(Epoch epoch) {
  return interpolated<&moon_position_gcrf>(epoch);
}
Eigen::Vector3d sun_position_fast(Epoch epoch) {
  return sun_point_fast(epoch).position_m;
}
Eigen::Vector3d moon_position_fast(Epoch epoch) {
  return moon_point_fast(epoch).position_m;
}

}  // namespace argus::astro::detail
