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

Eigen::Matrix3d rotation_z(double angle_rad) {
  // R3(a): the frame rotation about z (Vallado 4th ed., eq. 3-15), r' = R3(a) r.
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

struct Node {
  std::int64_t index = INT64_MIN;
  const EarthOrientation* table = nullptr;
  Eigen::Matrix3d slow;   // Q'
  Eigen::Matrix3d polar;  // W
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
  // Nearest node j and the offset u = (t - t_j) / h in [-1/2, 1/2].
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
  const double u = static_cast<double>(rem) / static_cast<double>(kNodeSpacing_ns);
  // Quadratic Lagrange weights on the nodes j-1, j, j+1.
  const double w_minus = 0.5 * u * (u - 1.0);
  const double w_zero = 1.0 - u * u;
  const double w_plus = 0.5 * u * (u + 1.0);
  const Node& n_minus = node_at(cache, j - 1);
  const Node& n_zero = node_at(cache, j);
  const Node& n_plus = node_at(cache, j + 1);
  const Eigen::Matrix3d slow = w_minus * n_minus.slow + w_zero * n_zero.slow + w_plus * n_plus.slow;
  const Eigen::Matrix3d polar =
      w_minus * n_minus.polar + w_zero * n_zero.polar + w_plus * n_plus.polar;
  // theta(t) = omega (t_j + u h).
  const double theta = node_angle(j) + kEraRate_radps * static_cast<double>(rem) * 1e-9;
  last_matrix = polar * rotation_z(theta) * slow;
  last_ns = epoch.tai_ns();
  return last_matrix;
}

}  // namespace argus::astro::detail
