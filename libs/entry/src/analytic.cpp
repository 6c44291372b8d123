// Seed 000's analytic method: recurrent piecewise-constant steps in density.
//
// On a step M1, M2 (and with them A1, A2, B1, B2) are constant; theta^2 is linear in rho
// (eq. 4), V exponential in theta (eq. 5), eps linear in theta, and range, cross-range and time
// are integrals of polynomials in theta over theta^2 + A2 (eqs. 7-10), done here in closed form
// for any number of series terms l, k by polynomial division (quotient, log and atan parts: the
// coefficients C_in, C'_n, C''_n, D_in, ..., E_i of the seed, computed instead of tabulated).
//
// Cost (issue 8's bench): the three integrands of a step share their divisor theta^2 + A2, so
// the transcendental parts of the integrals (one atan or log, the log of the density ratio) and
// the monomial integrals are evaluated once per step for all three, and each integrand is built
// and divided once per step, even when it is integrated again to a load extremum inside the
// step. Each transcendental a step needs is evaluated once: the density at the step's end (its
// start is the previous step's end), the sine and cosine of theta at the step's end (the next
// step's start), of the course and latitude at its start, of the bank angle when it changes.
#include "argus/entry/analytic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace argus::entry {
namespace {

constexpr int kMaxTerms = 15;
constexpr std::size_t kMaxDegree = 2 * kMaxTerms + 1;
using Poly = std::array<double, kMaxDegree + 1>;

// Binomial coefficients C(m, i), m, i <= kMaxDegree (exact in double: below 2^53).
constexpr std::array<Poly, kMaxDegree + 1> kBinomials = [] {
  std::array<Poly, kMaxDegree + 1> c{};
  for (std::size_t m = 0; m <= kMaxDegree; ++m) {
    c[m][0] = 1.0;
    for (std::size_t i = 1; i <= m; ++i)
      c[m][i] = c[m][i - 1] * static_cast<double>(m - i + 1) / static_cast<double>(i);
  }
  return c;
}();

// (-1)^(m/2) C(m, i): the sign of eps^m's term in the cosine (even m) or sine (odd m) series
// times the binomial coefficient, both exact.
constexpr std::array<Poly, kMaxDegree + 1> kTrigSeriesNumerators = [] {
  std::array<Poly, kMaxDegree + 1> c = kBinomials;
  for (std::size_t m = 0; m <= kMaxDegree; ++m) {
    for (double& x : c[m]) x *= (m / 2) % 2 == 0 ? 1.0 : -1.0;
  }
  return c;
}();

// m!, each from (m - 2)! times (m - 1) m as the direct expansion of the series forms it.
constexpr Poly kSeriesFactorials = [] {
  Poly f{};
  f[0] = f[1] = 1.0;
  for (std::size_t m = 2; m <= kMaxDegree; ++m) f[m] = f[m - 2] * static_cast<double>((m - 1) * m);
  return f;
}();

// Zeroes the coefficients a polynomial of `degree` uses, with p[1] (the remainder's theta
// coefficient, read even for degree 0).
void clear_polynomial(Poly& p, std::size_t degree) {
  std::fill_n(p.begin(), std::min(degree + 2, p.size()), 0.0);
}

// Integral of d theta/(theta^2 + a2) from theta0 to theta1, theta not changing sign in between
// (the steps are split at theta = 0), and theta^2 + a2 = A1 rho not changing sign either.
double reciprocal_quadratic_integral(double a2, double theta0, double theta1) {
  const double d = theta1 - theta0;
  if (d == 0.0) return 0.0;
  const double theta_min_sq = std::min(theta0 * theta0, theta1 * theta1);
  if (std::abs(a2) < 1e-8 * theta_min_sq) {
    // |A2| << theta^2: 1/(theta^2 + a2) = sum (-a2)^m theta^(-2m-2), integrated term by term
    // (the atan and atanh forms lose their digits here).
    double sum = 0.0;
    double power = 1.0;
    for (int m = 0; m < 4; ++m) {
      const double e = -(2.0 * m + 1.0);
      sum += power * (std::pow(theta1, e) - std::pow(theta0, e)) / e;
      power *= -a2;
    }
    return sum;
  }
  if (a2 > 0.0) {
    // (1/a)(atan(theta1/a) - atan(theta0/a)), in one atan2 to keep the digits of a small step.
    const double a = std::sqrt(a2);
    return std::atan2(a * d, a2 + theta0 * theta1) / a;
  }
  // a2 < 0: (1/2a) ln|(theta - a)/(theta + a)|.
  const double a = std::sqrt(-a2);
  return (std::log1p(d / (theta0 - a)) - std::log1p(d / (theta0 + a))) / (2.0 * a);
}

// What every integrand of a step shares, from theta0 to theta1: int d theta/(theta^2 + a2),
// (1/2) ln((theta1^2 + a2)/(theta0^2 + a2)) and the monomial integrals int theta^n d theta.
struct IntegralBasis {
  double reciprocal = 0.0;
  double half_log = 0.0;
  std::array<double, kMaxDegree> power_difference{};  // [n] = theta1^(n+1) - theta0^(n+1)
};

// `half_log` is given by the caller (= (1/2) ln(rho1/rho0), which it knows without
// cancellation); monomials up to theta^(max_degree - 2), the highest a quotient can have.
void make_basis(double a2, double theta0, double theta1, double half_log, std::size_t max_degree,
                IntegralBasis& basis) {
  basis.reciprocal = reciprocal_quadratic_integral(a2, theta0, theta1);
  basis.half_log = half_log;
  double power0 = theta0, power1 = theta1;
  for (std::size_t n = 0; n + 2 <= max_degree; ++n) {
    basis.power_difference[n] = power1 - power0;
    power0 *= theta0;
    power1 *= theta1;
  }
}

// p = quotient * (theta^2 + a2) + r1 theta + r0 by synthetic division from the top, in place:
// afterwards p[0], p[1] hold r0, r1 and p[2 ..] the quotient's coefficients.
void divide_by_quadratic(Poly& p, std::size_t degree, double a2) {
  for (std::size_t i = degree; i >= 2; --i) p[i - 2] -= a2 * p[i];
}

// Integral of p(theta)/(theta^2 + a2) for p divided by divide_by_quadratic: the remainder's
// log and atan/atanh parts and the quotient's polynomial part (seed 000, the general J_n).
double integrate_divided(const Poly& p, std::size_t degree, const IntegralBasis& basis) {
  double sum = p[1] * basis.half_log + p[0] * basis.reciprocal;
  for (std::size_t i = 2; i <= degree; ++i) {
    sum += p[i] * basis.power_difference[i - 2] / static_cast<double>(i - 1);
  }
  return sum;
}

// Coefficients of sum_{n < terms} (-1)^n eps^(2n + odd)/(2n + odd)! with eps = b1 theta + b2:
// the Maclaurin series of cos(eps) (odd = 0, into cos_out) and sin(eps) (odd = 1, into sin_out),
// as polynomials in theta, each power of eps by the binomial theorem; returns the degree of the
// sine's (the cosine's is one less).
std::size_t trig_series_polynomials(int terms, double b1, double b2, Poly& cos_out, Poly& sin_out) {
  const auto degree = static_cast<std::size_t>(2 * terms - 1);
  // b1^i b2^(m-i) from tables of powers (std::pow per term costs more than the rest).
  Poly p1, p2;  // NOLINT(cppcoreguidelines-pro-type-member-init): entries 0..degree set here
  p1[0] = p2[0] = 1.0;
  for (std::size_t i = 1; i <= degree; ++i) {
    p1[i] = p1[i - 1] * b1;
    p2[i] = p2[i - 1] * b2;
  }
  // The terms of eps^m, m even into the cosine's polynomial and odd into the sine's, each
  // coefficient summed in increasing m.
  const auto add_terms = [&](Poly& out, std::size_t first_m) {
    clear_polynomial(out, degree - 1 + first_m);
    for (std::size_t m = first_m; m <= degree; m += 2) {
      const Poly& numerator = kTrigSeriesNumerators[m];
      const double factorial = kSeriesFactorials[m];
      for (std::size_t i = 0; i <= m; ++i) out[i] += numerator[i] * p1[i] * p2[m - i] / factorial;
    }
  };
  add_terms(cos_out, 0);
  add_terms(sin_out, 1);
  return degree;
}

// The time integrand's numerator, first * sum_{i < terms} q^i/i! (centre - theta)^i (eq. 10's
// series of the exponential), as a polynomial in theta by the binomial theorem.
std::size_t time_series_polynomial(int terms, double q, double centre, double first, Poly& out) {
  const auto degree = static_cast<std::size_t>(terms - 1);
  // centre^n; std::pow as the direct expansion takes it (a product of n factors differs from
  // it in the last bit, which the cancellation in theta^2 + A2 -> 0 can amplify).
  // (pow(x, 1) = x: glibc's pow is within 0.52 ulp.)
  Poly power;  // NOLINT(cppcoreguidelines-pro-type-member-init): entries 0..degree set here
  power[0] = 1.0;
  power[1] = centre;
  for (std::size_t n = 2; n <= degree; ++n) power[n] = std::pow(centre, static_cast<int>(n));
  clear_polynomial(out, degree);
  double term = first;
  for (std::size_t i = 0; i <= degree; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      out[j] += term * kBinomials[i][j] * power[i - j] * ((j % 2 == 0) ? 1.0 : -1.0);
    }
    term *= q / static_cast<double>(i + 1);
  }
  return degree;
}

struct StepConstants {
  double rho0, rho1;    // densities at the ends
  double beta;          // local exponential through them [1/m]
  double beta_eff;      // beta sin(theta0)/theta0 (see the step)
  double m1, m2;        // seed 000's M1, M2 at the step's start
  double a1, a2;        // eq. (4)
  double q;             // Cx S/(m beta A1) = 1/(Px beta A1), eq. (5)
  double b1, b2;        // eps = B1 theta + B2
  double range_factor;  // R/(r cos phi) on the step (1 for the seed's system (2))
  double cross_factor;  // R/r
};

// The step's three integrands (cos eps, sin eps and the time series), divided by theta^2 + A2.
struct StepIntegrands {
  Poly cos_series{}, sin_series{}, time_series{};
  std::size_t cos_degree = 0, sin_degree = 0, time_degree = 0, max_degree = 0;
};

// The integrands of eqs. (8), (9), (10) on a step with eps = b1 theta + b2, the time series
// first * sum_{i < time_terms} (q (centre - theta))^i/i!, divided by theta^2 + a2.
void build_step_integrands(int range_terms, int time_terms, double b1, double b2, double q,
                           double time_centre, double time_first, double a2, StepIntegrands& f) {
  f.sin_degree = trig_series_polynomials(range_terms, b1, b2, f.cos_series, f.sin_series);
  f.cos_degree = f.sin_degree - 1;
  f.time_degree = time_series_polynomial(time_terms, q, time_centre, time_first, f.time_series);
  f.max_degree = std::max(f.sin_degree, f.time_degree);
  divide_by_quadratic(f.cos_series, f.cos_degree, a2);
  divide_by_quadratic(f.sin_series, f.sin_degree, a2);
  divide_by_quadratic(f.time_series, f.time_degree, a2);
}

}  // namespace

namespace detail {
double rational_integral(const std::vector<double>& p, double a2, double theta0, double theta1) {
  if (p.empty() || p.size() > kMaxDegree + 1) {
    throw std::invalid_argument("rational_integral: degree out of range");
  }
  Poly poly{};
  std::copy(p.begin(), p.end(), poly.begin());
  const std::size_t degree = p.size() - 1;
  divide_by_quadratic(poly, degree, a2);
  IntegralBasis basis;
  const double half_log = 0.5 * std::log((theta1 * theta1 + a2) / (theta0 * theta0 + a2));
  make_basis(a2, theta0, theta1, half_log, degree, basis);
  return integrate_divided(poly, degree, basis);
}

StepSeriesIntegrals step_series_integrals(int range_terms, int time_terms, double b1, double b2,
                                          double q, double time_centre, double time_first,
                                          double a2, double theta0, double theta1) {
  if (range_terms < 1 || range_terms > kMaxTerms || time_terms < 1 || time_terms > kMaxTerms) {
    throw std::invalid_argument("step_series_integrals: l and k must be in 1..15");
  }
  StepIntegrands f;
  build_step_integrands(range_terms, time_terms, b1, b2, q, time_centre, time_first, a2, f);
  IntegralBasis basis;
  const double half_log = 0.5 * std::log((theta1 * theta1 + a2) / (theta0 * theta0 + a2));
  make_basis(a2, theta0, theta1, half_log, f.max_degree, basis);
  return {integrate_divided(f.cos_series, f.cos_degree, basis),
          integrate_divided(f.sin_series, f.sin_degree, basis),
          integrate_divided(f.time_series, f.time_degree, basis)};
}
}  // namespace detail

EntryResult analytic_entry(const EntryProblem& problem, const AnalyticSettings& settings) {
  if (!problem.atmosphere) throw std::invalid_argument("analytic_entry: no atmosphere");
  if (settings.range_terms < 1 || settings.range_terms > kMaxTerms || settings.time_terms < 1 ||
      settings.time_terms > kMaxTerms) {
    throw std::invalid_argument("analytic_entry: l and k must be in 1..15");
  }
  if (!(settings.step_m > 0.0)) throw std::invalid_argument("analytic_entry: dh must be > 0");
  const Planet& pl = problem.planet;
  const EntryAtmosphere& atm = *problem.atmosphere;
  const double px = problem.vehicle.ballistic_coefficient_kgm2;
  const double w = pl.rotation_radps;
  const bool refined = settings.refined_step_constants;

  EntryResult result;
  EntryState s = problem.initial;
  LiftSetting lift{};
  double cos_bank = 1.0, sin_bank = 0.0;
  auto set_lift = [&](const LiftSetting& setting) {
    lift = setting;
    cos_bank = std::cos(lift.bank_rad);
    sin_bank = std::sin(lift.bank_rad);
  };
  set_lift(problem.vehicle.initial);
  std::size_t next_switch = 0;
  bool descending = s.flight_path_rad <= 0.0;
  if (settings.keep_samples) result.samples.push_back(s);

  // aerodynamic_load_g (entry_model.cpp) at a state whose density `rho` is already known.
  auto record_load = [&](const EntryState& state, double rho) {
    const double drag_mps2 = rho * state.speed_mps * state.speed_mps / (2.0 * px);
    const double n =
        drag_mps2 * std::sqrt(1.0 + lift.lift_to_drag * lift.lift_to_drag) / pl.g0_mps2;
    if (n > result.peak_load_g) {
      result.peak_load_g = n;
      result.peak_load_altitude_m = state.altitude_m;
      result.peak_load_time_s = state.time_s;
      result.peak_load_speed_mps = state.speed_mps;
    }
  };
  auto note_load = [&](const EntryState& state) {
    record_load(state, atm.density_kgm3(state.altitude_m));
  };

  // The density at s.altitude_m, and sin, cos of s.flight_path_rad when the previous step has
  // them already.
  double rho_s = atm.density_kgm3(s.altitude_m);
  record_load(s, rho_s);
  bool theta_trig_known = false;
  double sin_theta_s = 0.0, cos_theta_s = 1.0;

  // Range, cross-range and time from theta0 to theta1 on a step (eqs. 8, 9, 10), with
  // half_log = (1/2) ln(rho(theta1)/rho0).
  IntegralBasis basis;
  auto integrate = [&](const EntryState& start, const StepConstants& c, const StepIntegrands& f,
                       double theta1, double half_log, EntryState& end) {
    make_basis(c.a2, start.flight_path_rad, theta1, half_log, f.max_degree, basis);
    const double j_cos = integrate_divided(f.cos_series, f.cos_degree, basis);
    const double j_sin = integrate_divided(f.sin_series, f.sin_degree, basis);
    // dL = -cos(eps) drho/(theta beta rho) = -(2/beta) cos(eps) dtheta/(theta^2 + A2).
    end.range_m = start.range_m - c.range_factor * 2.0 / c.beta_eff * j_cos;
    end.cross_range_m = start.cross_range_m - c.cross_factor * 2.0 / c.beta_eff * j_sin;
    // dt = -(2/(beta V0)) e^(q (theta0 - theta)) dtheta/(theta^2 + A2), the exponential to k
    // terms of its power series (eq. 10), see the step.
    const double j_time = integrate_divided(f.time_series, f.time_degree, basis);
    end.time_s = start.time_s - 2.0 / (c.beta_eff * start.speed_mps) * j_time;
  };

  StepIntegrands integrands;
  for (int step = 0; step < settings.max_steps; ++step) {
    // The step's target altitude: dh on, clipped to the end, the exit and an armed switch.
    const LiftSwitch* sw = next_switch < problem.vehicle.switches.size()
                               ? &problem.vehicle.switches[next_switch]
                               : nullptr;
    double h1 = 0.0;
    bool at_switch = false;
    if (descending) {
      h1 = std::max(s.altitude_m - settings.step_m, problem.end_altitude_m);
      if (sw && sw->trigger == SwitchTrigger::DescendingThrough && sw->altitude_m < s.altitude_m &&
          sw->altitude_m >= h1) {
        h1 = sw->altitude_m;
        at_switch = true;
      }
    } else {
      h1 = std::min(s.altitude_m + settings.step_m, problem.exit_altitude_m);
      if (sw && sw->trigger == SwitchTrigger::AscendingThrough && sw->altitude_m > s.altitude_m &&
          sw->altitude_m <= h1) {
        h1 = sw->altitude_m;
        at_switch = true;
      }
    }
    StepConstants c{};
    c.rho0 = rho_s;
    c.rho1 = atm.density_kgm3(h1);
    const double log_density_ratio = std::log(c.rho1 / c.rho0);
    c.beta = log_density_ratio / (s.altitude_m - h1);
    const double v0 = s.speed_mps;
    const double theta0 = s.flight_path_rad;
    const double eps0 = s.course_rad;
    const double r0 = pl.radius_m + s.altitude_m;
    const double g = pl.mu_m3s2 / (r0 * r0);
    const double phi = s.cross_range_m / pl.radius_m;
    const double cos_eps0 = std::cos(eps0);
    const double tan_phi = std::tan(phi);
    const double cos_phi = std::cos(phi);
    if (!theta_trig_known) {
      sin_theta_s = std::sin(theta0);
      cos_theta_s = std::cos(theta0);
    }
    const double rho_mean =
        refined && c.rho1 != c.rho0 ? (c.rho1 - c.rho0) / log_density_ratio : c.rho0;
    const double lift_coefficient = lift.lift_to_drag / (2.0 * px);  // Cy S/(2m)
    const double r_mid = pl.radius_m + 0.5 * (s.altitude_m + h1);
    // The parts of M1, M2, A1, A2 and the range factors that do not depend on the reference
    // theta and V, for both sets of constants (each product in the order the formulas below
    // would evaluate it, so that the values are the same).
    const double gravity_r0 = g * r0;
    const double centrifugal_r0 = w * w * r0 * r0;
    const double coriolis_r0 = 2.0 * w * r0 * cos_eps0;
    const double rho_mean_r0 = rho_mean * r0;
    const double cos_eps0_over_r0 = cos_eps0 / r0;
    const double two_w = 2.0 * w;
    const double centrifugal_cos_eps0 = w * w * r0 * cos_eps0;
    const double vertical_lift = lift_coefficient * cos_bank;
    const double theta0_sq = theta0 * theta0;
    const double r_mid_cos_phi = r_mid * cos_phi;
    auto set_constants = [&](double theta_ref, double sin_ref, double cos_ref, double v_ref) {
      // dt = -drho/(V sin(theta) rho beta): with theta/sin(theta) held constant on the step
      // (the seed's piecewise constancy of theta) every formula keeps its form with beta
      // replaced by beta sin(theta)/theta; the seed's system (3) is the factor 1.
      c.beta_eff = c.beta;
      if (refined && std::abs(theta_ref) > 1e-8) c.beta_eff = c.beta * sin_ref / theta_ref;
      // Seed 000, the functions M1 and M2 ("Используемые допущения"). They scale as 1/rho:
      // held at their value at the step's logarithmic-mean density (rho1 - rho0)/ln(rho1/rho0)
      // eq. (4) is exact at both ends of the step for that dependence; the seed takes the
      // start values (rho0).
      const double v_sq = v_ref * v_ref;
      c.m1 = (gravity_r0 / v_sq - 1.0 - centrifugal_r0 / v_sq - coriolis_r0 / v_ref) * cos_ref /
             rho_mean_r0;
      c.m2 = tan_phi * cos_ref / rho_mean *
             (cos_eps0_over_r0 + two_w / v_ref + centrifugal_cos_eps0 / v_sq);
      c.a1 = 2.0 / c.beta_eff * (c.m1 - vertical_lift);
      c.a2 = c.a1 * c.rho0 - theta0_sq;
      c.range_factor = refined ? pl.radius_m * cos_ref / r_mid_cos_phi : 1.0;
      c.cross_factor = refined ? pl.radius_m * cos_ref / r_mid : 1.0;
    };
    set_constants(theta0, sin_theta_s, cos_theta_s, v0);
    if (refined) {
      // Predictor-corrector: the constants again at the middle of the predicted step (theta
      // midway, V the geometric mean of its ends, eq. (5)).
      const double sq = theta0 * theta0 + c.a1 * (c.rho1 - c.rho0);
      const double theta1_predicted = sq <= 0.0 ? 0.0 : (descending ? -1.0 : 1.0) * std::sqrt(sq);
      const double v_mid =
          v0 * std::exp(0.5 * (theta1_predicted - theta0) / (px * c.beta_eff * c.a1));
      const double theta_mid = 0.5 * (theta0 + theta1_predicted);
      set_constants(theta_mid, std::sin(theta_mid), std::cos(theta_mid),
                    std::isfinite(v_mid) ? v_mid : v0);
    }

    // Eq. (4): theta^2 = theta0^2 + A1 (rho - rho0); zero inside the step means a turn.
    double rho_end = c.rho1;
    double theta_sq = theta0 * theta0 + c.a1 * (c.rho1 - c.rho0);
    bool turned = false;
    double h_end = h1;
    if (theta_sq <= 0.0) {
      turned = true;
      rho_end = c.rho0 - theta0 * theta0 / c.a1;
      theta_sq = 0.0;
      h_end = s.altitude_m - std::log(rho_end / c.rho0) / c.beta;
      at_switch = false;
    }
    double theta1 = turned ? 0.0 : (descending ? -1.0 : 1.0) * std::sqrt(theta_sq);
    if (refined && std::abs(theta1) > 0.5 * std::numbers::pi) {
      // Eq. (4) knows no vertical: theta^2 grows without bound at low speed. The refined step
      // holds the flight vertical (then A1 = 0: a drag-and-gravity fall at constant theta).
      theta1 = std::copysign(0.5 * std::numbers::pi, theta1);
    }
    EntryState e = s;
    e.altitude_m = h_end;
    e.flight_path_rad = theta1;
    const double sin_lift = lift_coefficient * sin_bank;
    bool theta1_trig_known = false;
    double sin_theta1 = 0.0, cos_theta1 = 1.0;
    if (std::abs(c.a1 * (rho_end - c.rho0)) <= 1e-7 * theta0 * theta0) {
      // A1 ~ 0 (gravity, centrifugal and lift terms in balance, or the gravity-free flat
      // limit): theta is constant on the step to 1e-7 and the closed forms of (4)-(10) lose
      // their digits to theta^2 + A2 -> 0. Their constant-theta limits: V exponential in rho,
      // eps, L, Lb linear in rho and ln(rho); the time integral -(1/(beta theta0)) int dln(rho)/V
      // by Simpson's rule in ln(rho).
      if (theta0 == 0.0) break;
      const double k_v = 1.0 / (2.0 * px * c.beta_eff * theta0);
      const double dlog = std::log(rho_end / c.rho0);
      const double rho_mid = std::sqrt(rho_end * c.rho0);
      e.speed_mps = v0 * std::exp((rho_end - c.rho0) * k_v);
      const double v_mid = v0 * std::exp((rho_mid - c.rho0) * k_v);
      e.course_rad = eps0 - (sin_lift - c.m2) * (rho_end - c.rho0) / (theta0 * c.beta_eff);
      e.range_m = s.range_m - c.range_factor * cos_eps0 * dlog / (theta0 * c.beta_eff);
      e.cross_range_m =
          s.cross_range_m - c.cross_factor * std::sin(eps0) * dlog / (theta0 * c.beta_eff);
      e.time_s = s.time_s -
                 dlog / (theta0 * c.beta_eff) * (1.0 / v0 + 4.0 / v_mid + 1.0 / e.speed_mps) / 6.0;
      // The load's maximum inside the step: rho V^2 peaks at rho = -theta0 Px beta.
      const double rho_peak = -theta0 * px * c.beta_eff;
      if (rho_peak > std::min(c.rho0, rho_end) && rho_peak < std::max(c.rho0, rho_end)) {
        EntryState m = s;
        m.speed_mps = v0 * std::exp((rho_peak - c.rho0) * k_v);
        m.altitude_m = s.altitude_m - std::log(rho_peak / c.rho0) / c.beta;
        note_load(m);
      }
    } else {
      c.q = 1.0 / (px * c.beta_eff * c.a1);
      c.b1 = -2.0 / (c.a1 * c.beta_eff) * (sin_lift - c.m2);
      c.b2 = eps0 - c.b1 * theta0;
      e.speed_mps = v0 * std::exp(c.q * (theta1 - theta0));  // eq. (5)
      e.course_rad = c.b1 * theta1 + c.b2;
      // The integrands of eqs. (8), (9), (10). The seed expands e^(-q theta) in the time
      // integral about theta = 0; the refined step expands about theta0, where the argument is
      // the step's change q (theta0 - theta) instead of q theta (which reaches 0.5-1 near
      // circular speed, where A1 is small).
      build_step_integrands(settings.range_terms, settings.time_terms, c.b1, c.b2, c.q,
                            refined ? theta0 : 0.0, refined ? 1.0 : std::exp(c.q * theta0), c.a2,
                            integrands);
      // (1/2) ln(rho_end/rho0): the step's log density ratio unless the step turned.
      integrate(s, c, integrands, theta1,
                turned ? 0.5 * std::log(rho_end / c.rho0) : 0.5 * log_density_ratio, e);
      if (refined) {
        // System (2) drops -g sin(theta) from dV/dt (aerodynamic force dominant); above ~70 km
        // and near the end of a descent it is not. Added over the step's time, with g and
        // sin(theta) at the step's middle (an operator splitting of the speed equation).
        sin_theta1 = std::sin(theta1);
        cos_theta1 = std::cos(theta1);
        theta1_trig_known = true;
        const double g_mid = pl.mu_m3s2 / (r_mid * r_mid);
        const double sin_mid = 0.5 * (sin_theta_s + sin_theta1);
        e.speed_mps -= g_mid * sin_mid * (e.time_s - s.time_s);
      }
      // The load's extremum inside the step: d/dtheta[(theta^2 + A2) e^(2 q theta)] = 0, i.e.
      // q theta^2 + theta + q A2 = 0.
      const double disc = 1.0 - 4.0 * c.q * c.q * c.a2;
      if (disc >= 0.0) {
        const double root_small = -2.0 * c.q * c.a2 / (1.0 + std::sqrt(disc));
        const double root_large = c.q != 0.0 ? (-1.0 - std::sqrt(disc)) / (2.0 * c.q) : 0.0;
        for (const double theta_m : {root_small, root_large}) {
          if (!(theta_m > std::min(theta0, theta1) && theta_m < std::max(theta0, theta1))) continue;
          const double rho_m = (theta_m * theta_m + c.a2) / c.a1;
          if (!(rho_m > 0.0)) continue;
          EntryState m = s;
          m.flight_path_rad = theta_m;
          m.speed_mps = v0 * std::exp(c.q * (theta_m - theta0));
          m.altitude_m = s.altitude_m - std::log(rho_m / c.rho0) / c.beta;
          integrate(s, c, integrands, theta_m, 0.5 * std::log(rho_m / c.rho0), m);
          note_load(m);
        }
      }
    }
    // Outside the method's domain (a vertical or reversed flight path, a speed driven to zero
    // by the gravity term at the bottom of a stalled skip): stop and report a failure.
    if (!std::isfinite(e.speed_mps) || !std::isfinite(e.time_s) || !(e.speed_mps > 0.0) ||
        std::abs(e.flight_path_rad) > 0.5 * std::numbers::pi || !(e.time_s >= s.time_s)) {
      break;
    }
    s = e;
    // The end of an untruncated step is at h1, where the density is rho1.
    rho_s = turned ? atm.density_kgm3(s.altitude_m) : c.rho1;
    theta_trig_known = theta1_trig_known;
    sin_theta_s = sin_theta1;
    cos_theta_s = cos_theta1;
    if (settings.keep_samples) result.samples.push_back(s);
    record_load(s, rho_s);
    if (turned) {
      if (descending && !result.ricochet) {
        result.ricochet = s;
        if (problem.stop_at_ricochet) {
          result.end = EntryEnd::Ricochet;
          result.final_state = s;
          return result;
        }
      }
      if (descending && sw && sw->trigger == SwitchTrigger::Ricochet) {
        set_lift(sw->after);
        ++next_switch;
      }
      descending = !descending;
      continue;
    }
    if (at_switch) {
      set_lift(sw->after);
      ++next_switch;
    }
    if (descending && s.altitude_m <= problem.end_altitude_m) {
      result.end = EntryEnd::EndAltitude;
      result.final_state = s;
      return result;
    }
    if (!descending && s.altitude_m >= problem.exit_altitude_m) {
      result.end = EntryEnd::AtmosphereExit;
      result.final_state = s;
      return result;
    }
  }
  result.end = EntryEnd::Failed;
  result.final_state = s;
  return result;
}

}  // namespace argus::entry
