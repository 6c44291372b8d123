// The numerical reference: seed 000's system (1), integrated by Gragg-Bulirsch-Stoer with
// event location.
#include "argus/entry/numeric.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "gbs.hpp"

namespace argus::entry {
namespace {

using State = detail::Vec<6>;
enum Index : std::size_t { kV = 0, kTheta, kEps, kH, kL, kLb };

EntryState to_entry_state(double t, const State& y) {
  return {t, y[kV], y[kTheta], y[kEps], y[kH], y[kL], y[kLb]};
}

// Seed 000, system (1).
struct System1 {
  const EntryProblem* problem;
  LiftSetting lift;

  State operator()(const State& y) const {
    const Planet& pl = problem->planet;
    const double v = y[kV];
    const double theta = y[kTheta];
    const double eps = y[kEps];
    const double r = pl.radius_m + y[kH];
    const double g = pl.mu_m3s2 / (r * r);
    const double phi = y[kLb] / pl.radius_m;
    const double w = pl.rotation_radps;
    const double rho = problem->atmosphere->density_kgm3(y[kH]);
    const double px = problem->vehicle.ballistic_coefficient_kgm2;
    const double st = std::sin(theta), ct = std::cos(theta);
    const double se = std::sin(eps), ce = std::cos(eps);
    const double sp = std::sin(phi), cp = std::cos(phi);
    const double lift_rate = rho * v * lift.lift_to_drag / (2.0 * px);  // rho V Cy S/(2m)
    State d{};
    d[kV] = -rho * v * v / (2.0 * px) - g * st - w * w * r * cp * (sp * se * ct - cp * st);
    d[kTheta] = lift_rate * std::cos(lift.bank_rad) - (g / v) * ct + (v / r) * ct +
                2.0 * w * cp * ce + (w * w * r / v) * cp * (sp * se * st + cp * ct);
    d[kEps] = lift_rate * std::sin(lift.bank_rad) / ct - (v / r) * ct * ce * std::tan(phi) -
              (2.0 * w / ct) * (ct * sp - se * st * cp) - (w * w * r / v) * sp * cp * ce / ct;
    d[kH] = v * st;
    d[kL] = v * (pl.radius_m / r) * ct * ce / cp;
    d[kLb] = v * (pl.radius_m / r) * ct * se;
    return d;
  }
};

enum class EventKind { End, Exit, Ricochet, PeakLoad, Switch };

struct Event {
  EventKind kind;
  // +1: fires when g goes from negative to positive; -1: positive to negative.
  int direction;
};

double event_value(const EntryProblem& p, EventKind kind, const LiftSwitch* next_switch,
                   const State& y, const State& dy) {
  switch (kind) {
    case EventKind::End:
      return y[kH] - p.end_altitude_m;
    case EventKind::Exit:
      return y[kH] - p.exit_altitude_m;
    case EventKind::Ricochet:
      return y[kTheta];
    case EventKind::PeakLoad:
      // d ln(rho V^2)/dt: zero at the load's extremum.
      return p.atmosphere->log_density_slope_per_m(y[kH]) * dy[kH] + 2.0 * dy[kV] / y[kV];
    case EventKind::Switch:
      if (next_switch->trigger == SwitchTrigger::Ricochet) return y[kTheta];
      return y[kH] - next_switch->altitude_m;
  }
  return 1.0;
}

bool crossed(double g0, double g1, int direction) {
  if (direction > 0) return g0 < 0.0 && g1 >= 0.0;
  return g0 > 0.0 && g1 <= 0.0;
}

}  // namespace

EntryResult integrate_entry(const EntryProblem& problem, const NumericSettings& settings) {
  if (!problem.atmosphere) throw std::invalid_argument("integrate_entry: no atmosphere");
  if (!(problem.vehicle.ballistic_coefficient_kgm2 > 0.0)) {
    throw std::invalid_argument("integrate_entry: ballistic coefficient must be > 0");
  }
  const detail::GbsStepper<6> stepper(settings.relative_tolerance, settings.absolute_tolerance);
  System1 f{&problem, problem.vehicle.initial};
  std::size_t next_switch = 0;

  EntryResult result;
  double t = problem.initial.time_s;
  State y = {problem.initial.speed_mps,  problem.initial.flight_path_rad,
             problem.initial.course_rad, problem.initial.altitude_m,
             problem.initial.range_m,    problem.initial.cross_range_m};
  if (settings.keep_samples) result.samples.push_back(to_entry_state(t, y));
  auto note_load = [&](double time_s, const State& state) {
    const EntryState s = to_entry_state(time_s, state);
    const double n = aerodynamic_load_g(problem, s, f.lift);
    if (n > result.peak_load_g) {
      result.peak_load_g = n;
      result.peak_load_altitude_m = s.altitude_m;
      result.peak_load_time_s = s.time_s;
      result.peak_load_speed_mps = s.speed_mps;
    }
  };
  note_load(t, y);

  std::vector<Event> events = {{EventKind::End, -1},
                               {EventKind::Exit, +1},
                               {EventKind::Ricochet, +1},
                               {EventKind::PeakLoad, -1},
                               {EventKind::Switch, 0}};
  auto switch_direction = [&]() {
    const LiftSwitch& s = problem.vehicle.switches[next_switch];
    return s.trigger == SwitchTrigger::DescendingThrough ? -1 : +1;
  };

  double h = std::min(settings.initial_step_s, settings.max_step_s);
  const double t_limit = t + settings.max_duration_s;
  State dy = f(y);
  for (long step = 0; step < settings.max_steps && t < t_limit; ++step) {
    State y1{};
    const double err = stepper.step(f, y, dy, h, y1);
    if (!(err <= 1.0) || !std::isfinite(y1[kV]) || y1[kV] <= 0.0) {
      h = std::isfinite(err) ? detail::GbsStepper<6>::next_step(h, err) : 0.25 * h;
      if (h < 1e-9) break;
      continue;
    }
    const State dy1 = f(y1);
    const LiftSwitch* sw = next_switch < problem.vehicle.switches.size()
                               ? &problem.vehicle.switches[next_switch]
                               : nullptr;
    // The earliest action event (end, exit, ricochet stop, switch) in this step, and every
    // record-only event (peak load, ricochet) before it.
    double first_tau = h;
    EventKind first_kind = EventKind::PeakLoad;
    bool have_action = false;
    struct Found {
      EventKind kind;
      double tau;
    };
    std::vector<Found> found;
    for (const Event& e : events) {
      if (e.kind == EventKind::Switch && sw == nullptr) continue;
      const int direction = e.kind == EventKind::Switch ? switch_direction() : e.direction;
      const double g0 = event_value(problem, e.kind, sw, y, dy);
      const double g1 = event_value(problem, e.kind, sw, y1, dy1);
      if (!crossed(g0, g1, direction)) continue;
      // Illinois regula falsi on tau in [0, h], the states from one extrapolated step of tau.
      double a = 0.0, b = h, ga = g0, gb = g1;
      int side = 0;
      for (int it = 0; it < 100 && b - a > 1e-11 * std::max(1.0, h); ++it) {
        double c = (a * gb - b * ga) / (gb - ga);
        if (!(c > a && c < b)) c = 0.5 * (a + b);
        State yc{};
        stepper.step(f, y, dy, c, yc);
        const double gc = event_value(problem, e.kind, sw, yc, f(yc));
        if ((gc < 0.0) == (ga < 0.0)) {
          a = c;
          ga = gc;
          if (side == -1) gb *= 0.5;
          side = -1;
        } else {
          b = c;
          gb = gc;
          if (side == +1) ga *= 0.5;
          side = +1;
        }
      }
      const double tau = b;
      found.push_back({e.kind, tau});
      const bool action = e.kind == EventKind::End || e.kind == EventKind::Exit ||
                          e.kind == EventKind::Switch ||
                          (e.kind == EventKind::Ricochet && problem.stop_at_ricochet);
      if (action && tau < first_tau) {
        first_tau = tau;
        first_kind = e.kind;
        have_action = true;
      }
    }
    for (const Found& fe : found) {
      if (have_action && fe.tau > first_tau) continue;
      if (fe.kind != EventKind::PeakLoad && fe.kind != EventKind::Ricochet) continue;
      State ye{};
      stepper.step(f, y, dy, fe.tau, ye);
      if (fe.kind == EventKind::PeakLoad) note_load(t + fe.tau, ye);
      if (fe.kind == EventKind::Ricochet && !result.ricochet) {
        result.ricochet = to_entry_state(t + fe.tau, ye);
      }
    }
    if (have_action) {
      State ye{};
      stepper.step(f, y, dy, first_tau, ye);
      t += first_tau;
      y = ye;
      if (first_kind == EventKind::End) y[kH] = problem.end_altitude_m;
      if (first_kind == EventKind::Exit) y[kH] = problem.exit_altitude_m;
      if (settings.keep_samples) result.samples.push_back(to_entry_state(t, y));
      note_load(t, y);
      if (first_kind == EventKind::Switch) {
        f.lift = sw->after;
        ++next_switch;
        note_load(t, y);
        dy = f(y);
        continue;
      }
      result.final_state = to_entry_state(t, y);
      result.end = first_kind == EventKind::End    ? EntryEnd::EndAltitude
                   : first_kind == EventKind::Exit ? EntryEnd::AtmosphereExit
                                                   : EntryEnd::Ricochet;
      return result;
    }
    t += h;
    y = y1;
    dy = dy1;
    if (settings.keep_samples) result.samples.push_back(to_entry_state(t, y));
    note_load(t, y);
    h = std::min(detail::GbsStepper<6>::next_step(h, err), settings.max_step_s);
  }
  result.final_state = to_entry_state(t, y);
  result.end = EntryEnd::Failed;
  return result;
}

}  // namespace argus::entry
