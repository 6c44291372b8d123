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

// The x86-64 AVX2/FMA kernels (see harmonic_sums_avx2), chosen at run time; defining
// ARGUS_HARMONICS_NO_SIMD builds the portable recursion only.
#if !defined(ARGUS_HARMONICS_NO_SIMD) && defined(__x86_64__) && \
    (defined(__GNUC__) || defined(__clang__))
#define ARGUS_HARMONICS_AVX2 1
#include <immintrin.h>
#else
#define ARGUS_HARMONICS_AVX2 0
#endif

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
  // The same forms as three flat arrays of (V weight, W weight) at 2 tri(p, k), so that one
  // 4-lane load holds the weights of orders k and k + 1 (the AVX2 kernel).
  std::vector<double> flat_x;
  std::vector<double> flat_y;
  std::vector<double> flat_z;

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
    // Flat copies, padded with zeros to degree + 2 so that the Jacobian's sums (one degree
    // higher) may run the acceleration's over the same table.
    const std::size_t padded = 2 * (tri(degree + 2, degree + 2) + 1);
    for (std::vector<double>* flat : {&flat_x, &flat_y, &flat_z}) flat->assign(padded, 0.0);
    for (std::size_t i = 0; i < forms.size(); ++i) {
      for (int lane = 0; lane < 2; ++lane) {
        flat_x[2 * i + static_cast<std::size_t>(lane)] = forms[i].x[lane];
        flat_y[2 * i + static_cast<std::size_t>(lane)] = forms[i].y[lane];
        flat_z[2 * i + static_cast<std::size_t>(lane)] = forms[i].z[lane];
      }
    }
    build_hessian_forms(padded);
  }

  // The Hessian as linear forms in V, W at degree p + 1 (see jacobian_unnormalised for the
  // relations): the derivative of form (p, k) needs V, W at (p+1, k-1), (p+1, k), (p+1, k+1),
  // so each table entry (n, j) collects the weights of every derivative it enters, for
  // xx, xy, xz, yy, yz, zz. Then the Jacobian is six dot products with the table, like the
  // acceleration, instead of ~15 operations per (p, k).
  std::array<std::vector<double>, 6> hessian;  // (V, W) weights at 2 tri(n, j)
  void build_hessian_forms(std::size_t padded) {
    for (std::vector<double>& h : hessian) h.assign(padded, 0.0);
    // K(l) = (l_W, -l_V): sum over lanes of l o (-u_W, u_V) = u o K(l).
    auto add = [this](int component, int n, int j, double weight_v, double weight_w) {
      const std::size_t i = 2 * tri(n, j);
      hessian[static_cast<std::size_t>(component)][i] += weight_v;
      hessian[static_cast<std::size_t>(component)][i + 1] += weight_w;
    };
    enum { kXX, kXY, kXZ, kYY, kYZ, kZZ };
    const int top_p = degree + 1;
    const int top_k = std::min(order + 1, top_p);
    for (int p = 3; p <= top_p; ++p) {
      for (int k = 1; k <= std::min(p, top_k); ++k) {
        const LinearForms& l = forms[tri(p, k)];
        const double hf = 0.5 * (p - k + 1.0) * (p - k + 2.0);
        const double dz_factor = p - k + 1.0;
        // dx = hf down - up/2; dy = J(hf down + up/2); dz = -c same.
        add(kXX, p + 1, k - 1, hf * l.x[0], hf * l.x[1]);
        add(kXX, p + 1, k + 1, -0.5 * l.x[0], -0.5 * l.x[1]);
        add(kXY, p + 1, k - 1, hf * l.x[1], -hf * l.x[0]);
        add(kXY, p + 1, k + 1, 0.5 * l.x[1], -0.5 * l.x[0]);
        add(kXZ, p + 1, k, -dz_factor * l.x[0], -dz_factor * l.x[1]);
        add(kYY, p + 1, k - 1, hf * l.y[1], -hf * l.y[0]);
        add(kYY, p + 1, k + 1, 0.5 * l.y[1], -0.5 * l.y[0]);
        add(kYZ, p + 1, k, -dz_factor * l.y[0], -dz_factor * l.y[1]);
        add(kZZ, p + 1, k, -dz_factor * l.z[0], -dz_factor * l.z[1]);
      }
      // k = 0: W_p0 = 0; dx = -V(p+1,1), dy = -W(p+1,1), dz = -(p+1) V(p+1,0), V weights only.
      const LinearForms& l0 = forms[tri(p, 0)];
      add(kXX, p + 1, 1, -l0.x[0], 0.0);
      add(kXY, p + 1, 1, 0.0, -l0.x[0]);
      add(kXZ, p + 1, 0, -(p + 1.0) * l0.x[0], 0.0);
      add(kYY, p + 1, 1, 0.0, -l0.y[0]);
      add(kYZ, p + 1, 0, -(p + 1.0) * l0.y[0], 0.0);
      add(kZZ, p + 1, 0, -(p + 1.0) * l0.z[0], 0.0);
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

#if ARGUS_HARMONICS_AVX2
// The same factors, each twice, at 2 tri(n, m): the lanes of (V_nm, W_nm) take the same factor.
// Also at n = m + 1, where eq. 3.30 (with V(n-2, m) = 0) continues a column from its sectoral.
struct PairedRecursionFactors {
  std::array<double, 2 * kTriangle> a{};
  std::array<double, 2 * kTriangle> b{};
  PairedRecursionFactors() {
    for (int m = 0; m <= kMaxRecursionDegree; ++m) {
      for (int n = m + 1; n <= kMaxRecursionDegree; ++n) {
        const std::size_t i = 2 * tri(n, m);
        a[i] = a[i + 1] = (2.0 * n - 1.0) / (n - m);
        b[i] = b[i + 1] = (n + m - 1.0) / (n - m);
      }
    }
  }
};
const PairedRecursionFactors& paired_recursion_factors() {
  static const PairedRecursionFactors factors;
  return factors;
}
#endif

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

Eigen::Vector3d acceleration_portable(const UnnormalisedField& f, const Eigen::Vector3d& r) {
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

#if ARGUS_HARMONICS_AVX2
// The recursion reorganised for CPUs with AVX2 and FMA: column by column instead of row by row,
// two orders (m, m + 1) per 4-lane register (V_nm, W_nm, V_n,m+1, W_n,m+1), nothing stored.
// Profiling the LEO preset showed the row-wise kernel limited by latency, not arithmetic: each
// row reloads the previous two from memory, and each store-to-load round trip sits on the
// recursion's critical path. Down a column, eq. 3.30 keeps its two previous entries in
// registers and the columns are independent chains the CPU overlaps. The seed of column m + 1
// is the sectoral entry (eq. 3.29), and eq. 3.30 with V(m, m+1) = 0 gives V(m+2, m+1)
// (PairedRecursionFactors holds the n = m + 1 factors for that).
//
// Each entry is consumed as soon as it is produced: `sums[c]` += coefficients[c](n, m) o (V, W)
// for the K linear forms (3 for the acceleration, 9 for the Jacobian with the acceleration),
// with coefficients as flat (V weight, W weight) arrays at 2 tri(n, m) covering the table. The
// results differ from the portable kernel by rounding only (FMA, summation order; the tests
// check 1e-14).
__attribute__((target("avx2,fma"))) inline double horizontal_sum(__m256d wide, __m128d narrow) {
  const __m128d sum2 =
      _mm_add_pd(_mm_add_pd(_mm256_castpd256_pd128(wide), _mm256_extractf128_pd(wide, 1)), narrow);
  return _mm_cvtsd_f64(_mm_add_sd(sum2, _mm_unpackhi_pd(sum2, sum2)));
}

template <int K>
__attribute__((target("avx2,fma"))) void harmonic_sums_avx2(
    const std::array<const double*, K>& coefficients, double radius, const Eigen::Vector3d& r,
    int top_n, int top_m, std::array<double, K>& sums) {
  const PairedRecursionFactors& factors = paired_recursion_factors();
  const double r2 = r.squaredNorm();
  const double inv_r2 = 1.0 / r2;
  const double fx = r.x() * radius * inv_r2;
  const double fy = r.y() * radius * inv_r2;
  const double fz = r.z() * radius * inv_r2;
  const double rho = radius * radius * inv_r2;
  // Sectorals (eq. 3.29), two steps at a time with (x + iy)^2 R^2/r^4 as two independent chains
  // (even and odd m): this chain of complex products is the kernel's longest dependency.
  // Entries 0 .. 2 top_m + 1 are written before they are read; zeroing all would cost more
  // than the short chain that fills them.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init)
  std::array<double, 2 * (kMaxRecursionDegree + 3)> sectoral;
  sectoral[0] = radius / std::sqrt(r2);
  sectoral[1] = 0.0;
  if (top_m >= 1) {
    sectoral[2] = fx * sectoral[0];
    sectoral[3] = fy * sectoral[0];
  }
  const double qx = fx * fx - fy * fy;
  const double qy = 2.0 * fx * fy;
  for (int m = 2; m <= top_m; ++m) {
    const std::size_t i = 2 * static_cast<std::size_t>(m);
    const double odd = (2.0 * m - 1.0) * (2.0 * m - 3.0);
    sectoral[i] = odd * (qx * sectoral[i - 4] - qy * sectoral[i - 3]);
    sectoral[i + 1] = odd * (qx * sectoral[i - 3] + qy * sectoral[i - 4]);
  }
  const __m256d fz4 = _mm256_set1_pd(fz);
  const __m256d rho4 = _mm256_set1_pd(rho);
  // C arrays: std::array of a vector type drops its alignment attribute (and warns).
  __m256d wide[K];    // NOLINT(cppcoreguidelines-avoid-c-arrays,modernize-avoid-c-arrays)
  __m128d narrow[K];  // NOLINT(cppcoreguidelines-avoid-c-arrays,modernize-avoid-c-arrays)
  for (int c = 0; c < K; ++c) {
    wide[c] = _mm256_setzero_pd();
    narrow[c] = _mm_setzero_pd();
  }
  int m = 0;
  for (; m + 1 <= top_m; m += 2) {
    // Row n = m: only order m exists.
    const std::size_t diagonal = 2 * tri(m, m);
    const __m128d seed = _mm_loadu_pd(&sectoral[2 * static_cast<std::size_t>(m)]);
    for (int c = 0; c < K; ++c) {
      narrow[c] = _mm_fmadd_pd(_mm_loadu_pd(coefficients[c] + diagonal), seed, narrow[c]);
    }
    // Row n = m + 1: V(m+1, m) = (2m + 1) z R/r^2 V(m, m) beside the sectoral of order m + 1.
    const std::size_t first = 2 * tri(m + 1, m);
    __m256d older = _mm256_zextpd128_pd256(seed);  // (V_mm, W_mm, 0, 0): V(m, m+1) = 0
    __m256d previous =
        _mm256_set_m128d(_mm_loadu_pd(&sectoral[2 * static_cast<std::size_t>(m + 1)]),
                         _mm_mul_pd(_mm_set1_pd((2.0 * m + 1.0) * fz), seed));
    for (int c = 0; c < K; ++c) {
      wide[c] = _mm256_fmadd_pd(_mm256_loadu_pd(coefficients[c] + first), previous, wide[c]);
    }
    for (int n = m + 2; n <= top_n; ++n) {
      const std::size_t i = 2 * tri(n, m);
      const __m256d a = _mm256_mul_pd(_mm256_loadu_pd(&factors.a[i]), fz4);
      const __m256d b = _mm256_mul_pd(_mm256_loadu_pd(&factors.b[i]), rho4);
      const __m256d entry = _mm256_fmsub_pd(a, previous, _mm256_mul_pd(b, older));
      for (int c = 0; c < K; ++c) {
        wide[c] = _mm256_fmadd_pd(_mm256_loadu_pd(coefficients[c] + i), entry, wide[c]);
      }
      older = previous;
      previous = entry;
    }
  }
  if (m <= top_m) {
    // The last column alone, two lanes.
    const __m128d fz2 = _mm_set1_pd(fz);
    const __m128d rho2 = _mm_set1_pd(rho);
    __m128d previous = _mm_loadu_pd(&sectoral[2 * static_cast<std::size_t>(m)]);
    __m128d older = _mm_setzero_pd();
    const std::size_t diagonal = 2 * tri(m, m);
    for (int c = 0; c < K; ++c) {
      narrow[c] = _mm_fmadd_pd(_mm_loadu_pd(coefficients[c] + diagonal), previous, narrow[c]);
    }
    for (int n = m + 1; n <= top_n; ++n) {
      const std::size_t i = 2 * tri(n, m);
      const __m128d a = _mm_mul_pd(_mm_loadu_pd(&factors.a[i]), fz2);
      const __m128d b = _mm_mul_pd(_mm_loadu_pd(&factors.b[i]), rho2);
      const __m128d entry = _mm_fmsub_pd(a, previous, _mm_mul_pd(b, older));
      for (int c = 0; c < K; ++c) {
        narrow[c] = _mm_fmadd_pd(_mm_loadu_pd(coefficients[c] + i), entry, narrow[c]);
      }
      older = previous;
      previous = entry;
    }
  }
  for (int c = 0; c < K; ++c) {
    sums[static_cast<std::size_t>(c)] = horizontal_sum(wide[c], narrow[c]);
  }
}

Eigen::Vector3d acceleration_avx2(const UnnormalisedField& f, const Eigen::Vector3d& r) {
  const int top_p = f.degree + 1;
  std::array<double, 3> sums{};
  harmonic_sums_avx2<3>({f.flat_x.data(), f.flat_y.data(), f.flat_z.data()}, f.radius, r, top_p,
                        std::min(f.order + 1, top_p), sums);
  return (f.mu / (f.radius * f.radius)) * Eigen::Vector3d(sums[0], sums[1], sums[2]);
}

// The Jacobian (and the acceleration) from one column-wise pass two degrees up.
Eigen::Matrix3d jacobian_avx2(const UnnormalisedField& f, const Eigen::Vector3d& r,
                              Eigen::Vector3d* acceleration) {
  const int top_n = f.degree + 2;
  std::array<double, 9> sums{};
  harmonic_sums_avx2<9>(
      {f.hessian[0].data(), f.hessian[1].data(), f.hessian[2].data(), f.hessian[3].data(),
       f.hessian[4].data(), f.hessian[5].data(), f.flat_x.data(), f.flat_y.data(), f.flat_z.data()},
      f.radius, r, top_n, std::min(f.order + 2, top_n), sums);
  if (acceleration != nullptr) {
    *acceleration = (f.mu / (f.radius * f.radius)) * Eigen::Vector3d(sums[6], sums[7], sums[8]);
  }
  const double scale = f.mu / (f.radius * f.radius * f.radius);
  Eigen::Matrix3d out;
  out << sums[0], sums[1], sums[2], sums[1], sums[3], sums[4], sums[2], sums[4], sums[5];
  return scale * out;
}

bool cpu_has_avx2_fma() {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return has;
}
#else
bool cpu_has_avx2_fma() {
  return false;
}
#endif

// Fastest is the portable recursion here (see HarmonicKernel).
Eigen::Vector3d acceleration_unnormalised(const UnnormalisedField& f, const Eigen::Vector3d& r,
                                          HarmonicKernel kernel = HarmonicKernel::Fastest) {
#if ARGUS_HARMONICS_AVX2
  if (kernel == HarmonicKernel::Simd && cpu_has_avx2_fma()) {
    return acceleration_avx2(f, r);
  }
#endif
  (void)kernel;
  return acceleration_portable(f, r);
}

// R grad V_pk and R grad W_pk from degree p + 1 (Cunningham 1970; Montenbruck & Gill, eq. 3.33
// is these relations applied to U = GM/R sum C V + S W): for k > 0, with f = (p-k+1)(p-k+2),
//   R dV/dx = 1/2 (-V(p+1,k+1) + f V(p+1,k-1)),  R dW/dx = 1/2 (-W(p+1,k+1) + f W(p+1,k-1)),
//   R dV/dy = 1/2 (-W(p+1,k+1) - f W(p+1,k-1)),  R dW/dy = 1/2 ( V(p+1,k+1) + f V(p+1,k-1)),
//   R dV/dz = -(p-k+1) V(p+1,k),                 R dW/dz = -(p-k+1) W(p+1,k);
// for k = 0: R grad V_p0 = (-V(p+1,1), -W(p+1,1), -(p+1) V(p+1,0)), and W_p0 = 0.
// The Jacobian is the Hessian of U, symmetric: only its upper triangle is summed.
// The Hessian's linear forms (UnnormalisedField::hessian) are built from these relations.
// With `acceleration` given, also the acceleration from the same table (the STM path needs
// both; the Jacobian's table, one degree higher, contains the acceleration's).
Eigen::Matrix3d jacobian_unnormalised(const UnnormalisedField& f, const Eigen::Vector3d& r,
                                      Eigen::Vector3d* acceleration = nullptr,
                                      HarmonicKernel kernel = HarmonicKernel::Fastest) {
#if ARGUS_HARMONICS_AVX2
  if (kernel != HarmonicKernel::Portable && cpu_has_avx2_fma()) {
    return jacobian_avx2(f, r, acceleration);
  }
#endif
  (void)kernel;
  VwTable vw;
  const int top_n = f.degree + 2;
  const int top_m = std::min(f.order + 2, top_n);
  cunningham(r, f.radius, top_n, top_m, vw, [](int) {});
  std::array<VwPair, 6> h;
  h.fill(VwPair::Zero());
  VwPair ax = VwPair::Zero(), ay = VwPair::Zero(), az = VwPair::Zero();
  for (int n = 0; n <= top_n; ++n) {
    for (int j = 0; j <= std::min(n, top_m); ++j) {
      const std::size_t i = tri(n, j);
      const VwPair entry = vw[i];
      for (std::size_t c = 0; c < 6; ++c) {
        h[c] += VwPair(f.hessian[c][2 * i], f.hessian[c][2 * i + 1]) * entry;
      }
      ax += VwPair(f.flat_x[2 * i], f.flat_x[2 * i + 1]) * entry;
      ay += VwPair(f.flat_y[2 * i], f.flat_y[2 * i + 1]) * entry;
      az += VwPair(f.flat_z[2 * i], f.flat_z[2 * i + 1]) * entry;
    }
  }
  if (acceleration != nullptr) {
    *acceleration = (f.mu / (f.radius * f.radius)) * Eigen::Vector3d(ax.sum(), ay.sum(), az.sum());
  }
  const double scale = f.mu / (f.radius * f.radius * f.radius);
  Eigen::Matrix3d out;
  out << h[0].sum(), h[1].sum(), h[2].sum(), h[1].sum(), h[3].sum(), h[4].sum(), h[2].sum(),
      h[4].sum(), h[5].sum();
  return scale * out;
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
  SphericalHarmonicGravity(const GravityField& field, int degree, int order, HarmonicKernel kernel)
      : field_(field, degree, order),
        kernel_(kernel),
        name_("gravity-" + std::to_string(degree) + "x" + std::to_string(order)) {}

  std::string_view name() const override { return name_; }
  int harmonic_degree() const override { return field_.degree; }
  bool partials_depend_on_velocity() const override { return false; }

  Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d&) const override {
    const Eigen::Matrix3d gcrf_to_itrf = detail::gcrf_to_itrf_fast(t);
    return gcrf_to_itrf.transpose() *
           acceleration_unnormalised(field_, gcrf_to_itrf * position_m, kernel_);
  }

  // The analytic Jacobian of the recursion in ITRF (see jacobian_unnormalised), rotated back:
  // da/dr_gcrf = M^T (da/dr_itrf) M. Gravity does not depend on velocity.
  void partials(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d&,
                Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) const override {
    const Eigen::Matrix3d m = detail::gcrf_to_itrf_fast(t);
    da_dr = m.transpose() * jacobian_unnormalised(field_, m * position_m, nullptr, kernel_) * m;
    da_dv.setZero();
  }

  // Both from one table (see jacobian_unnormalised) when the acceleration and the Jacobian run
  // the same kernel: the STM path's cost is that of the Jacobian alone. With Fastest on an
  // AVX2 CPU they do not (SIMD Jacobian, portable acceleration), and the acceleration is
  // computed apart, because it must be bit for bit what acceleration() gives: a propagation must
  // not move when the STM is asked for, or when its partials are approximated
  // (with_approximate_partials).
  void acceleration_and_partials(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d&,
                                 Eigen::Vector3d& acceleration_mps2, Eigen::Matrix3d& da_dr,
                                 Eigen::Matrix3d& da_dv) const override {
    const Eigen::Matrix3d m = detail::gcrf_to_itrf_fast(t);
    const Eigen::Vector3d r_itrf = m * position_m;
    if (kernel_ == HarmonicKernel::Fastest && cpu_has_avx2_fma()) {
      da_dr = m.transpose() * jacobian_unnormalised(field_, r_itrf, nullptr, kernel_) * m;
      acceleration_mps2 = m.transpose() * acceleration_unnormalised(field_, r_itrf, kernel_);
    } else {
      Eigen::Vector3d acceleration_itrf;
      da_dr =
          m.transpose() * jacobian_unnormalised(field_, r_itrf, &acceleration_itrf, kernel_) * m;
      acceleration_mps2 = m.transpose() * acceleration_itrf;
    }
    da_dv.setZero();
  }

 private:
  UnnormalisedField field_;
  HarmonicKernel kernel_;
  std::string name_;
};

}  // namespace

Eigen::Vector3d spherical_harmonic_acceleration(const GravityField& field, int degree, int order,
                                                const Eigen::Vector3d& r_itrf_m,
                                                HarmonicKernel kernel) {
  check_degree_order(field, degree, order);
  return acceleration_unnormalised(UnnormalisedField(field, degree, order), r_itrf_m, kernel);
}

bool harmonic_simd_kernel_available() {
  return cpu_has_avx2_fma();
}

Eigen::Matrix3d spherical_harmonic_acceleration_jacobian(const GravityField& field, int degree,
                                                         int order, const Eigen::Vector3d& r_itrf_m,
                                                         HarmonicKernel kernel) {
  check_degree_order(field, degree, order);
  return jacobian_unnormalised(UnnormalisedField(field, degree, order), r_itrf_m, nullptr, kernel);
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
                                                                  const GravityField& field,
                                                                  HarmonicKernel kernel) {
  check_degree_order(field, degree, order);
  return std::make_shared<const SphericalHarmonicGravity>(field, degree, order, kernel);
}

}  // namespace argus::astro
