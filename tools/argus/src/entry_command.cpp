// `argus entry` (issue 8, seed 000): atmospheric entry trajectories, analytic and numeric.
//   ballistic --h0-km --dv-mps --nu-deg --px-kgm2 --hk-km --atmosphere nominal|min|max|us76|astro
//             --entry-interface-km --inclination-deg [--no-rotation] [--l --k --dh-km]
//             --method analytic|numeric|both [--json] [--plot F.svg]
//       a de-orbit impulse from a circular orbit, then a ballistic descent to hk (Table 1).
//   skip --v0-kms --px-kgm2 --ld --bank-deg --ha-km --beta-per-km --entry-interface-km
//        [--theta0-deg X] [...same trailing options]
//       a lifting skip entry that leaves the atmosphere into an orbit of apogee ha (Table 2);
//       theta0 is solved (with the numeric model when it runs) when not given.
// t and L count from the entry interface. --json prints {"numeric": {...}, "analytic": {...},
// "relative_difference": {...}}.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "argus/entry/analytic.hpp"
#include "argus/entry/numeric.hpp"
#include "argus/entry/scenarios.hpp"
#include "commands.hpp"

namespace argus::cli {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct CommonEntryOptions {
  double px_kgm2 = 250.0;
  double entry_interface_km = 120.0;
  bool no_rotation = false;
  int l = 3;
  int k = 3;
  double dh_km = 5.0;
  std::string method = "both";
  bool json = false;
  std::string plot_path;
};

struct BallisticOptions {
  CommonEntryOptions common;
  double h0_km = 300.0;
  double dv_mps = 150.0;
  double nu_deg = 180.0;
  double hk_km = 15.0;
  std::string atmosphere = "nominal";
  double inclination_deg = 0.0;
};

struct SkipOptions {
  CommonEntryOptions common;
  double v0_kms = 13.0;
  double ld = 0.5;
  double bank_deg = 30.0;
  double ha_km = 1000.0;
  double beta_per_km = 0.16;
  std::optional<double> theta0_deg;
};

double relative_difference(double analytic, double numeric) {
  return numeric != 0.0 ? (analytic - numeric) / numeric : 0.0;
}

entry::AnalyticSettings analytic_settings(const CommonEntryOptions& o) {
  entry::AnalyticSettings s;
  s.range_terms = o.l;
  s.time_terms = o.k;
  s.step_m = o.dh_km * 1e3;
  return s;
}

bool valid_common(const CommonEntryOptions& o) {
  if (o.method != "analytic" && o.method != "numeric" && o.method != "both") {
    spdlog::error("--method must be analytic, numeric or both");
    return false;
  }
  if (o.l < 1 || o.l > 15 || o.k < 1 || o.k > 15 || !(o.dh_km > 0.0) || !(o.px_kgm2 > 0.0)) {
    spdlog::error("--l and --k must be in 1..15, --dh-km and --px-kgm2 > 0");
    return false;
  }
  return true;
}

// --- SVG: altitude against speed and against range, numeric solid, analytic dashed ------

struct Series {
  std::vector<entry::EntryState> points;
  std::string colour;
  std::string dash;
  std::string label;
};

void write_panel(std::string& svg, double x0, double y0, double w, double h,
                 const std::vector<Series>& series, bool by_speed) {
  double x_max = 1e-9, y_max = 1e-9;
  for (const Series& s : series) {
    for (const entry::EntryState& p : s.points) {
      x_max = std::max(x_max, by_speed ? p.speed_mps * 1e-3 : p.range_m * 1e-3);
      y_max = std::max(y_max, p.altitude_m * 1e-3);
    }
  }
  x_max *= 1.05;
  y_max *= 1.05;
  svg += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", x0,
      y0, w, h);
  for (int i = 0; i <= 5; ++i) {
    const double fx = x0 + w * i / 5.0;
    const double fy = y0 + h - h * i / 5.0;
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" text-anchor=\"middle\">{:.4g}</text>\n",
        fx, y0 + h + 15, x_max * i / 5.0);
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" text-anchor=\"end\">{:.4g}</text>\n",
        x0 - 4, fy + 4, y_max * i / 5.0);
  }
  svg += fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"13\" text-anchor=\"middle\">{}</text>\n",
      x0 + w / 2, y0 + h + 32, by_speed ? "speed [km/s]" : "range L [km]");
  svg += fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"13\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 {:.1f} {:.1f})\">altitude [km]</text>\n",
      x0 - 40, y0 + h / 2, x0 - 40, y0 + h / 2);
  for (const Series& s : series) {
    std::string path;
    for (const entry::EntryState& p : s.points) {
      const double x = by_speed ? p.speed_mps * 1e-3 : p.range_m * 1e-3;
      path += fmt::format("{:.2f},{:.2f} ", x0 + w * x / x_max,
                          y0 + h - h * p.altitude_m * 1e-3 / y_max);
    }
    svg += fmt::format(
        "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\" stroke-dasharray=\"{}\" "
        "points=\"{}\"/>\n",
        s.colour, s.dash, path);
  }
}

bool write_plot(const std::string& path, const std::string& title,
                const std::vector<Series>& series) {
  const double width = 1000, height = 460;
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
      "viewBox=\"0 0 {} {}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{}\" y=\"22\" font-size=\"15\" text-anchor=\"middle\">{}</text>\n",
      width, height, width, height, width / 2, title);
  write_panel(svg, 70, 50, 400, 340, series, true);
  write_panel(svg, 570, 50, 400, 340, series, false);
  double legend_y = 440;
  double legend_x = 80;
  for (const Series& s : series) {
    svg += fmt::format(
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2\" "
        "stroke-dasharray=\"{}\"/><text x=\"{}\" y=\"{}\" font-size=\"12\">{}</text>\n",
        legend_x, legend_y, legend_x + 30, legend_y, s.colour, s.dash, legend_x + 36, legend_y + 4,
        s.label);
    legend_x += 260;
  }
  svg += "</svg>\n";
  std::ofstream out(path);
  if (!out) {
    spdlog::error("{}: cannot write", path);
    return false;
  }
  out << svg;
  return static_cast<bool>(out);
}

std::vector<Series> plot_series(const std::optional<entry::EntryResult>& numeric,
                                const std::optional<entry::EntryResult>& analytic) {
  std::vector<Series> series;
  if (numeric) series.push_back({numeric->samples, "#1f4e9c", "none", "numeric, system (1)"});
  if (analytic) series.push_back({analytic->samples, "#d2452b", "6 4", "analytic, seed 000"});
  return series;
}

// --- ballistic ---------------------------------------------------------------------------

nlohmann::json ballistic_json(const entry::EntryResult& r) {
  const entry::EntryState& f = r.final_state;
  return {{"end", std::string(entry::to_string(r.end))},
          {"t_k_s", f.time_s},
          {"v_k_kms", f.speed_mps * 1e-3},
          {"l_k_km", f.range_m * 1e-3},
          {"lb_k_km", f.cross_range_m * 1e-3},
          {"theta_k_deg", f.flight_path_rad / kDeg},
          {"n_max_g", r.peak_load_g},
          {"h_nmax_km", r.peak_load_altitude_m * 1e-3}};
}

int run_ballistic(const BallisticOptions& o) {
  if (!valid_common(o.common)) return kExitBadInput;
  const auto atmosphere = entry::atmosphere_by_name(o.atmosphere);
  if (!atmosphere) {
    spdlog::error("--atmosphere must be nominal, min, max, us76 or astro");
    return kExitBadInput;
  }
  entry::Planet planet;
  if (o.common.no_rotation) planet.rotation_radps = 0.0;
  entry::DeorbitScenario sc;
  sc.orbit_altitude_m = o.h0_km * 1e3;
  sc.dv_mps = o.dv_mps;
  sc.thrust_angle_rad = o.nu_deg * kDeg;
  sc.inclination_rad = o.inclination_deg * kDeg;
  sc.entry_interface_m = o.common.entry_interface_km * 1e3;
  if (!(o.hk_km < o.common.entry_interface_km) || !(o.h0_km > o.common.entry_interface_km)) {
    spdlog::error("need --hk-km < --entry-interface-km < --h0-km");
    return kExitBadInput;
  }
  const auto ei = entry::deorbit_entry_interface(sc, planet);
  if (!ei) {
    spdlog::error("the post-burn perigee stays above the entry interface: no entry");
    return kExitRuntimeFailure;
  }
  entry::EntryProblem problem;
  problem.planet = planet;
  problem.atmosphere = atmosphere;
  problem.vehicle.ballistic_coefficient_kgm2 = o.common.px_kgm2;
  problem.initial = ei->state;
  problem.end_altitude_m = o.hk_km * 1e3;
  problem.exit_altitude_m = sc.entry_interface_m + 1.0;
  std::optional<entry::EntryResult> numeric, analytic;
  if (o.common.method != "analytic") numeric = entry::integrate_entry(problem);
  if (o.common.method != "numeric") {
    analytic = entry::analytic_entry(problem, analytic_settings(o.common));
  }

  nlohmann::json j;
  j["entry_interface"] = {{"altitude_km", ei->state.altitude_m * 1e-3},
                          {"speed_kms", ei->state.speed_mps * 1e-3},
                          {"theta_deg", ei->state.flight_path_rad / kDeg},
                          {"course_deg", ei->state.course_rad / kDeg},
                          {"coast_s", ei->coast_s},
                          {"perigee_km", ei->perigee_altitude_m * 1e-3}};
  if (numeric) j["numeric"] = ballistic_json(*numeric);
  if (analytic) j["analytic"] = ballistic_json(*analytic);
  if (numeric && analytic) {
    const entry::EntryState& n = numeric->final_state;
    const entry::EntryState& a = analytic->final_state;
    j["relative_difference"] = {
        {"t_k", relative_difference(a.time_s, n.time_s)},
        {"v_k", relative_difference(a.speed_mps, n.speed_mps)},
        {"l_k", relative_difference(a.range_m, n.range_m)},
        {"n_max", relative_difference(analytic->peak_load_g, numeric->peak_load_g)},
        {"h_nmax",
         relative_difference(analytic->peak_load_altitude_m, numeric->peak_load_altitude_m)}};
  }
  if (o.common.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("entry interface %.1f km: V %.4f km/s, theta %.3f deg, %.0f s after the burn\n",
                ei->state.altitude_m * 1e-3, ei->state.speed_mps * 1e-3,
                ei->state.flight_path_rad / kDeg, ei->coast_s);
    std::printf("%-9s %10s %10s %11s %10s %10s %9s %9s\n", "method", "t_k [s]", "V_k [km/s]",
                "L_k [km]", "Lb_k [km]", "theta_k", "n_max [g]", "h_n [km]");
    for (const auto& [name, r] : {std::pair{"numeric", numeric}, std::pair{"analytic", analytic}}) {
      if (!r) continue;
      const entry::EntryState& f = r->final_state;
      std::printf("%-9s %10.2f %10.4f %11.2f %10.2f %10.3f %9.3f %9.2f\n", name, f.time_s,
                  f.speed_mps * 1e-3, f.range_m * 1e-3, f.cross_range_m * 1e-3,
                  f.flight_path_rad / kDeg, r->peak_load_g, r->peak_load_altitude_m * 1e-3);
    }
  }
  if (!o.common.plot_path.empty() &&
      !write_plot(o.common.plot_path,
                  fmt::format("Ballistic entry: h0 {} km, dV {} m/s, Px {} kg/m2", o.h0_km,
                              o.dv_mps, o.common.px_kgm2),
                  plot_series(numeric, analytic))) {
    return kExitRuntimeFailure;
  }
  const bool ok = (!numeric || numeric->end == entry::EntryEnd::EndAltitude) &&
                  (!analytic || analytic->end == entry::EntryEnd::EndAltitude);
  return ok ? kExitOk : kExitRuntimeFailure;
}

// --- skip ----------------------------------------------------------------------------

nlohmann::json skip_json(const entry::EntryResult& r, double theta0_rad,
                         const entry::Planet& planet) {
  nlohmann::json j = {{"end", std::string(entry::to_string(r.end))},
                      {"theta0_deg", theta0_rad / kDeg},
                      {"n_max_g", r.peak_load_g},
                      {"h_nmax_km", r.peak_load_altitude_m * 1e-3}};
  if (r.ricochet) {
    j["v_star_kms"] = r.ricochet->speed_mps * 1e-3;
    j["h_star_km"] = r.ricochet->altitude_m * 1e-3;
    j["eps_star_deg"] = r.ricochet->course_rad / kDeg;
    j["l_star_km"] = r.ricochet->range_m * 1e-3;
    j["lb_star_km"] = r.ricochet->cross_range_m * 1e-3;
    j["t_star_s"] = r.ricochet->time_s;
  }
  if (r.end == entry::EntryEnd::AtmosphereExit) {
    j["v_exit_kms"] = r.final_state.speed_mps * 1e-3;
    j["eps_exit_deg"] = r.final_state.course_rad / kDeg;
    j["t_exit_s"] = r.final_state.time_s;
    const double apogee = entry::apogee_altitude_after_exit(r.final_state, planet);
    j["apogee_km"] = std::isfinite(apogee) ? nlohmann::json(apogee * 1e-3) : nlohmann::json();
  }
  return j;
}

int run_skip(const SkipOptions& o) {
  if (!valid_common(o.common)) return kExitBadInput;
  if (!(o.v0_kms > 0.0) || !(o.beta_per_km > 0.0) || !(o.ha_km > 0.0)) {
    spdlog::error("--v0-kms, --beta-per-km and --ha-km must be > 0");
    return kExitBadInput;
  }
  entry::EntryProblem problem;
  if (o.common.no_rotation) problem.planet.rotation_radps = 0.0;
  problem.atmosphere = entry::seed_atmosphere_with_beta(o.beta_per_km);
  problem.vehicle.ballistic_coefficient_kgm2 = o.common.px_kgm2;
  problem.vehicle.initial = {o.bank_deg * kDeg, o.ld};
  problem.initial.speed_mps = o.v0_kms * 1e3;
  problem.initial.altitude_m = o.common.entry_interface_km * 1e3;
  problem.exit_altitude_m = problem.initial.altitude_m;
  problem.end_altitude_m = 0.0;
  const entry::AnalyticSettings as = analytic_settings(o.common);
  const entry::TrajectoryModel numeric_model = [](const entry::EntryProblem& p) {
    entry::NumericSettings s;
    s.keep_samples = false;
    return entry::integrate_entry(p, s);
  };
  const entry::TrajectoryModel analytic_model = [as](const entry::EntryProblem& p) {
    entry::AnalyticSettings s = as;
    s.keep_samples = false;
    return entry::analytic_entry(p, s);
  };
  const bool use_numeric = o.common.method != "analytic";
  const bool use_analytic = o.common.method != "numeric";
  double theta0 = 0.0;
  std::optional<double> analytic_own_theta0;
  if (o.theta0_deg) {
    theta0 = *o.theta0_deg * kDeg;
  } else {
    const entry::SkipSolution sol = entry::solve_skip_entry_angle(
        problem, o.ha_km * 1e3, use_numeric ? numeric_model : analytic_model);
    if (!sol.converged) {
      spdlog::error("no entry angle in [-30, -0.5] deg leads to an apogee of {} km", o.ha_km);
      return kExitRuntimeFailure;
    }
    theta0 = sol.theta0_rad;
    if (use_numeric && use_analytic) {
      const entry::SkipSolution own =
          entry::solve_skip_entry_angle(problem, o.ha_km * 1e3, analytic_model);
      if (own.converged) analytic_own_theta0 = own.theta0_rad;
    }
  }
  problem.initial.flight_path_rad = theta0;
  std::optional<entry::EntryResult> numeric, analytic;
  if (use_numeric) numeric = entry::integrate_entry(problem);
  if (use_analytic) analytic = entry::analytic_entry(problem, as);
  nlohmann::json j;
  if (numeric) j["numeric"] = skip_json(*numeric, theta0, problem.planet);
  if (analytic) {
    j["analytic"] = skip_json(*analytic, theta0, problem.planet);
    if (analytic_own_theta0) j["analytic"]["theta0_solved_deg"] = *analytic_own_theta0 / kDeg;
  }
  if (numeric && analytic && numeric->ricochet && analytic->ricochet) {
    const entry::EntryState& n = *numeric->ricochet;
    const entry::EntryState& a = *analytic->ricochet;
    j["relative_difference"] = {{"v_star", relative_difference(a.speed_mps, n.speed_mps)},
                                {"h_star", relative_difference(a.altitude_m, n.altitude_m)},
                                {"eps_star", relative_difference(a.course_rad, n.course_rad)},
                                {"l_star", relative_difference(a.range_m, n.range_m)},
                                {"lb_star", relative_difference(a.cross_range_m, n.cross_range_m)}};
    if (analytic_own_theta0) {
      j["relative_difference"]["theta0"] = relative_difference(*analytic_own_theta0, theta0);
    }
  }
  if (o.common.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("theta0 %.3f deg%s\n", theta0 / kDeg, o.theta0_deg ? "" : " (solved)");
    std::printf("%-9s %9s %9s %9s %10s %10s %10s %10s\n", "method", "V* [km/s]", "h* [km]",
                "eps* [deg]", "L* [km]", "Lb* [km]", "V_exit", "apogee[km]");
    for (const auto& [name, r] : {std::pair{"numeric", numeric}, std::pair{"analytic", analytic}}) {
      if (!r || !r->ricochet) continue;
      const entry::EntryState& s = *r->ricochet;
      const double apogee = r->end == entry::EntryEnd::AtmosphereExit
                                ? entry::apogee_altitude_after_exit(r->final_state, problem.planet)
                                : std::nan("");
      std::printf("%-9s %9.4f %9.3f %10.3f %10.2f %10.2f %10.4f %10.1f\n", name, s.speed_mps * 1e-3,
                  s.altitude_m * 1e-3, s.course_rad / kDeg, s.range_m * 1e-3,
                  s.cross_range_m * 1e-3, r->final_state.speed_mps * 1e-3, apogee * 1e-3);
    }
  }
  if (!o.common.plot_path.empty() &&
      !write_plot(o.common.plot_path,
                  fmt::format("Skip entry: V0 {} km/s, K {}, bank {} deg, theta0 {:.3f} deg",
                              o.v0_kms, o.ld, o.bank_deg, theta0 / kDeg),
                  plot_series(numeric, analytic))) {
    return kExitRuntimeFailure;
  }
  return kExitOk;
}

void add_common_options(CLI::App* cmd, CommonEntryOptions& o) {
  cmd->add_option("--px-kgm2", o.px_kgm2, "Ballistic loading Px = m/(Cx S) [kg/m^2]")
      ->capture_default_str();
  cmd->add_option("--entry-interface-km", o.entry_interface_km,
                  "Altitude where t and L start counting (and the atmosphere's exit) [km]")
      ->capture_default_str();
  cmd->add_flag("--no-rotation", o.no_rotation, "A non-rotating planet (omega = 0)");
  cmd->add_option("--l", o.l, "Terms of the cos/sin series of the range (analytic)")
      ->capture_default_str();
  cmd->add_option("--k", o.k, "Terms of the exponential series of the time (analytic)")
      ->capture_default_str();
  cmd->add_option("--dh-km", o.dh_km, "Altitude step of the analytic method [km]")
      ->capture_default_str();
  cmd->add_option("--method", o.method, "analytic, numeric or both")->capture_default_str();
  cmd->add_flag("--json", o.json, "Print JSON instead of a table");
  cmd->add_option("--plot", o.plot_path, "Write an SVG of altitude against speed and range");
}

}  // namespace

void add_entry_command(CLI::App& root, int& exit_code) {
  auto* cmd = root.add_subcommand(
      "entry",
      "Atmospheric entry (seed 000): de-orbit descents and skip entries, analytic "
      "and numeric");
  cmd->require_subcommand(1);

  auto b = std::make_shared<BallisticOptions>();
  auto* ballistic = cmd->add_subcommand(
      "ballistic", "Ballistic descent after a de-orbit impulse from a circular orbit");
  ballistic->add_option("--h0-km", b->h0_km, "Circular orbit altitude [km]")->capture_default_str();
  ballistic->add_option("--dv-mps", b->dv_mps, "De-orbit impulse [m/s]")->capture_default_str();
  ballistic->add_option("--nu-deg", b->nu_deg, "Angle between velocity and thrust [deg]")
      ->capture_default_str();
  ballistic->add_option("--hk-km", b->hk_km, "End altitude [km]")->capture_default_str();
  ballistic->add_option("--atmosphere", b->atmosphere, "nominal, min, max, us76 or astro")
      ->capture_default_str();
  ballistic->add_option("--inclination-deg", b->inclination_deg, "Orbit inclination [deg]")
      ->capture_default_str();
  add_common_options(ballistic, b->common);
  ballistic->callback([b, &exit_code] { exit_code = run_ballistic(*b); });

  auto s = std::make_shared<SkipOptions>();
  s->common.px_kgm2 = 300.0;
  auto* skip = cmd->add_subcommand(
      "skip", "Skip entry from an interplanetary trajectory into an orbit of apogee ha");
  skip->add_option("--v0-kms", s->v0_kms, "Entry speed [km/s]")->capture_default_str();
  skip->add_option("--ld", s->ld, "Lift-to-drag ratio K")->capture_default_str();
  skip->add_option("--bank-deg", s->bank_deg, "Bank angle [deg]")->capture_default_str();
  skip->add_option("--ha-km", s->ha_km, "Target apogee altitude [km]")->capture_default_str();
  skip->add_option("--beta-per-km", s->beta_per_km,
                   "Exponential atmosphere's beta (rho0 = 1.23 kg/m^3) [1/km]")
      ->capture_default_str();
  skip->add_option("--theta0-deg", s->theta0_deg, "Entry angle; solved for ha when absent");
  add_common_options(skip, s->common);
  skip->callback([s, &exit_code] { exit_code = run_skip(*s); });
}

}  // namespace argus::cli
