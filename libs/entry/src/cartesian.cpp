// The inertial Cartesian cross-check of the numerical reference, through libs/astro's
// Propagator (DOP853) and a force model of the same physics.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "argus/astro/force_model.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/entry/numeric.hpp"

namespace argus::entry {
namespace {

// Central gravity, drag and lift on a body in an atmosphere co-rotating with the planet about
// the inertial z axis. Lift is perpendicular to the relative velocity, in the vertical plane
// at zero bank, rotated about the relative velocity by the bank angle toward the left of the
// motion (positive bank raises the course eps, seed 000's sign in system (1)).
class EntryForces final : public astro::ForceModel {
 public:
  EntryForces(const EntryProblem& problem, LiftSetting lift) : problem_(problem), lift_(lift) {}
  std::string_view name() const override { return "entry"; }
  Eigen::Vector3d acceleration(astro::Epoch /*t*/, const Eigen::Vector3d& r,
                               const Eigen::Vector3d& v) const override {
    const Planet& pl = problem_.planet;
    const double rn = r.norm();
    Eigen::Vector3d a = -pl.mu_m3s2 / (rn * rn * rn) * r;
    const Eigen::Vector3d omega(0.0, 0.0, pl.rotation_radps);
    const Eigen::Vector3d v_rel = v - omega.cross(r);
    const double speed = v_rel.norm();
    const double rho = problem_.atmosphere->density_kgm3(rn - pl.radius_m);
    const double drag = rho * speed * speed / (2.0 * problem_.vehicle.ballistic_coefficient_kgm2);
    const Eigen::Vector3d along = v_rel / speed;
    const Eigen::Vector3d up = r / rn;
    const Eigen::Vector3d lift_plane = (up - up.dot(along) * along).normalized();
    const Eigen::Vector3d left = lift_plane.cross(along);
    a += -drag * along +
         lift_.lift_to_drag * drag *
             (std::cos(lift_.bank_rad) * lift_plane + std::sin(lift_.bank_rad) * left);
    return a;
  }

 private:
  const EntryProblem& problem_;
  LiftSetting lift_;
};

struct LocalFrame {
  Eigen::Vector3d east, north, up;
};
LocalFrame local_frame(double lon, double lat) {
  return {{-std::sin(lon), std::cos(lon), 0.0},
          {-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat)},
          {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)}};
}

}  // namespace

EntryResult integrate_entry_cartesian(const EntryProblem& problem) {
  if (!problem.atmosphere) throw std::invalid_argument("integrate_entry_cartesian: no atmosphere");
  const Planet& pl = problem.planet;
  const EntryState& s0 = problem.initial;
  const double lon0 = s0.range_m / pl.radius_m;
  const double lat0 = s0.cross_range_m / pl.radius_m;
  const LocalFrame f0 = local_frame(lon0, lat0);
  const Eigen::Vector3d omega(0.0, 0.0, pl.rotation_radps);
  const double ct = std::cos(s0.flight_path_rad);
  astro::CartesianState state;
  state.epoch = astro::Epoch::from_tai_ns(0);
  state.position_m = (pl.radius_m + s0.altitude_m) * f0.up;
  state.velocity_mps = s0.speed_mps * (ct * std::cos(s0.course_rad) * f0.east +
                                       ct * std::sin(s0.course_rad) * f0.north +
                                       std::sin(s0.flight_path_rad) * f0.up) +
                       omega.cross(state.position_m);
  const astro::Epoch start = state.epoch;

  astro::IntegratorSettings integrator;
  integrator.relative_tolerance = 1e-13;
  integrator.absolute_tolerance = 1e-8;
  integrator.initial_step_s = 0.5;
  integrator.max_step_s = 10.0;

  const double radius_m = pl.radius_m;
  auto altitude_detector = [radius_m](std::string name, double altitude_m,
                                      astro::EventDirection direction) {
    return astro::EventDetector{std::move(name),
                                [radius_m, altitude_m](const astro::CartesianState& x) {
                                  return x.position_m.norm() - radius_m - altitude_m;
                                },
                                direction, true};
  };
  LiftSetting lift = problem.vehicle.initial;
  std::size_t next_switch = 0;
  EntryResult result;
  bool done = false;
  for (int segment = 0; segment < 64 && !done; ++segment) {
    astro::Propagator propagator(std::make_shared<EntryForces>(problem, lift), integrator);
    std::vector<astro::EventDetector> detectors = {
        altitude_detector("end", problem.end_altitude_m, astro::EventDirection::Decreasing),
        altitude_detector("exit", problem.exit_altitude_m, astro::EventDirection::Increasing)};
    const bool switch_at_ricochet =
        next_switch < problem.vehicle.switches.size() &&
        problem.vehicle.switches[next_switch].trigger == SwitchTrigger::Ricochet;
    // theta = 0 where r . v_rel = r . v = 0.
    detectors.push_back(
        {"ricochet",
         [](const astro::CartesianState& x) { return x.position_m.dot(x.velocity_mps); },
         astro::EventDirection::Increasing,
         problem.stop_at_ricochet || switch_at_ricochet || !result.ricochet});
    if (next_switch < problem.vehicle.switches.size() && !switch_at_ricochet) {
      const LiftSwitch& sw = problem.vehicle.switches[next_switch];
      detectors.push_back(altitude_detector("switch", sw.altitude_m,
                                            sw.trigger == SwitchTrigger::DescendingThrough
                                                ? astro::EventDirection::Decreasing
                                                : astro::EventDirection::Increasing));
    }
    const astro::PropagationWithEvents run =
        propagator.propagate_with_events(state, start.plus_seconds(1e5), detectors);
    state = run.final_state;
    if (!run.stopped || run.events.empty()) break;
    const std::string& name = run.events.back().name;
    // Convert the stopping state to system (1)'s variables.
    const double t = state.epoch.seconds_since(start);
    const double angle = pl.rotation_radps * t;
    const Eigen::Matrix3d to_fixed =
        Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d r_fixed = to_fixed * state.position_m;
    const Eigen::Vector3d v_fixed = to_fixed * (state.velocity_mps - omega.cross(state.position_m));
    const double lon = std::atan2(r_fixed.y(), r_fixed.x());
    const double lat = std::asin(r_fixed.z() / r_fixed.norm());
    const LocalFrame fr = local_frame(lon, lat);
    EntryState out;
    out.time_s = s0.time_s + t;
    out.speed_mps = v_fixed.norm();
    out.flight_path_rad = std::asin(v_fixed.dot(fr.up) / out.speed_mps);
    out.course_rad = std::atan2(v_fixed.dot(fr.north), v_fixed.dot(fr.east));
    out.altitude_m = r_fixed.norm() - pl.radius_m;
    double dlon = lon - lon0;
    dlon = std::remainder(dlon, 2.0 * astro::constants::kPi);
    out.range_m = s0.range_m + pl.radius_m * dlon;
    out.cross_range_m = pl.radius_m * lat;
    result.final_state = out;
    if (name == "ricochet") {
      if (!result.ricochet) result.ricochet = out;
      if (problem.stop_at_ricochet) {
        result.end = EntryEnd::Ricochet;
        done = true;
      } else if (switch_at_ricochet) {
        lift = problem.vehicle.switches[next_switch++].after;
      }
    } else if (name == "switch") {
      lift = problem.vehicle.switches[next_switch++].after;
    } else {
      result.end = name == "end" ? EntryEnd::EndAltitude : EntryEnd::AtmosphereExit;
      done = true;
    }
  }
  return result;
}

}  // namespace argus::entry
