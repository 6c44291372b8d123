#pragma once
// Gragg-Bulirsch-Stoer extrapolation for autonomous systems y' = f(y) of fixed size: the
// modified midpoint rule with the step numbers 2, 4, 6, ... extrapolated to h -> 0 in powers of
// h^2 (Hairer, Norsett & Wanner, Solving ODEs I, 2nd ed., sec. II.9, eqs. 9.13-9.15 and the
// step-size control of 9.21-9.22). Written for libs/entry because libs/astro's DOP853 is
// private to it; a fixed table of kColumns columns gives order 2 kColumns.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace argus::entry::detail {

template <std::size_t N>
using Vec = std::array<double, N>;

template <std::size_t N, int kColumns = 8>
class GbsStepper {
 public:
  GbsStepper(double relative_tolerance, double absolute_tolerance)
      : rtol_(relative_tolerance), atol_(absolute_tolerance) {}

  // One extrapolated step of size h from y0 (f0 = f(y0)); y1 receives the result. Returns the
  // scaled error estimate (<= 1: within tolerance), from the last two diagonal entries.
  template <class F>
  double step(const F& f, const Vec<N>& y0, const Vec<N>& f0, double h, Vec<N>& y1) const {
    // table[j][k] = T_{j,k}: row j from 2 (j + 1) midpoint steps, k extrapolations (eq. 9.13).
    std::array<std::array<Vec<N>, kColumns>, kColumns> table;
    for (int j = 0; j < kColumns; ++j) {
      table[j][0] = midpoint(f, y0, f0, h, 2 * (j + 1));
      for (int k = 1; k <= j; ++k) {
        const double ratio = static_cast<double>(j + 1) / static_cast<double>(j - k + 1);
        const double denominator = ratio * ratio - 1.0;
        for (std::size_t i = 0; i < N; ++i) {
          table[j][k][i] =
              table[j][k - 1][i] + (table[j][k - 1][i] - table[j - 1][k - 1][i]) / denominator;
        }
      }
    }
    constexpr int last = kColumns - 1;
    y1 = table[last][last];
    double err = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double scale = atol_ + rtol_ * std::max(std::abs(y0[i]), std::abs(y1[i]));
      err = std::max(err, std::abs(y1[i] - table[last][last - 1][i]) / scale);
    }
    return err;
  }

  // Next step size after a step with scaled error `err` (HNW II.9, eq. 9.21 with the safety
  // factors of ODEX).
  static double next_step(double h, double err) {
    constexpr double kExponent = 1.0 / (2.0 * kColumns - 1.0);
    const double factor = err > 0.0 ? 0.94 * std::pow(0.65 / err, kExponent) : 4.0;
    return h * std::clamp(factor, 0.1, 4.0);
  }

 private:
  template <class F>
  static Vec<N> midpoint(const F& f, const Vec<N>& y0, const Vec<N>& f0, double h, int n) {
    const double hs = h / n;
    Vec<N> z_previous = y0;
    Vec<N> z{};
    for (std::size_t i = 0; i < N; ++i) z[i] = y0[i] + hs * f0[i];
    for (int m = 1; m < n; ++m) {
      const Vec<N> fz = f(z);
      for (std::size_t i = 0; i < N; ++i) {
        const double next = z_previous[i] + 2.0 * hs * fz[i];
        z_previous[i] = z[i];
        z[i] = next;
      }
    }
    return z;
  }

  double rtol_;
  double atol_;
};

}  // namespace argus::entry::detail
