#pragma once
// Reentry predictions for maneuver reports: where and when an object whose perigee has dropped
// below the entry interface comes down.
//
// When to use: argusd calls predict_reentry on the post-burn (or decayed) GCRF state of a track;
// when perigee is below `perigee_threshold_m` it returns the entry-interface time and place, the
// analytic prediction (seed 000's method: end time, downrange/cross-range, end point, peak load)
// and, unless disabled, the numerical reference (~0.2 ms) with the impact point. to_json gives
// the report's "reentry" block.
#include <nlohmann/json.hpp>
#include <optional>

#include "argus/astro/state.hpp"
#include "argus/entry/analytic.hpp"
#include "argus/entry/entry_model.hpp"
#include "argus/entry/numeric.hpp"

namespace argus::entry {

struct ReentryOptions {
  Planet planet;
  std::shared_ptr<const EntryAtmosphere> atmosphere = us76_atmosphere();
  double perigee_threshold_m = 120e3;
  double entry_interface_m = 120e3;
  // hk: the end of the aerodynamic deceleration; below it the object falls almost vertically
  // (the numeric run continues to the ground for the impact point).
  double end_altitude_m = 10e3;
  AnalyticSettings analytic;
  bool run_numeric = true;
};

struct ReentryOutcome {
  EntryResult trajectory;
  astro::Epoch end_epoch;
  double downrange_m = 0.0;   // great circle from the entry point along its ground heading
  double crossrange_m = 0.0;  // positive to the left of that heading
  double latitude_deg = 0.0;  // geocentric, ITRF
  double longitude_deg = 0.0;
};

struct ReentryPrediction {
  double perigee_altitude_m = 0.0;
  double ballistic_coefficient_kgm2 = 0.0;
  std::string atmosphere;
  astro::Epoch entry_interface_epoch;
  EntryState entry_state;  // system (1)'s variables at the interface (L = 0)
  double entry_latitude_deg = 0.0;
  double entry_longitude_deg = 0.0;
  double end_altitude_m = 0.0;
  ReentryOutcome analytic;
  std::optional<ReentryOutcome> numeric;
  // The numeric run continued from hk to the ground.
  std::optional<ReentryOutcome> impact;
};

// nullopt when the osculating perigee (two-body, spherical radius planet.radius_m) is at or
// above options.perigee_threshold_m, or the orbit is not elliptic. The coast to the interface
// is Keplerian. `ballistic_coefficient_kgm2` is Px = m/(Cd A) (1/drag_m2kg of astro's drag).
// Throws std::invalid_argument for a non-positive ballistic coefficient.
std::optional<ReentryPrediction> predict_reentry(const astro::CartesianState& post_burn_gcrf,
                                                 double ballistic_coefficient_kgm2,
                                                 const ReentryOptions& options = {});

nlohmann::json to_json(const ReentryPrediction& prediction);

}  // namespace argus::entry
