// Spherical-harmonic gravity: the coefficient table, EGM96, and Cunningham's recursion.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "argus/astro/forces/gravity.hpp"
#include "forces/earth_rotation_cache.hpp"

namespace argus::astro {

GravityField::GravityField(double mu_m3s2, double radius_m, int max_degree)
    : mu_m3s2_(mu_m3s2), radius_m_(radius_m), max_degree_(max_degree) {
  if (max_degree < 0) throw std::invalid_argument("GravityField: negative degree");
  const std::size_t count = index(max_degree, max_degree) + 1;
  c_.assign(count, 0.0);
  s_.assign(count, 0.0);
  c_[0] = 1.0;
}

void GravityField::set(int n, int m, double c_nm, double s_nm) {
  if (n < 0 || n > max_degree_ || m < 0 || m > n) {
    throw std::invalid_argument("GravityField::set: (" + std::to_string(n) + ", " +
                                std::to_string(m) + ") outside the field");
  }
  c_[index(n, m)] = c_nm;
  s_[index(n, m)] = s_nm;
}

const GravityField& GravityField::egm96() {
  struct Row {
    int n;
    int m;
    double c;
    double s;
  };
  static const Row kRows[] = {
#include "../../data/egm96_degree20.inc"
  };
  static const GravityField field = [] {
    GravityField f(3.986004415e14, 6378136.3, 20);
    for (const Row& row : kRows) f.set(row.n, row.m, row.c, row.s);
    return f;
  }();
  return field;
}

GravityField GravityField::from_text(std::string_view text, double mu_m3s2, double radius_m,
                                     int max_degree) {
  GravityField field(mu_m3s2, radius_m, max_degree);
  std::size_t line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string line(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_number;
    for (char& ch : line) {
      if (ch == 'D' || ch == 'd') ch = 'e';  // FORTRAN exponents
    }
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line.compare(first, 3, "gfc") == 0) line.erase(0, first + 3);
    std::istringstream in(line);
    int n = -1;
    int m = -1;
    double c_nm = 0.0;
    double s_nm = 0.0;
    if (!(in >> n >> m >> c_nm >> s_nm) || n < 0 || m < 0 || m > n) {
      throw std::invalid_argument("gravity field text, line " + std::to_string(line_number) +
                                  ": expected 'n m C S', got '" + line + "'");
    }
    if (n <= max_degree) field.set(n, m, c_nm, s_nm);
    if (end == text.size()) break;
  }
  return field;
}

namespace {

// Working arrays of Cunningham's recursion, on the stack.
constexpr int kMaxRecursionDegree = kMaxSphericalHarmonicDegree + 1;
constexpr std::size_t kTriangle =
    static_cast<std::size_t>((kMaxRecursionDegree + 1) * (kMaxRecursionDegree + 2) / 2);

inline std::size_t tri(int n, int m) {
  return static_cast<std::size_t>(n) * static_cast<std::size_t>(n + 1) / 2 +
         static_cast<std::size_t>(m);
}

// The un-normalised coefficients C_nm = N_nm Cbar_nm with
// N_nm = sqrt((2 - delta_m0) (2n + 1) (n - m)! / (n + m)!) (Montenbruck & Gill, eq. 3.24).
struct UnnormalisedField {
  double mu;
  double radius;
  int degree;
  int order;
  std::vector<double> c;
  std::vector<double> s;
  // Eq. 3.33 regrouped: for m > 0
  //   x: a1 V(n+1,m+1) + a2 W(n+1,m+1) + b1 V(n+1,m-1) + b2 W(n+1,m-1)
  //   y: a1 W(n+1,m+1) - a2 V(n+1,m+1) - b1 W(n+1,m-1) + b2 V(n+1,m-1)
  //   z: z1 V(n+1,m) + z2 W(n+1,m)
  // with a = -C/2, -S/2; b = (n-m+1)(n-m+2) C/2, (n-m+1)(n-m+2) S/2; z = -(n-m+1) C, S;
  // for m = 0 the x and y terms are -C V(n+1,1), -C W(n+1,1): a1 = -C and the rest zero.
  struct Weights {
    double a1 = 0.0, a2 = 0.0, b1 = 0.0, b2 = 0.0, z1 = 0.0, z2 = 0.0;
  };
  std::vector<Weights> weights;

  UnnormalisedField(const GravityField& field, int degree_in, int order_in)
      : mu(field.mu_m3s2()), radius(field.radius_m()), degree(degree_in), order(order_in) {
    c.assign(tri(degree, degree) + 1, 0.0);
    s.assign(tri(degree, degree) + 1, 0.0);
    weights.assign(tri(degree, degree) + 1, Weights{});
    for (int n = 2; n <= degree; ++n) {
      for (int m = 0; m <= std::min(n, order); ++m) {
        double ratio = 1.0;  // (n - m)! / (n + m)!
        for (int k = n - m + 1; k <= n + m; ++k) ratio /= static_cast<double>(k);
        const double norm = std::sqrt((m == 0 ? 1.0 : 2.0) * (2.0 * n + 1.0) * ratio);
        const double c_nm = norm * field.c(n, m);
        const double s_nm = norm * field.s(n, m);
        c[tri(n, m)] = c_nm;
        s[tri(n, m)] = s_nm;
        Weights& k = weights[tri(n, m)];
        const double z = -(n - m + 1.0);
        k.z1 = z * c_nm;
        k.z2 = z * s_nm;
        if (m == 0) {
          k.a1 = -c_nm;
        } else {
          const double f = 0.5 * (n - m + 1.0) * (n - m + 2.0);
          k.a1 = -0.5 * c_nm;
          k.a2 = -0.5 * s_nm;
          k.b1 = f * c_nm;
          k.b2 = f * s_nm;
        }
      }
    }
  }
};

// The factors of the column recursion, (2n - 1)/(n - m) and (n + m - 1)/(n - m), tabulated once:
// divisions would otherwise dominate the recursion's cost.
struct RecursionFactors {
  std::array<double, kTriangle> a{};
  std::array<double, kTriangle> b{};
  RecursionFactors() {
    for (int m = 0; m <= kMaxRecursionDegree; ++m) {
      for (int n = m + 2; n <= kMaxRecursionDegree; ++n) {
        a[tri(n, m)] = (2.0 * n - 1.0) / (n - m);
        b[tri(n, m)] = (n + m - 1.0) / (n - m);
      }
    }
  }
};
const RecursionFactors& recursion_factors() {
  static const RecursionFactors factors;
  return factors;
}

// V_nm and W_nm for n <= max_n, m <= min(n, max_m) (Montenbruck & Gill, eqs. 3.29-3.31),
// computed row by row: within a row the entries are independent, so the loop over m pipelines
// (and vectorises) instead of waiting on one long chain per column.
void cunningham(const Eigen::Vector3d& r, double radius, int max_n, int max_m,
                std::array<double, kTriangle>& v, std::array<double, kTriangle>& w) {
  const RecursionFactors& factors = recursion_factors();
  const double r2 = r.squaredNorm();
  const double inv_r2 = 1.0 / r2;
  const double fx = r.x() * radius * inv_r2;
  const double fy = r.y() * radius * inv_r2;
  const double fz = r.z() * radius * inv_r2;
  const double rho = radius * radius * inv_r2;
  v[0] = radius / std::sqrt(r2);
  w[0] = 0.0;
  for (int n = 1; n <= max_n; ++n) {
    const std::size_t row = tri(n, 0);
    const std::size_t row1 = tri(n - 1, 0);
    // Zonal and tesseral entries from the two rows above (eq. 3.30).
    const int top = std::min(n - 2, max_m);
    if (n >= 2) {
      const std::size_t row2 = tri(n - 2, 0);
      for (int m = 0; m <= top; ++m) {
        const std::size_t k = static_cast<std::size_t>(m);
        const double a = factors.a[row + k] * fz;
        const double b = factors.b[row + k] * rho;
        v[row + k] = a * v[row1 + k] - b * v[row2 + k];
        w[row + k] = a * w[row1 + k] - b * w[row2 + k];
      }
    }
    // V(n, n-1) = (2n - 1) z R/r^2 V(n-1, n-1) (eq. 3.30 with V(n-2, n-1) = 0).
    if (n - 1 <= max_m) {
      const std::size_t diag1 = row1 + static_cast<std::size_t>(n - 1);
      const double k = (2.0 * n - 1.0) * fz;
      v[row + static_cast<std::size_t>(n - 1)] = k * v[diag1];
      w[row + static_cast<std::size_t>(n - 1)] = k * w[diag1];
    }
    // Sectoral V(n, n) (eq. 3.29).
    if (n <= max_m) {
      const std::size_t diag1 = row1 + static_cast<std::size_t>(n - 1);
      const double k = 2.0 * n - 1.0;
      v[row + static_cast<std::size_t>(n)] = k * (fx * v[diag1] - fy * w[diag1]);
      w[row + static_cast<std::size_t>(n)] = k * (fx * w[diag1] + fy * v[diag1]);
    }
  }
}

Eigen::Vector3d acceleration_unnormalised(const UnnormalisedField& f, const Eigen::Vector3d& r) {
  std::array<double, kTriangle> v;
  std::array<double, kTriangle> w;
  cunningham(r, f.radius, f.degree + 1, std::min(f.order + 1, f.degree + 1), v, w);
  // Montenbruck & Gill, eq. 3.33, with the coefficient products precomputed (see
  // UnnormalisedField::weights); summed from the highest degree down so that the small terms
  // are added first.
  double ax = 0.0;
  double ay = 0.0;
  double az = 0.0;
  for (int n = f.degree; n >= 2; --n) {
    const int top_m = std::min(n, f.order);
    const std::size_t row = tri(n + 1, 0);
    double rx = 0.0;
    double ry = 0.0;
    double rz = 0.0;
    for (int m = top_m; m >= 0; --m) {
      const UnnormalisedField::Weights& k = f.weights[tri(n, m)];
      const std::size_t up = row + static_cast<std::size_t>(m + 1);
      const std::size_t same = row + static_cast<std::size_t>(m);
      const std::size_t down = m > 0 ? same - 1 : up;  // unused at m = 0 (weights are zero)
      rx += k.a1 * v[up] + k.a2 * w[up] + k.b1 * v[down] + k.b2 * w[down];
      ry += k.a1 * w[up] - k.a2 * v[up] - k.b1 * w[down] + k.b2 * v[down];
      rz += k.z1 * v[same] + k.z2 * w[same];
    }
    ax += rx;
    ay += ry;
    az += rz;
  }
  return (f.mu / (f.radius * f.radius)) * Eigen::Vector3d(ax, ay, az);
}

void check_degree_order(const GravityField& field, int degree, int order) {
  if (degree < 2 || degree > field.max_degree() || degree > kMaxSphericalHarmonicDegree ||
      order < 0 || order > degree) {
    throw std::invalid_argument(
        "spherical-harmonic gravity: degree " + std::to_string(degree) + " order " +
        std::to_string(order) + " outside 2.." +
        std::to_string(std::min(field.max_degree(), kMaxSphericalHarmonicDegree)));
  }
}

class SphericalHarmonicGravity final : public ForceModel {
 public:
  SphericalHarmonicGravity(const GravityField& field, int degree, int order)
      : field_(field, degree, order),
        name_("gravity-" + std::to_string(degree) + "x" + std::to_string(order)) {}

  std::string_view name() const override { return name_; }

  Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d&) const override {
    const Eigen::Matrix3d gcrf_to_itrf = detail::gcrf_to_itrf_fast(t);
    return gcrf_to_itrf.transpose() * acceleration_unnormalised(field_, gcrf_to_itrf * position_m);
  }

  // Central differences in position only (gravity does not depend on velocity), with the
  // rotation computed once: 6 evaluations of the recursion.
  void partials(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d&,
                Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) const override {
    const Eigen::Matrix3d m = detail::gcrf_to_itrf_fast(t);
    const Eigen::Vector3d r_itrf = m * position_m;
    const double h = std::cbrt(std::numeric_limits<double>::epsilon()) * r_itrf.norm();
    Eigen::Matrix3d jacobian_itrf;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d plus = r_itrf;
      Eigen::Vector3d minus = r_itrf;
      plus[j] += h;
      minus[j] -= h;
      jacobian_itrf.col(j) =
          (acceleration_unnormalised(field_, plus) - acceleration_unnormalised(field_, minus)) /
          (plus[j] - minus[j]);
    }
    da_dr = m.transpose() * jacobian_itrf * m;
    da_dv.setZero();
  }

 private:
  UnnormalisedField field_;
  std::string name_;
};

}  // namespace

Eigen::Vector3d spherical_harmonic_acceleration(const GravityField& field, int degree, int order,
                                                const Eigen::Vector3d& r_itrf_m) {
  check_degree_order(field, degree, order);
  return acceleration_unnormalised(UnnormalisedField(field, degree, order), r_itrf_m);
}

double spherical_harmonic_potential(const GravityField& field, int degree, int order,
                                    const Eigen::Vector3d& r_itrf_m) {
  check_degree_order(field, degree, order);
  const UnnormalisedField f(field, degree, order);
  std::array<double, kTriangle> v;
  std::array<double, kTriangle> w;
  cunningham(r_itrf_m, f.radius, degree, order, v, w);
  // U = GM/R sum C_nm V_nm + S_nm W_nm (Montenbruck & Gill, eq. 3.28).
  double sum = 0.0;
  for (int n = degree; n >= 2; --n) {
    for (int m = std::min(n, order); m >= 0; --m) {
      sum += f.c[tri(n, m)] * v[tri(n, m)] + f.s[tri(n, m)] * w[tri(n, m)];
    }
  }
  return f.mu / f.radius * sum;
}

std::shared_ptr<const ForceModel> make_spherical_harmonic_gravity(int degree, int order,
                                                                  const GravityField& field) {
  check_degree_order(field, degree, order);
  return std::make_shared<const SphericalHarmonicGravity>(field, degree, order);
}

}  // namespace argus::astro
