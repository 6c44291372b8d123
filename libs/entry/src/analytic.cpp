// Seed 000's analytic method: recurrent piecewise-constant steps in density.
//
// On a step M1, M2 (and with them A1, A2, B1, B2) are constant; theta^2 is linear in rho
// (eq. 4), V exponential in theta (eq. 5), eps linear in theta, and range, cross-range and time
// are integrals of polynomials in theta over theta^2 + A2 (eqs. 7-10), done here in closed form
// for any number of series terms l, k by polynomial division (quotient, log and atan parts: the
// coefficients C_in, C'_n, C''_n, D_in, ..., E_i of the seed, computed instead of tabulated).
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

// Integral of p(theta)/(theta^2 + a2) from theta0 to theta1 for p of degree `degree`;
// `half_log` = (1/2) ln((theta1^2 + a2)/(theta0^2 + a2)) given by the caller (= (1/2)
// ln(rho1/rho0), which it knows without cancellation).
double rational_integral_impl(Poly p, std::size_t degree, double a2, double theta0, double theta1,
                              double half_log) {
  // p = quotient * (theta^2 + a2) + r1 theta + r0 (synthetic division from the top).
  Poly quotient{};
  for (std::size_t i = degree; i >= 2; --i) {
    quotient[i - 2] = p[i];
    p[i - 2] -= a2 * p[i];
  }
  double sum = p[1] * half_log + p[0] * reciprocal_quadratic_integral(a2, theta0, theta1);
  if (degree >= 2) {
    double pow0 = theta0, pow1 = theta1;
    for (std::size_t i = 0; i + 2 <= degree; ++i) {
      sum += quotient[i] * (pow1 - pow0) / static_cast<double>(i + 1);
      pow0 *= theta0;
      pow1 *= theta1;
    }
  }
  return sum;
}

// Coefficients of sum_{n < terms} (-1)^n eps^(2n + odd)/(2n + odd)! with eps = b1 theta + b2:
// the Maclaurin series of cos(eps) (odd = 0) or sin(eps) (odd = 1), as a polynomial in theta.
std::size_t trig_series_polynomial(int terms, int odd, double b1, double b2, Poly& out) {
  out.fill(0.0);
  std::size_t degree = 0;
  double factorial = 1.0;  // (2n + odd)!
  if (odd == 1) factorial = 1.0;
  for (int n = 0; n < terms; ++n) {
    const int m = 2 * n + odd;
    if (n > 0) factorial *= static_cast<double>((m - 1) * m);
    const double sign = (n % 2 == 0) ? 1.0 : -1.0;
    // (b1 theta + b2)^m by the binomial theorem.
    // b1^i b2^(m-i) from a table of powers (std::pow per term costs more than the rest).
    std::array<double, kMaxDegree + 1> p1{}, p2{};
    p1[0] = p2[0] = 1.0;
    for (int i = 1; i <= m; ++i) {
      p1[static_cast<std::size_t>(i)] = p1[static_cast<std::size_t>(i - 1)] * b1;
      p2[static_cast<std::size_t>(i)] = p2[static_cast<std::size_t>(i - 1)] * b2;
    }
    double binomial = 1.0;
    for (int i = 0; i <= m; ++i) {
      if (i > 0) binomial = binomial * static_cast<double>(m - i + 1) / static_cast<double>(i);
      out[static_cast<std::size_t>(i)] += sign * binomial * p1[static_cast<std::size_t>(i)] *
                                          p2[static_cast<std::size_t>(m - i)] / factorial;
    }
    degree = static_cast<std::size_t>(m);
  }
  return degree;
}

struct StepResult {
  EntryState end;
  bool turned = false;  // theta reached 0 inside the step: the branch flips
};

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

}  // namespace

namespace detail {
double rational_integral(const std::vector<double>& p, double a2, double theta0, double theta1) {
  if (p.empty() || p.size() > kMaxDegree + 1) {
    throw std::invalid_argument("rational_integral: degree out of range");
  }
  Poly poly{};
  std::copy(p.begin(), p.end(), poly.begin());
  const double half_log = 0.5 * std::log((theta1 * theta1 + a2) / (theta0 * theta0 + a2));
  return rational_integral_impl(poly, p.size() - 1, a2, theta0, theta1, half_log);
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

  EntryResult result;
  EntryState s = problem.initial;
  LiftSetting lift = problem.vehicle.initial;
  std::size_t next_switch = 0;
  bool descending = s.flight_path_rad <= 0.0;
  if (settings.keep_samples) result.samples.push_back(s);

  auto note_load = [&](const EntryState& state) {
    const double n = aerodynamic_load_g(problem, state, lift);
    if (n > result.peak_load_g) {
      result.peak_load_g = n;
      result.peak_load_altitude_m = state.altitude_m;
      result.peak_load_time_s = state.time_s;
      result.peak_load_speed_mps = state.speed_mps;
    }
  };
  note_load(s);

  // Range, cross-range and time from theta0 to theta1 on a step (eqs. 8, 9, 10).
  auto integrate = [&](const EntryState& start, const StepConstants& c, double theta1, double rho1,
                       EntryState& end) {
    const double theta0 = start.flight_path_rad;
    const double half_log = 0.5 * std::log(rho1 / c.rho0);
    Poly poly{};
    const std::size_t cos_degree =
        trig_series_polynomial(settings.range_terms, 0, c.b1, c.b2, poly);
    const double j_cos = rational_integral_impl(poly, cos_degree, c.a2, theta0, theta1, half_log);
    const std::size_t sin_degree =
        trig_series_polynomial(settings.range_terms, 1, c.b1, c.b2, poly);
    const double j_sin = rational_integral_impl(poly, sin_degree, c.a2, theta0, theta1, half_log);
    // dL = -cos(eps) drho/(theta beta rho) = -(2/beta) cos(eps) dtheta/(theta^2 + A2).
    end.range_m = start.range_m - c.range_factor * 2.0 / c.beta_eff * j_cos;
    end.cross_range_m = start.cross_range_m - c.cross_factor * 2.0 / c.beta_eff * j_sin;
    // dt = -(2/(beta V0)) e^(q (theta0 - theta)) dtheta/(theta^2 + A2), the exponential to k
    // terms of its power series (eq. 10). The seed expands e^(-q theta) about theta = 0; the
    // refined step expands about theta0, where the argument is the step's change q (theta0 -
    // theta) instead of q theta (which reaches 0.5-1 near circular speed, where A1 is small).
    poly.fill(0.0);
    const double centre = settings.refined_step_constants ? theta0 : 0.0;
    double term = settings.refined_step_constants ? 1.0 : std::exp(c.q * theta0);
    for (int i = 0; i < settings.time_terms; ++i) {
      // term * (centre - theta)^i, i.e. term * sum_j C(i, j) centre^(i-j) (-theta)^j.
      double binomial = 1.0;
      for (int j = 0; j <= i; ++j) {
        if (j > 0) binomial = binomial * static_cast<double>(i - j + 1) / static_cast<double>(j);
        poly[static_cast<std::size_t>(j)] +=
            term * binomial * std::pow(centre, i - j) * ((j % 2 == 0) ? 1.0 : -1.0);
      }
      term *= c.q / static_cast<double>(i + 1);
    }
    const double j_time = rational_integral_impl(
        poly, static_cast<std::size_t>(settings.time_terms - 1), c.a2, theta0, theta1, half_log);
    end.time_s = start.time_s - 2.0 / (c.beta_eff * start.speed_mps) * j_time;
  };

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
    c.rho0 = atm.density_kgm3(s.altitude_m);
    c.rho1 = atm.density_kgm3(h1);
    c.beta = std::log(c.rho1 / c.rho0) / (s.altitude_m - h1);
    const double v0 = s.speed_mps;
    const double theta0 = s.flight_path_rad;
    const double eps0 = s.course_rad;
    const double r0 = pl.radius_m + s.altitude_m;
    const double g = pl.mu_m3s2 / (r0 * r0);
    const double phi = s.cross_range_m / pl.radius_m;
    const double rho_mean = settings.refined_step_constants && c.rho1 != c.rho0
                                ? (c.rho1 - c.rho0) / std::log(c.rho1 / c.rho0)
                                : c.rho0;
    const double lift_coefficient = lift.lift_to_drag / (2.0 * px);  // Cy S/(2m)
    const double r_mid = pl.radius_m + 0.5 * (s.altitude_m + h1);
    auto set_constants = [&](double theta_ref, double v_ref) {
      // dt = -drho/(V sin(theta) rho beta): with theta/sin(theta) held constant on the step
      // (the seed's piecewise constancy of theta) every formula keeps its form with beta
      // replaced by beta sin(theta)/theta; the seed's system (3) is the factor 1.
      c.beta_eff = c.beta;
      if (settings.refined_step_constants && std::abs(theta_ref) > 1e-8) {
        c.beta_eff = c.beta * std::sin(theta_ref) / theta_ref;
      }
      // Seed 000, the functions M1 and M2 ("Используемые допущения"). They scale as 1/rho:
      // held at their value at the step's logarithmic-mean density (rho1 - rho0)/ln(rho1/rho0)
      // eq. (4) is exact at both ends of the step for that dependence; the seed takes the
      // start values (rho0).
      c.m1 = (g * r0 / (v_ref * v_ref) - 1.0 - w * w * r0 * r0 / (v_ref * v_ref) -
              2.0 * w * r0 * std::cos(eps0) / v_ref) *
             std::cos(theta_ref) / (rho_mean * r0);
      c.m2 =
          std::tan(phi) * std::cos(theta_ref) / rho_mean *
          (std::cos(eps0) / r0 + 2.0 * w / v_ref + w * w * r0 * std::cos(eps0) / (v_ref * v_ref));
      c.a1 = 2.0 / c.beta_eff * (c.m1 - lift_coefficient * std::cos(lift.bank_rad));
      c.a2 = c.a1 * c.rho0 - theta0 * theta0;
      c.range_factor = settings.refined_step_constants
                           ? pl.radius_m * std::cos(theta_ref) / (r_mid * std::cos(phi))
                           : 1.0;
      c.cross_factor =
          settings.refined_step_constants ? pl.radius_m * std::cos(theta_ref) / r_mid : 1.0;
    };
    set_constants(theta0, v0);
    if (settings.refined_step_constants) {
      // Predictor-corrector: the constants again at the middle of the predicted step (theta
      // midway, V the geometric mean of its ends, eq. (5)).
      const double sq = theta0 * theta0 + c.a1 * (c.rho1 - c.rho0);
      const double theta1_predicted = sq <= 0.0 ? 0.0 : (descending ? -1.0 : 1.0) * std::sqrt(sq);
      const double v_mid =
          v0 * std::exp(0.5 * (theta1_predicted - theta0) / (px * c.beta_eff * c.a1));
      set_constants(0.5 * (theta0 + theta1_predicted), std::isfinite(v_mid) ? v_mid : v0);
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
    if (settings.refined_step_constants && std::abs(theta1) > 0.5 * std::numbers::pi) {
      // Eq. (4) knows no vertical: theta^2 grows without bound at low speed. The refined step
      // holds the flight vertical (then A1 = 0: a drag-and-gravity fall at constant theta).
      theta1 = std::copysign(0.5 * std::numbers::pi, theta1);
    }
    EntryState e = s;
    e.altitude_m = h_end;
    e.flight_path_rad = theta1;
    const double sin_lift = lift_coefficient * std::sin(lift.bank_rad);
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
      e.range_m = s.range_m - c.range_factor * std::cos(eps0) * dlog / (theta0 * c.beta_eff);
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
      integrate(s, c, theta1, rho_end, e);
      if (settings.refined_step_constants) {
        // System (2) drops -g sin(theta) from dV/dt (aerodynamic force dominant); above ~70 km
        // and near the end of a descent it is not. Added over the step's time, with g and
        // sin(theta) at the step's middle (an operator splitting of the speed equation).
        const double g_mid = pl.mu_m3s2 / (r_mid * r_mid);
        const double sin_mid = 0.5 * (std::sin(theta0) + std::sin(theta1));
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
          integrate(s, c, theta_m, rho_m, m);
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
    if (settings.keep_samples) result.samples.push_back(s);
    note_load(s);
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
        lift = sw->after;
        ++next_switch;
      }
      descending = !descending;
      continue;
    }
    if (at_switch) {
      lift = sw->after;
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
