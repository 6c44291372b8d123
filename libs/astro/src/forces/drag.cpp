// Atmospheric drag, the exponential and Harris-Priester atmospheres, geodetic altitude.
#include "argus/astro/forces/drag.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "argus/astro/constants.hpp"
#include "argus/astro/forces/third_body.hpp"
#include "forces/earth_rotation_cache.hpp"
#include "forces/ephemeris_cache.hpp"

namespace argus::astro {

double geodetic_altitude_m(const Eigen::Vector3d& r) {
  // Vallado 4th ed., alg. 12 (iterating on the geodetic latitude), WGS 84.
  const double a = constants::kWgs84Radius_m;
  const double f = constants::kWgs84Flattening;
  const double e2 = f * (2.0 - f);
  const double p = std::hypot(r.x(), r.y());
  if (p < 1e-3) return std::abs(r.z()) - a * (1.0 - f);  // on the axis
  double lat = std::atan2(r.z(), p * (1.0 - e2));
  double h = 0.0;
  for (int k = 0; k < 6; ++k) {
    const double s = std::sin(lat);
    const double n = a / std::sqrt(1.0 - e2 * s * s);
    const double c = std::cos(lat);
    // Near the poles, take the height from z to avoid dividing by cos(lat) ~ 0.
    h = std::abs(c) > 0.1 ? p / c - n : r.z() / s - n * (1.0 - e2);
    lat = std::atan2(r.z(), p * (1.0 - e2 * n / (n + h)));
  }
  return h;
}

double geodetic_altitude_gcrf_m(Epoch t, const Eigen::Vector3d& position_gcrf_m) {
  return geodetic_altitude_m(detail::gcrf_to_itrf_fast(t) * position_gcrf_m);
}

namespace {

// Height above the ellipsoid for density look-ups: r minus the ellipsoid's radius at the same
// geocentric latitude, rho = a b / sqrt(b^2 cos^2 + a^2 sin^2). It differs from the geodetic
// height by h (1 - cos delta), delta <= f sin 2 phi ~ 0.19 deg the angle between the normal and
// the radius: < 3 m at 500 km, a 0.005 % density change, for one square root and no trigonometry.
//
// Only the ITRF z of the position enters (|r| is the same in both frames), so only the third
// row of the rotation is applied. With `gradient`, also d(h)/d(r_gcrf): for q = z^2/r^2 and
// D = b^2 (1 - q) + a^2 q, radius = a b D^(-1/2), d(radius)/dq = -radius (a^2 - b^2) / (2 D),
// dq/dr = 2 z/r^2 dz/dr - 2 z^2/r^4 r, dz/dr = the rotation's third row.
double density_altitude_m(Epoch t, const Eigen::Vector3d& position_gcrf_m,
                          Eigen::Vector3d* gradient = nullptr) {
  const Eigen::Vector3d z_axis = detail::gcrf_to_itrf_fast(t).row(2).transpose();
  constexpr double a = constants::kWgs84Radius_m;
  constexpr double b = a * (1.0 - constants::kWgs84Flattening);
  const double z = z_axis.dot(position_gcrf_m);
  const double r2 = position_gcrf_m.squaredNorm();
  const double r_norm = std::sqrt(r2);
  const double sin2 = z * z / r2;
  const double d = b * b * (1.0 - sin2) + a * a * sin2;
  const double radius = a * b / std::sqrt(d);
  if (gradient != nullptr) {
    const double dradius_dq = -0.5 * radius * (a * a - b * b) / d;
    const Eigen::Vector3d dq_dr =
        (2.0 * z / r2) * z_axis - (2.0 * z * z / (r2 * r2)) * position_gcrf_m;
    *gradient = position_gcrf_m / r_norm - dradius_dq * dq_dr;
  }
  return r_norm - radius;
}

struct ExponentialLayer {
  double base_km;
  double density_kgm3;
  double scale_height_km;
};

// Vallado, 4th ed., Table 8-4: base altitude, nominal density, scale height.
constexpr std::array<ExponentialLayer, 28> kExponentialLayers = {{
    {0, 1.225, 7.249},         {25, 3.899e-2, 6.349},    {30, 1.774e-2, 6.682},
    {40, 3.972e-3, 7.554},     {50, 1.057e-3, 8.382},    {60, 3.206e-4, 7.714},
    {70, 8.770e-5, 6.549},     {80, 1.905e-5, 5.799},    {90, 3.396e-6, 5.382},
    {100, 5.297e-7, 5.877},    {110, 9.661e-8, 7.263},   {120, 2.438e-8, 9.473},
    {130, 8.484e-9, 12.636},   {140, 3.845e-9, 16.149},  {150, 2.070e-9, 22.523},
    {180, 5.464e-10, 29.740},  {200, 2.789e-10, 37.105}, {250, 7.248e-11, 45.546},
    {300, 2.418e-11, 53.628},  {350, 9.518e-12, 53.298}, {400, 3.725e-12, 58.515},
    {450, 1.585e-12, 60.828},  {500, 6.967e-13, 63.822}, {600, 1.454e-13, 71.835},
    {700, 3.614e-14, 88.667},  {800, 1.170e-14, 124.64}, {900, 5.245e-15, 181.05},
    {1000, 3.019e-15, 268.00},
}};

class ExponentialAtmosphere final : public Atmosphere {
 public:
  std::string_view name() const override { return "exponential"; }
  double density_kgm3(Epoch t, const Eigen::Vector3d& position_gcrf_m) const override {
    return exponential_atmosphere_density_kgm3(density_altitude_m(t, position_gcrf_m));
  }
  // Within a layer d(rho)/dh = -rho / H (Vallado eq. 8-33 differentiated); zero below 0 km,
  // where the table is held constant.
  double density_and_gradient(Epoch t, const Eigen::Vector3d& position_gcrf_m,
                              Eigen::Vector3d& gradient_kgm4) const override {
    Eigen::Vector3d dh_dr;
    const double altitude_m = density_altitude_m(t, position_gcrf_m, &dh_dr);
    const double rho = exponential_atmosphere_density_kgm3(altitude_m);
    if (altitude_m <= 0.0) {
      gradient_kgm4.setZero();
      return rho;
    }
    const double h_km = altitude_m * 1e-3;
    std::size_t i = kExponentialLayers.size() - 1;
    while (i > 0 && h_km < kExponentialLayers[i].base_km) {
      --i;
    }
    gradient_kgm4 = (-rho / (kExponentialLayers[i].scale_height_km * 1e3)) * dh_dr;
    return rho;
  }
  // The table is discontinuous by up to a few per cent at its layer bases.
  int boundary_count() const override { return static_cast<int>(kExponentialLayers.size()) - 1; }
  void boundaries(Epoch t, const Eigen::Vector3d& position_gcrf_m,
                  std::vector<double>& values) const override {
    const double h_km = density_altitude_m(t, position_gcrf_m) * 1e-3;
    for (std::size_t i = 1; i < kExponentialLayers.size(); ++i) {
      values.push_back(h_km - kExponentialLayers[i].base_km);
    }
  }
};

// Montenbruck & Gill, Table 3.8: altitude [km], minimum and maximum density [g/km^3 = 1e-12
// kg/m^3] (mean solar activity).
struct HarrisPriesterRow {
  double altitude_km;
  double rho_min;
  double rho_max;
};
constexpr std::array<HarrisPriesterRow, 50> kHarrisPriester = {{
    {100, 497400.0, 497400.0}, {120, 24900.0, 24900.0},   {130, 8377.0, 8710.0},
    {140, 3899.0, 4059.0},     {150, 2122.0, 2215.0},     {160, 1263.0, 1344.0},
    {170, 800.8, 875.8},       {180, 528.3, 601.0},       {190, 361.7, 429.7},
    {200, 255.7, 316.2},       {210, 183.9, 239.6},       {220, 134.1, 185.3},
    {230, 99.49, 145.5},       {240, 74.88, 115.7},       {250, 57.09, 93.08},
    {260, 44.03, 75.55},       {270, 34.30, 61.82},       {280, 26.97, 50.95},
    {290, 21.39, 42.26},       {300, 17.08, 35.26},       {320, 10.99, 25.11},
    {340, 7.214, 18.19},       {360, 4.824, 13.37},       {380, 3.274, 9.955},
    {400, 2.249, 7.492},       {420, 1.558, 5.684},       {440, 1.091, 4.355},
    {460, 0.7701, 3.362},      {480, 0.5474, 2.612},      {500, 0.3916, 2.042},
    {520, 0.2819, 1.605},      {540, 0.2042, 1.267},      {560, 0.1488, 1.005},
    {580, 0.1092, 0.7997},     {600, 0.08070, 0.6390},    {620, 0.06012, 0.5123},
    {640, 0.04519, 0.4121},    {660, 0.03430, 0.3325},    {680, 0.02632, 0.2691},
    {700, 0.02043, 0.2185},    {720, 0.01607, 0.1779},    {740, 0.01281, 0.1452},
    {760, 0.01036, 0.1190},    {780, 0.008496, 0.09776},  {800, 0.007069, 0.08059},
    {840, 0.004680, 0.05741},  {880, 0.003200, 0.04210},  {920, 0.002210, 0.03130},
    {960, 0.001560, 0.02360},  {1000, 0.001150, 0.01810},
}};

class HarrisPriesterAtmosphere final : public Atmosphere {
 public:
  explicit HarrisPriesterAtmosphere(int cos_exponent) : cos_exponent_(cos_exponent) {
    if (cos_exponent < 2 || cos_exponent > 6) {
      throw std::invalid_argument("Harris-Priester: cos exponent must be in [2, 6], got " +
                                  std::to_string(cos_exponent));
    }
    profile_min_ = LogDensityProfile([](const HarrisPriesterRow& row) { return row.rho_min; });
    profile_max_ = LogDensityProfile([](const HarrisPriesterRow& row) { return row.rho_max; });
  }
  std::string_view name() const override { return "harris-priester"; }

  double density_kgm3(Epoch t, const Eigen::Vector3d& r) const override {
    return evaluate(t, r, nullptr);
  }
  double density_and_gradient(Epoch t, const Eigen::Vector3d& r,
                              Eigen::Vector3d& gradient_kgm4) const override {
    return evaluate(t, r, &gradient_kgm4);
  }

 private:
  // ln rho against altitude through the table's nodes, continuous with its first derivative.
  //
  // Montenbruck & Gill interpolate each layer exponentially (eq. 3.103: ln rho linear in h, with
  // the layer's own scale height), which leaves a jump in d(ln rho)/dh at every table height.
  // That kink is harmless to an adaptive Runge-Kutta step (its error control shortens the step
  // across it) but not to the fixed-step multistep integrator the propagator uses on
  // near-circular orbits: one LEO day crosses ~60 table heights (the altitude above the
  // ellipsoid swings by ~20 km per orbit), and each crossing left a random error of up to a
  // millimetre (measured: the 400 km day's error stalled at 0.3-3.5 mm whatever the step).
  // A cubic Hermite interpolant of ln rho, with node slopes from the adjacent layers (the
  // three-point formula, limited as Fritsch & Carlson, SIAM J. Numer. Anal. 17, 1980, so that
  // the profile stays monotone), keeps every tabulated value and removes the kink. It differs
  // from the exponential interpolation by at most 0.12 % at 400 km and 0.6 % anywhere above
  // 200 km; by up to 9 % in the 100-130 km layers, where the scale height changes by a third
  // from one layer to the next; all below the model's own error (tens of percent).
  class LogDensityProfile {
   public:
    LogDensityProfile() = default;
    template <typename Column>
    explicit LogDensityProfile(Column column) {
      constexpr std::size_t n = kHarrisPriester.size();
      for (std::size_t i = 0; i < n; ++i) log_rho_[i] = std::log(column(kHarrisPriester[i]));
      std::array<double, n - 1> secant{};
      for (std::size_t i = 0; i + 1 < n; ++i) {
        secant[i] = (log_rho_[i + 1] - log_rho_[i]) /
                    (kHarrisPriester[i + 1].altitude_km - kHarrisPriester[i].altitude_km);
      }
      slope_[0] = secant[0];
      slope_[n - 1] = secant[n - 2];
      for (std::size_t i = 1; i + 1 < n; ++i) {
        const double below = kHarrisPriester[i].altitude_km - kHarrisPriester[i - 1].altitude_km;
        const double above = kHarrisPriester[i + 1].altitude_km - kHarrisPriester[i].altitude_km;
        double m = (above * secant[i - 1] + below * secant[i]) / (below + above);
        // Fritsch-Carlson: a slope of the secants' sign, at most 3 times either of them.
        if (secant[i - 1] * secant[i] <= 0.0) {
          m = 0.0;
        } else {
          const double limit = 3.0 * std::min(std::abs(secant[i - 1]), std::abs(secant[i]));
          m = std::copysign(std::min(std::abs(m), limit), secant[i]);
        }
        slope_[i] = m;
      }
    }
    // ln rho at `altitude_km` in layer i, and d(ln rho)/dh [1/km]. Below the table the first
    // layer's exponential is extended (as before the table's first node).
    double log_density(std::size_t i, double altitude_km, double& dlog_dh) const {
      const double h0 = kHarrisPriester[i].altitude_km;
      if (altitude_km < kHarrisPriester.front().altitude_km) {
        dlog_dh = slope_[0];
        return log_rho_[0] + slope_[0] * (altitude_km - h0);
      }
      const double width = kHarrisPriester[i + 1].altitude_km - h0;
      const double t = (altitude_km - h0) / width;
      const double t2 = t * t;
      const double t3 = t2 * t;
      const double y0 = log_rho_[i];
      const double y1 = log_rho_[i + 1];
      const double m0 = slope_[i] * width;
      const double m1 = slope_[i + 1] * width;
      dlog_dh = ((6.0 * t2 - 6.0 * t) * (y0 - y1) + (3.0 * t2 - 4.0 * t + 1.0) * m0 +
                 (3.0 * t2 - 2.0 * t) * m1) /
                width;
      return (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * m0 +
             (-2.0 * t3 + 3.0 * t2) * y1 + (t3 - t2) * m1;
    }

   private:
    std::array<double, kHarrisPriester.size()> log_rho_{};
    std::array<double, kHarrisPriester.size()> slope_{};  // d(ln rho)/dh at the nodes [1/km]
  };

  // The density, and with `gradient` its exact gradient: with rho = rho_m + (rho_M - rho_m) w,
  // d(rho_m)/dh = rho_m d(ln rho_m)/dh (likewise rho_M), w = c^(n/2), c = (1 + cos psi) / 2,
  // dw/dr = (n/2) (w / c) dc/dr and d(cos psi)/dr = (u - cos psi r/|r|) / |r|, u the apex.
  double evaluate(Epoch t, const Eigen::Vector3d& r, Eigen::Vector3d* gradient) const {
    Eigen::Vector3d dh_dr;
    const double altitude_km =
        density_altitude_m(t, r, gradient != nullptr ? &dh_dr : nullptr) * 1e-3;
    if (altitude_km >= kHarrisPriester.back().altitude_km) {
      if (gradient != nullptr) {
        gradient->setZero();
      }
      return 0.0;
    }
    const std::size_t i = layer_index(altitude_km);
    double dlog_min_dh = 0.0;  // per km
    double dlog_max_dh = 0.0;
    const double rho_min = std::exp(profile_min_.log_density(i, altitude_km, dlog_min_dh));
    const double rho_max = std::exp(profile_max_.log_density(i, altitude_km, dlog_max_dh));
    // Bulge apex: the Sun's direction turned 30 deg east in right ascension (M&G eq. 3.104),
    // i.e. (cos d cos(a + lag), cos d sin(a + lag), sin d) from the Sun's unit vector.
    const Eigen::Vector3d sun = detail::sun_position_fast(t).normalized();
    const Eigen::Vector3d apex(sun.x() * kCosLag - sun.y() * kSinLag,
                               sun.y() * kCosLag + sun.x() * kSinLag, sun.z());
    // cos^n(psi/2) = ((1 + cos psi)/2)^(n/2) (M&G eq. 3.105).
    const double inv_r = 1.0 / r.norm();
    const double cos_psi = r.dot(apex) * inv_r;
    const double half = std::max(0.0, 0.5 * (1.0 + cos_psi));
    double weight = 1.0;
    for (int k = 0; k < cos_exponent_ / 2; ++k) weight *= half;
    if (cos_exponent_ % 2 == 1) weight *= std::sqrt(half);
    if (gradient != nullptr) {
      // inverse_scale_* are per km; h in m below.
      const double drho_dh =
          1e-3 * (dlog_min_dh * rho_min * (1.0 - weight) + dlog_max_dh * rho_max * weight);
      Eigen::Vector3d dweight_dr = Eigen::Vector3d::Zero();
      if (half > 0.0) {
        const Eigen::Vector3d dcos_dr = (apex - cos_psi * inv_r * r) * inv_r;
        dweight_dr = (0.5 * cos_exponent_ * weight / half * 0.5) * dcos_dr;
      }
      *gradient = 1e-12 * (drho_dh * dh_dr + (rho_max - rho_min) * dweight_dr);
    }
    return (rho_min + (rho_max - rho_min) * weight) * 1e-12;
  }

  // Layer i with h_i <= h < h_(i+1); below the table, its first layer is extended. The table
  // is uniform in three runs (10 km to 300 km, 20 km to 800 km, 40 km to 1000 km): the index is
  // computed from those and then checked against the table's own altitudes (a binary search was
  // ~3 % of a LEO right-hand side).
  static std::size_t layer_index(double altitude_km) {
    double guess = 0.0;
    if (altitude_km >= 800.0) {
      guess = 44.0 + (altitude_km - 800.0) / 40.0;
    } else if (altitude_km >= 300.0) {
      guess = 19.0 + (altitude_km - 300.0) / 20.0;
    } else if (altitude_km >= 130.0) {
      guess = 2.0 + (altitude_km - 130.0) / 10.0;
    } else if (altitude_km >= 120.0) {
      guess = 1.0;
    }
    constexpr std::size_t kLast = kHarrisPriester.size() - 2;  // the top layer's base
    std::size_t i = std::min(static_cast<std::size_t>(std::max(guess, 0.0)), kLast);
    while (i < kLast && altitude_km >= kHarrisPriester[i + 1].altitude_km) {
      ++i;
    }
    while (i > 0 && altitude_km < kHarrisPriester[i].altitude_km) {
      --i;
    }
    return i;
  }

  // The bulge lags the sub-solar point by 30 deg in right ascension.
  static constexpr double kLag_rad = 30.0 * constants::kPi / 180.0;
  static inline const double kCosLag = std::cos(kLag_rad);
  static inline const double kSinLag = std::sin(kLag_rad);
  int cos_exponent_;
  LogDensityProfile profile_min_;
  LogDensityProfile profile_max_;
};

class Drag final : public ForceModel {
 public:
  Drag(std::shared_ptr<const Atmosphere> atmosphere, double drag_m2kg)
      : atmosphere_(std::move(atmosphere)),
        drag_m2kg_(drag_m2kg),
        name_(std::string("drag-") + std::string(atmosphere_->name())) {}
  std::string_view name() const override { return name_; }

  Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d& velocity_mps) const override {
    const double rho = atmosphere_->density_kgm3(t, position_m);
    if (rho <= 0.0) return Eigen::Vector3d::Zero();
    // Co-rotating atmosphere about the Earth's axis (its 0.15 deg offset from GCRF z changes v_r
    // by < 1 m/s, far below the density uncertainty).
    const Eigen::Vector3d omega(0.0, 0.0, constants::kEarthRotation_radps);
    const Eigen::Vector3d v_rel = velocity_mps - omega.cross(position_m);
    return (-0.5 * rho * drag_m2kg_ * v_rel.norm()) * v_rel;
  }

  // With v_r = v - w x r and a = -1/2 rho B |v_r| v_r (Montenbruck & Gill sec. 7.3.3):
  //   da/dv = -1/2 rho B (|v_r| I + v_r v_r^T / |v_r|),
  //   da/dr = -da/dv [w x] - 1/2 B |v_r| v_r (grad rho)^T,
  // grad rho from the atmosphere (Atmosphere::density_and_gradient: exact for the two built-in
  // ones, one density evaluation instead of the twelve accelerations of differences).
  void partials(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps,
                Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) const override {
    Eigen::Vector3d acceleration_mps2;
    acceleration_and_partials(t, position_m, velocity_mps, acceleration_mps2, da_dr, da_dv);
  }

  void acceleration_and_partials(Epoch t, const Eigen::Vector3d& position_m,
                                 const Eigen::Vector3d& velocity_mps,
                                 Eigen::Vector3d& acceleration_mps2, Eigen::Matrix3d& da_dr,
                                 Eigen::Matrix3d& da_dv) const override {
    Eigen::Vector3d grad_rho;
    const double rho = atmosphere_->density_and_gradient(t, position_m, grad_rho);
    if (rho <= 0.0) {
      acceleration_mps2.setZero();
      da_dr.setZero();
      da_dv.setZero();
      return;
    }
    const Eigen::Vector3d omega(0.0, 0.0, constants::kEarthRotation_radps);
    const Eigen::Vector3d v_rel = velocity_mps - omega.cross(position_m);
    const double speed = v_rel.norm();
    acceleration_mps2 = (-0.5 * rho * drag_m2kg_ * speed) * v_rel;
    da_dv = -0.5 * rho * drag_m2kg_ *
            (speed * Eigen::Matrix3d::Identity() + v_rel * v_rel.transpose() / speed);
    Eigen::Matrix3d omega_cross;
    omega_cross << 0.0, -omega.z(), omega.y(), omega.z(), 0.0, -omega.x(), -omega.y(), omega.x(),
        0.0;
    da_dr = -da_dv * omega_cross - (0.5 * drag_m2kg_ * speed) * v_rel * grad_rho.transpose();
  }

  int switching_function_count() const override { return atmosphere_->boundary_count(); }
  void switching_functions(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d&,
                           std::vector<double>& values) const override {
    atmosphere_->boundaries(t, position_m, values);
  }

 private:
  std::shared_ptr<const Atmosphere> atmosphere_;
  double drag_m2kg_;
  std::string name_;
};

}  // namespace

double Atmosphere::density_and_gradient(Epoch t, const Eigen::Vector3d& position_gcrf_m,
                                        Eigen::Vector3d& gradient_kgm4) const {
  // Central differences over +-100 m: (100 m / H)^2 ~ 1e-6 truncation at H = 50 km.
  const Eigen::Vector3d up = position_gcrf_m.normalized();
  constexpr double kStep_m = 100.0;
  const double drho_dh = (density_kgm3(t, position_gcrf_m + kStep_m * up) -
                          density_kgm3(t, position_gcrf_m - kStep_m * up)) /
                         (2.0 * kStep_m);
  gradient_kgm4 = drho_dh * up;
  return density_kgm3(t, position_gcrf_m);
}

double exponential_atmosphere_density_kgm3(double altitude_m) {
  const double h_km = std::max(0.0, altitude_m * 1e-3);
  std::size_t i = kExponentialLayers.size() - 1;
  while (i > 0 && h_km < kExponentialLayers[i].base_km) --i;
  const ExponentialLayer& layer = kExponentialLayers[i];
  return layer.density_kgm3 * std::exp(-(h_km - layer.base_km) / layer.scale_height_km);
}

std::shared_ptr<const Atmosphere> make_exponential_atmosphere() {
  static const auto instance = std::make_shared<const ExponentialAtmosphere>();
  return instance;
}

std::shared_ptr<const Atmosphere> make_harris_priester_atmosphere(int cos_exponent) {
  return std::make_shared<const HarrisPriesterAtmosphere>(cos_exponent);
}

std::shared_ptr<const ForceModel> make_drag(std::shared_ptr<const Atmosphere> atmosphere,
                                            double drag_m2kg) {
  if (!atmosphere) throw std::invalid_argument("make_drag: no atmosphere");
  if (!(drag_m2kg >= 0.0)) {
    throw std::invalid_argument("make_drag: drag_m2kg must be >= 0, got " +
                                std::to_string(drag_m2kg));
  }
  return std::make_shared<const Drag>(std::move(atmosphere), drag_m2kg);
}

}  // namespace argus::astro
