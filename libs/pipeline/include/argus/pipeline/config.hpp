#pragma once
// Settings of the catalog pipeline, shared by argusd and `argus detect` (one code path). Every
// setting has a default; `pipeline:` in argusd.yaml overrides them (see
// deploy/argusd.example.yaml, which documents each key).
#include <cstddef>
#include <string>

#include "argus/astro/force_model.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/maneuver/jump_test.hpp"
#include "argus/maneuver/tle_jump.hpp"

namespace YAML {  // NOLINT(readability-identifier-naming): yaml-cpp's namespace
class Node;
}

namespace argus::pipeline {

// The pipeline's integrator: the astro defaults with a relative tolerance of 1e-10 instead of
// 1e-12. Why: what the pipeline compares is an OD (metres of noise at best) with a prediction,
// and at 1e-10 the prediction is still good to a millimetre; the Stormer-Cowell step grows as
// tolerance^(1/15) (1.36x), and a 6-hour LEO prediction takes 20 % fewer force evaluations.
// Measured with the Leo preset (12x12, drag, Sun, Moon) at 400 and 600 km against DOP853 at
// 1e-14: 6 h 3e-4 and 2e-4 m (1e-12: 1e-4, 8e-5), one day 1.4e-3 and 9e-5 m (1e-12: 4e-4,
// 3e-4); 3e-10 would reach 0.4 m in a day as the 12x12 field stops being resolved. With J2
// alone (a longer step: the step resolves degree 8 at least) 6 h come within 2 cm.
// The STM's multistep order is 7 instead of 9, for the STMs of the full model's propagations
// (the refinement's Jacobians, the first guesses, and the detector with approximate_stm off):
// at 1e-10 within 1e-7 of DOP853 over a day and 3e-6 over the 10-day longest gap (order 6
// would reach 3e-4), which Jacobians through point-mass + J2 partials (1e-3 from the full
// model's) do not notice; the STM's history sums cost 2/9 less. The detector's own STM has its
// integrator (maneuver::approximate_stm_integrator).
astro::IntegratorSettings pipeline_integrator_defaults();

struct PipelineConfig {
  astro::IntegratorSettings integrator = pipeline_integrator_defaults();
  // The statistical test: false-alarm probability per OD pair, dynamics (nullopt = the orbit
  // regime's: `force_model: auto`), per-regime OD sigmas and process noise.
  maneuver::StatisticalTestSettings test;
  // The TLE-to-TLE test (SGP4 space, mean semi-major axis and inclination jumps).
  maneuver::TleJumpSettings tle;
  // Confirmation by the next OD. true: a jump is held as pending until the object's next OD
  // says whether it was a maneuver (the next OD continues the post-jump orbit), an outlier (it
  // continues the old track) or a cross-tag (neither); the report comes one OD later but an
  // outlier OD never becomes a maneuver report. false (`--no-confirm`): every jump is reported
  // at once, unconfirmed; faster, but each bad OD is reported as a maneuver.
  bool confirm = true;
  // A pending jump with no OD of its object for this long (in OD time: the newest epoch the
  // pipeline has seen) is reported as an unconfirmed maneuver. 3 days: longer than the usual OD
  // or TLE cadence of a tracked object, short enough that a report is not held for a week.
  double pending_timeout_s = 3.0 * 86400.0;
  // ODs kept per track (besides the head) to check ODs that arrive out of order.
  std::size_t history_length = 8;
  // Two ODs farther apart than this are not compared: the prediction would be dominated by
  // unmodelled forces. The track restarts at the new OD with a "lost" event.
  double max_prediction_gap_s = 10.0 * 86400.0;
  // Maneuver estimation. true: every report's burns come from seed 001's first guesses for
  // every model, refined by Ceres against the prior OD and every post-maneuver OD, the model
  // chosen by BIC (libs/maneuver model_choice.hpp), with sigmas and alternatives. false: the
  // orbit-intersection impulse alone (fast, no sigmas; noise-sensitive, see single_impulse.hpp).
  bool refine_estimates = true;
  // The longest finite burn the refinement fits, in revolutions of the prior orbit
  // (maneuver::RefineOptions::max_burn_revolutions; YAML max_burn_revolutions). One is seed
  // 001's one-burn arc; raise it for objects that thrust along-track for many revolutions
  // (electric orbit raising).
  double max_burn_revolutions = 1.0;
  // The prior odds that a long burn thrusts radially (maneuver::ModelChoiceOptions::
  // radial_thrust_prior_odds; YAML radial_thrust_prior_odds). 0.01: operated satellites thrust
  // along T and N (none of 313 burns in the operators' records radially, model_choice.hpp); 1 for
  // a population with thrust in any direction (argus simulate --burn-directions random).
  double radial_thrust_prior_odds = 0.01;
  // A maneuver with an OD inside that two post ODs explain is reported at once; the next OD
  // that continues its orbit refits it with three (YAML revise_with_next_od) and, when that fit
  // explains the ODs, the report goes out again under the same report_id. Two long burns with
  // an OD between them need the third OD to be fitted at all (12 parameters), so until then
  // their jumps are given to the two impulses that also fit them, with less dv.
  bool revise_with_next_od = true;
  // Two ODs of one object at one epoch whose states agree within this are duplicates.
  double duplicate_position_tolerance_m = 1e-3;
  double duplicate_velocity_tolerance_mps = 1e-6;
};

// Reads the `pipeline:` mapping of a config file; absent keys keep their defaults, unknown keys
// and bad values throw std::invalid_argument naming the key.
PipelineConfig parse_pipeline_config(const YAML::Node& node);

// The `pipeline:` mapping of a YAML config file (argusd.yaml; `argus detect --config`). Throws
// std::invalid_argument naming the file and the problem.
PipelineConfig load_pipeline_config_file(const std::string& path);

}  // namespace argus::pipeline
