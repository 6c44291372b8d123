// Spherical-harmonic gravity: the coefficient table, EGM96, and Cunningham's recursion.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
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

// Working arrays of Cunningham's recursion, on the stack: the Jacobian needs V, W two degrees
// above the field's.
constexpr int kMaxRecursionDegree = kMaxSphericalHarmonicDegree + 2;
constexpr std::size_t kTriangle =
    static_cast<std::size_t>((kMaxRecursionDegree + 1) * (kMaxRecursionDegree + 2) / 2);

inline std::size_t tri(int n, int m) {
  return static_cast<std::size_t>(n) * static_cast<std::size_t>(n + 1) / 2 +
         static_cast<std::size_t>(m);
}

// (V_nm, W_nm) side by side: the column recursion treats both alike, so each step is one
// two-lane operation (SSE2 / NEON through Eigen's packets).
using VwPair = Eigen::Array2d;
using VwTable = std::array<VwPair, kTriangle>;

// The field as linear forms in Cunningham's V_pk, W_pk, precomputed once per force term.
//
// With the un-normalised coefficients C_nm = N_nm Cbar_nm,
// N_nm = sqrt((2 - delta_m0) (2n + 1) (n - m)! / (n + m)!) (Montenbruck & Gill, eq. 3.24), the
// acceleration of eq. 3.33 is, for each (n, m), a combination of V, W at degree p = n + 1 and
// orders m - 1, m, m + 1. Regrouped by (p, k) it is
//   a = GM/R^2 sum_{p,k} (x . (V, W)_pk, y . (V, W)_pk, z . (V, W)_pk),
// six products per (p, k) instead of ten per (n, m), and the same forms give the Jacobian:
// da_i/dr_j = GM/R^2 sum (form_i . d(V, W)_pk/dr_j), with the derivatives of V, W from degree
// p + 1 (Cunningham 1970; the relations M&G eq. 3.33 is built from, see jacobian_unnormalised).
struct LinearForms {
  VwPair x = VwPair::Zero();  // the weights of (V_pk, W_pk) in the x component
  VwPair y = VwPair::Zero();
  VwPair z = VwPair::Zero();
};

struct UnnormalisedField {
  double mu;
  double radius;
  int degree;
  int order;
  std::vector<double> c;
  std::vector<double> s;
  std::vector<LinearForms> forms;  // at tri(p, k), p = 3 .. degree + 1, k = 0 .. order + 1

  UnnormalisedField(const GravityField& field, int degree_in, int order_in)
      : mu(field.mu_m3s2()), radius(field.radius_m()), degree(degree_in), order(order_in) {
    c.assign(tri(degree, degree) + 1, 0.0);
    s.assign(tri(degree, degree) + 1, 0.0);
    forms.assign(tri(degree + 1, degree + 1) + 1, LinearForms{});
    for (int n = 2; n <= degree; ++n) {
      for (int m = 0; m <= std::min(n, order); ++m) {
        double ratio = 1.0;  // (n - m)! / (n + m)!
        for (int k = n - m + 1; k <= n + m; ++k) ratio /= static_cast<double>(k);
        const double norm = std::sqrt((m == 0 ? 1.0 : 2.0) * (2.0 * n + 1.0) * ratio);
        const double c_nm = norm * field.c(n, m);
        const double s_nm = norm * field.s(n, m);
        c[tri(n, m)] = c_nm;
        s[tri(n, m)] = s_nm;
        // Eq. 3.33: z'' = (n-m+1) (-C V(n+1,m) - S W(n+1,m)); for m = 0,
        // x'' = -C V(n+1,1), y'' = -C W(n+1,1); for m > 0, with f = (n-m+1)(n-m+2),
        // x'' = 1/2 (-C V(n+1,m+1) - S W(n+1,m+1) + f (C V(n+1,m-1) + S W(n+1,m-1))),
        // y'' = 1/2 (-C W(n+1,m+1) + S V(n+1,m+1) + f (-C W(n+1,m-1) + S V(n+1,m-1))).
        LinearForms& same = forms[tri(n + 1, m)];
        same.z -= (n - m + 1.0) * VwPair(c_nm, s_nm);
        LinearForms& up = forms[tri(n + 1, m + 1)];
        if (m == 0) {
          up.x -= VwPair(c_nm, 0.0);
          up.y -= VwPair(0.0, c_nm);
        } else {
          up.x -= 0.5 * VwPair(c_nm, s_nm);
          up.y += 0.5 * VwPair(s_nm, -c_nm);
          const double f = 0.5 * (n - m + 1.0) * (n - m + 2.0);
          LinearForms& down = forms[tri(n + 1, m - 1)];
          down.x += f * VwPair(c_nm, s_nm);
          down.y += f * VwPair(s_nm, -c_nm);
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

// (V_nm, W_nm) for n <= max_n, m <= min(n, max_m) (Montenbruck & Gill, eqs. 3.29-3.31),
// computed row by row: within a row the entries are independent, so the loop over m pipelines
// instead of waiting on one long chain per column. on_row(n) is called as soon as row n is
// complete, so that the caller sums it while it is still in registers and L1.
template <typename OnRow>
void cunningham(const Eigen::Vector3d& r, double radius, int max_n, int max_m, VwTable& vw,
                OnRow&& on_row) {
  const RecursionFactors& factors = recursion_factors();
  const double r2 = r.squaredNorm();
  const double inv_r2 = 1.0 / r2;
  const double fx = r.x() * radius * inv_r2;
  const double fy = r.y() * radius * inv_r2;
  const double fz = r.z() * radius * inv_r2;
  const double rho = radius * radius * inv_r2;
  vw[0] = VwPair(radius / std::sqrt(r2), 0.0);
  for (int n = 1; n <= max_n; ++n) {
    const std::size_t row = tri(n, 0);
    const std::size_t row1 = tri(n - 1, 0);
    // Zonal and tesseral entries from the two rows above (eq. 3.30).
    const int top = std::min(n - 2, max_m);
    if (n >= 2) {
      const std::size_t row2 = tri(n - 2, 0);
      for (int m = 0; m <= top; ++m) {
        const std::size_t k = static_cast<std::size_t>(m);
        vw[row + k] =
            (factors.a[row + k] * fz) * vw[row1 + k] - (factors.b[row + k] * rho) * vw[row2 + k];
      }
    }
    // V(n, n-1) = (2n - 1) z R/r^2 V(n-1, n-1) (eq. 3.30 with V(n-2, n-1) = 0).
    const std::size_t diag1 = row1 + static_cast<std::size_t>(n - 1);
    if (n - 1 <= max_m)
      vw[row + static_cast<std::size_t>(n - 1)] = ((2.0 * n - 1.0) * fz) * vw[diag1];
    // Sectoral V(n, n) (eq. 3.29): (V + iW)_nn = (2n - 1) (x + iy) R/r^2 (V + iW)_n-1,n-1.
    if (n <= max_m) {
      const double k = 2.0 * n - 1.0;
      const double v1 = vw[diag1][0];
      const double w1 = vw[diag1][1];
      vw[row + static_cast<std::size_t>(n)] =
          VwPair(k * (fx * v1 - fy * w1), k * (fx * w1 + fy * v1));
    }
    on_row(n);
  }
}

Eigen::Vector3d acceleration_unnormalised(const UnnormalisedField& f, const Eigen::Vector3d& r) {
  VwTable vw;
  const int top_p = f.degree + 1;
  const int top_k = std::min(f.order + 1, top_p);
  VwPair ax = VwPair::Zero();
  VwPair ay = VwPair::Zero();
  VwPair az = VwPair::Zero();
  cunningham(r, f.radius, top_p, top_k, vw, [&](int p) {
    if (p < 3) return;
    const std::size_t row = tri(p, 0);
    const int last = std::min(p, top_k);
    for (int k = 0; k <= last; ++k) {
      const std::size_t i = row + static_cast<std::size_t>(k);
      const LinearForms& l = f.forms[i];
      ax += l.x * vw[i];
      ay += l.y * vw[i];
      az += l.z * vw[i];
    }
  });
  return (f.mu / (f.radius * f.radius)) * Eigen::Vector3d(ax.sum(), ay.sum(), az.sum());
}

// R grad V_pk and R grad W_pk from degree p + 1 (Cunningham 1970; Montenbruck & Gill, eq. 3.33
// is these relations applied to U = GM/R sum C V + S W): for k > 0, with f = (p-k+1)(p-k+2),
//   R dV/dx = 1/2 (-V(p+1,k+1) + f V(p+1,k-1)),  R dW/dx = 1/2 (-W(p+1,k+1) + f W(p+1,k-1)),
//   R dV/dy = 1/2 (-W(p+1,k+1) - f W(p+1,k-1)),  R dW/dy = 1/2 ( V(p+1,k+1) + f V(p+1,k-1)),
//   R dV/dz = -(p-k+1) V(p+1,k),                 R dW/dz = -(p-k+1) W(p+1,k);
// for k = 0: R grad V_p0 = (-V(p+1,1), -W(p+1,1), -(p+1) V(p+1,0)), and W_p0 = 0.
// The Jacobian is the Hessian of U, symmetric: only its upper triangle is summed.
Eigen::Matrix3d jacobian_unnormalised(const UnnormalisedField& f, const Eigen::Vector3d& r) {
  VwTable vw;
  const int top_p = f.degree + 1;
  const int top_k = std::min(f.order + 1, top_p);
  // Sums of form_i . d(V, W)/dr_c in units of 1/R, for (i, c) = xx, xy, xz, yy, yz, zz;
  // degree p is summed as soon as row p + 1 is complete.
  VwPair xx = VwPair::Zero(), xy = VwPair::Zero(), xz = VwPair::Zero();
  VwPair yy = VwPair::Zero(), yz = VwPair::Zero(), zz = VwPair::Zero();
  cunningham(r, f.radius, top_p + 1, top_k + 1, vw, [&](int n) {
    const int p = n - 1;
    if (p < 3) return;
    const std::size_t row = tri(p, 0);
    const std::size_t next = tri(p + 1, 0);
    VwPair rxx = VwPair::Zero(), rxy = VwPair::Zero(), rxz = VwPair::Zero();
    VwPair ryy = VwPair::Zero(), ryz = VwPair::Zero(), rzz = VwPair::Zero();
    for (int k = std::min(p, top_k); k >= 1; --k) {
      const LinearForms& l = f.forms[row + static_cast<std::size_t>(k)];
      const std::size_t same = next + static_cast<std::size_t>(k);
      const double half_f = 0.5 * (p - k + 1.0) * (p - k + 2.0);
      const VwPair up = vw[same + 1];
      const VwPair down = vw[same - 1];
      const VwPair a = half_f * down;
      const VwPair b = 0.5 * up;
      const VwPair dx = a - b;
      const VwPair dy = (a + b).reverse() * VwPair(-1.0, 1.0);  // (-(W), V) of a + b
      const VwPair dz = -(p - k + 1.0) * vw[same];
      rxx += l.x * dx;
      rxy += l.x * dy;
      rxz += l.x * dz;
      ryy += l.y * dy;
      ryz += l.y * dz;
      rzz += l.z * dz;
    }
    // k = 0: W_p0 = 0, so only the V weights (lane 0) enter.
    const LinearForms& l0 = f.forms[row];
    const double dx0 = -vw[next + 1][0];
    const double dy0 = -vw[next + 1][1];
    const double dz0 = -(p + 1.0) * vw[next][0];
    rxx[0] += l0.x[0] * dx0;
    rxy[0] += l0.x[0] * dy0;
    rxz[0] += l0.x[0] * dz0;
    ryy[0] += l0.y[0] * dy0;
    ryz[0] += l0.y[0] * dz0;
    rzz[0] += l0.z[0] * dz0;
    xx += rxx;
    xy += rxy;
    xz += rxz;
    yy += ryy;
    yz += ryz;
    zz += rzz;
  });
  const double scale = f.mu / (f.radius * f.radius * f.radius);
  Eigen::Matrix3d out;
  out(0, 0) = scale * xx.sum();
  out(0, 1) = out(1, 0) = scale * xy.sum();
  out(0, 2) = out(2, 0) = scale * xz.sum();
  out(1, 1) = scale * yy.sum();
  out(1, 2) = out(2, 1) = scale * yz.sum();
  out(2, 2) = scale * zz.sum();
  return out;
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

  // The analytic Jacobian of the recursion in ITRF (see jacobian_unnormalised), rotated back:
  // da/dr_gcrf = M^T (da/dr_itrf) M. Gravity does not depend on velocity.
  void partials(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d&,
                Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) const override {
    const Eigen::Matrix3d m = detail::gcrf_to_itrf_fast(t);
    da_dr = m.transpose() * jacobian_unnormalised(field_, m * position_m) * m;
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

Eigen::Matrix3d spherical_harmonic_acceleration_jacobian(const GravityField& field, int degree,
                                                         int order,
                                                         const Eigen::Vector3d& r_itrf_m) {
  check_degree_order(field, degree, order);
  return jacobian_unnormalised(UnnormalisedField(field, degree, order), r_itrf_m);
}

double spherical_harmonic_potential(const GravityField& field, int degree, int order,
                                    const Eigen::Vector3d& r_itrf_m) {
  check_degree_order(field, degree, order);
  const UnnormalisedField f(field, degree, order);
  VwTable vw;
  cunningham(r_itrf_m, f.radius, degree, order, vw, [](int) {});
  // U = GM/R sum C_nm V_nm + S_nm W_nm (Montenbruck & Gill, eq. 3.28).
  double sum = 0.0;
  for (int n = degree; n >= 2; --n) {
    for (int m = std::min(n, order); m >= 0; --m) {
      sum += f.c[tri(n, m)] * vw[tri(n, m)][0] + f.s[tri(n, m)] * vw[tri(n, m)][1];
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
