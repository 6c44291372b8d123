// Interpolated GCRF -> ITRF rotation for the force models (see earth_rotation_cache.hpp).
#include "forces/earth_rotation_cache.hpp"

#include <erfa.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

#include "argus/astro/earth_orientation.hpp"
#include "argus/astro/frames.hpp"

namespace argus::astro::detail {
namespace {

// d(ERA)/d(UT1) (IERS Conventions 2010, eq. 5.15): 2 pi * 1.00273781191135448 per UT1 day.
constexpr double kEraRate_radps = 2.0 * 3.14159265358979323846 * 1.00273781191135448 / 86400.0;
constexpr double kNodeSpacing_s = 43200.0;
constexpr std::int64_t kNodeSpacing_ns = 43'200'000'000'000LL;
constexpr int kCacheSize = 16;  // 8 days of nodes per thread
constexpr int kEopRecheckCalls = 1024;

// R3(a): the frame rotation about z (Vallado 4th ed., eq. 3-15), r' = R3(a) r, from cos a and
// sin a.
Eigen::Matrix3d rotation_z(double c, double s) {
  Eigen::Matrix3d m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}
Eigen::Matrix3d rotation_z(double angle_rad) {
  return rotation_z(std::cos(angle_rad), std::sin(angle_rad));
}

// cos and sin of omega * offset for offsets within half a node spacing, without a libm call
// (which was ~15 % of a LEO right-hand side): the offset is split into a multiple of one
// minute, whose rotation is tabulated once, and a remainder |e| <= omega * 30 s = 2.2e-3 rad,
// whose cos and sin come from their Taylor series to e^6 and e^5 (truncation < e^7/5040 =
// 5e-23). Composing the two rotations as complex products rounds to a few 1e-16 rad.
constexpr std::int64_t kGridStep_ns = 60'000'000'000LL;
constexpr int kGridHalfCount = static_cast<int>(kNodeSpacing_ns / 2 / kGridStep_ns) + 1;
struct RotationGrid {
  std::array<double, 2 * kGridHalfCount + 1> c{};
  std::array<double, 2 * kGridHalfCount + 1> s{};
  RotationGrid() {
    for (int k = -kGridHalfCount; k <= kGridHalfCount; ++k) {
      const double angle = kEraRate_radps * 60.0 * k;
      const int index = k + kGridHalfCount;
      c[static_cast<std::size_t>(index)] = std::cos(angle);
      s[static_cast<std::size_t>(index)] = std::sin(angle);
    }
  }
};

void rotation_of_offset(std::int64_t offset_ns, double& c, double& s) {
  static const RotationGrid grid;
  const std::int64_t k =
      (offset_ns >= 0 ? offset_ns + kGridStep_ns / 2 : offset_ns - kGridStep_ns / 2) / kGridStep_ns;
  const double e = kEraRate_radps * static_cast<double>(offset_ns - k * kGridStep_ns) * 1e-9;
  const double e2 = e * e;
  const double sin_e = e * (1.0 - e2 / 6.0 * (1.0 - e2 / 20.0));
  const double cos_e = 1.0 - e2 / 2.0 * (1.0 - e2 / 12.0 * (1.0 - e2 / 30.0));
  const auto i = static_cast<std::size_t>(k + kGridHalfCount);
  c = grid.c[i] * cos_e - grid.s[i] * sin_e;
  s = grid.s[i] * cos_e + grid.c[i] * sin_e;
}

struct Node {
  std::int64_t index = INT64_MIN;
  const EarthOrientation* table = nullptr;
  Eigen::Matrix3d slow;    // Q'
  Eigen::Matrix3d polar;   // W
  double cos_angle = 1.0;  // of theta at the node
  double sin_angle = 0.0;
};

// Copies of the nodes j0 - 1 .. j0 + 2 around the current epoch.
struct Stencil {
  std::int64_t j0 = INT64_MIN;
  const EarthOrientation* table = nullptr;
  std::array<Eigen::Matrix3d, 4> slow;
  std::array<Eigen::Matrix3d, 2> polar;  // nodes j0 and j0 + 1
  std::array<double, 2> cos_angle{};
  std::array<double, 2> sin_angle{};
};

struct Cache {
  std::array<Node, kCacheSize> nodes;
  std::shared_ptr<const EarthOrientation> table;  // keeps `table` pointers in nodes unique
  int calls_since_check = kEopRecheckCalls;
};

// theta at node `index`, reduced modulo 2 pi the same way everywhere.
double node_angle(std::int64_t index) {
  return std::fmod(kEraRate_radps * static_cast<double>(index) * kNodeSpacing_s,
                   2.0 * 3.14159265358979323846);
}

Node compute_node(std::int64_t index, const std::shared_ptr<const EarthOrientation>& table) {
  const Epoch epoch = Epoch::from_tai_ns(index * kNodeSpacing_ns);
  const EarthOrientationParameters eop = table ? table->at(epoch) : EarthOrientationParameters{};
  const Eigen::Matrix3d full = gcrf_to_itrf_matrix(epoch, eop);
  // Polar motion alone (IERS Conventions 2010, eq. 5.3), as frames.cpp builds it.
  const JulianDate tt = epoch.julian_date(TimeScale::TT);
  double rpom[3][3];
  eraPom00(eop.x_pole_rad, eop.y_pole_rad, eraSp00(tt.jd1, tt.jd2), rpom);
  Node node;
  node.index = index;
  node.table = table.get();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) node.polar(i, j) = rpom[i][j];
  }
  node.slow = rotation_z(-node_angle(index)) * node.polar.transpose() * full;
  node.cos_angle = std::cos(node_angle(index));
  node.sin_angle = std::sin(node_angle(index));
  return node;
}

const Node& node_at(Cache& cache, std::int64_t index) {
  Node& slot =
      cache.nodes[static_cast<std::size_t>(((index % kCacheSize) + kCacheSize) % kCacheSize)];
  if (slot.index != index || slot.table != cache.table.get())
    slot = compute_node(index, cache.table);
  return slot;
}

}  // namespace

Eigen::Matrix3d gcrf_to_itrf_fast(Epoch epoch) {
  thread_local Cache cache;
  // Several terms (gravity, drag) ask for the same stage epoch in a row.
  thread_local std::int64_t last_ns = INT64_MIN;
  thread_local Eigen::Matrix3d last_matrix;
  if (++cache.calls_since_check >= kEopRecheckCalls) {
    cache.calls_since_check = 0;
    const auto table = EarthOrientation::installed();
    if (table != cache.table) last_ns = INT64_MIN;
    cache.table = table;
  }
  if (epoch.tai_ns() == last_ns) return last_matrix;
  // Nearest node j and the offset t - t_j in [-h/2, h/2] (for the rotation angle).
  const std::int64_t ns = epoch.tai_ns();
  std::int64_t j = ns / kNodeSpacing_ns;
  std::int64_t rem = ns % kNodeSpacing_ns;
  if (rem < 0) {
    rem += kNodeSpacing_ns;
    --j;
  }
  if (rem > kNodeSpacing_ns / 2) {
    rem -= kNodeSpacing_ns;
    ++j;
  }
  // Cubic Lagrange interpolation on the four nodes around t: j0 - 1 .. j0 + 2 with j0 the node
  // at or before t and v = (t - t_j0) / h in [0, 1). Measured against the full rotation over 9
  // days at 37.7 s spacing: 5e-10 rad with the three-node quadratic of the first version,
  // 4.6e-11 rad with this (the 13.66-day nutation term dominates both: the cubic's error is
  // (omega h) 3/8 ~ 0.09 times the quadratic's), for 4 more multiply-adds per element.
  const std::int64_t j0 = rem >= 0 ? j : j - 1;
  const double v = static_cast<double>(rem >= 0 ? rem : rem + kNodeSpacing_ns) /
                   static_cast<double>(kNodeSpacing_ns);
  const double vp = v + 1.0;
  const double vm = v - 1.0;
  const double vm2 = v - 2.0;
  const double w0 = -v * vm * vm2 / 6.0;
  const double w1 = vp * vm * vm2 / 2.0;
  const double w2 = -vp * v * vm2 / 2.0;
  const double w3 = vp * v * vm / 6.0;
  // The nodes of the current 12-hour interval, copied once per interval (the lookups of five
  // cache slots per call were ~2 % of a LEO right-hand side).
  thread_local Stencil stencil;
  if (stencil.j0 != j0 || stencil.table != cache.table.get()) {
    for (int k = 0; k < 4; ++k) {
      const Node& node = node_at(cache, j0 - 1 + k);
      stencil.slow[static_cast<std::size_t>(k)] = node.slow;
      if (k == 1 || k == 2) {
        const auto i = static_cast<std::size_t>(k - 1);
        stencil.polar[i] = node.polar;
        stencil.cos_angle[i] = node.cos_angle;
        stencil.sin_angle[i] = node.sin_angle;
      }
    }
    stencil.j0 = j0;
    stencil.table = cache.table.get();
  }
  const Eigen::Matrix3d slow =
      w0 * stencil.slow[0] + w1 * stencil.slow[1] + w2 * stencil.slow[2] + w3 * stencil.slow[3];
  // Polar motion linearly: it moves by < 1e-8 rad per day, and its curvature over 12 hours
  // (Chandler and annual terms, ~1.5e-6 rad at periods >= 1 year) bounds the error of a
  // straight line by ~1.4e-11 rad.
  const Eigen::Matrix3d polar = (1.0 - v) * stencil.polar[0] + v * stencil.polar[1];
  // theta(t) = omega (t_j + u h): the nearest node's rotation composed with that of the offset.
  const std::size_t nearest = j == j0 ? 0 : 1;
  double c_offset = 1.0;
  double s_offset = 0.0;
  rotation_of_offset(rem, c_offset, s_offset);
  const double c = stencil.cos_angle[nearest] * c_offset - stencil.sin_angle[nearest] * s_offset;
  const double s = stencil.sin_angle[nearest] * c_offset + stencil.cos_angle[nearest] * s_offset;
  last_matrix = polar * rotation_z(c, s) * slow;
  last_ns = epoch.tai_ns();
  return last_matrix;
}

}  // namespace argus::astro::detail

namespace argus::astro {

Eigen::Matrix3d gcrf_to_itrf_matrix_interpolated(Epoch epoch) {
  return detail::gcrf_to_itrf_fast(epoch);
}

}  // namespace argus::astro
