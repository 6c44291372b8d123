# argusd configuration: every setting, with its default. Flags override the file
# (argusd --domain N --store URL --http HOST:PORT --log-level L). `argusd --help` lists the same.

# DDS domain id. The transport profile (interfaces, peers, security) comes from the Cyclone
# XML named by CYCLONEDDS_URI, e.g. file:///etc/argus/cyclonedds.xml; tests and the demo use
# deploy/cyclonedds-loopback.xml.
domain: 0

# Report and track store: sqlite:///abs/path.db, sqlite://relative.db or a plain path, or
# postgresql://user@host:port/db (several sharded instances on one database; the daemon
# reconnects by itself when the server restarts).
store: sqlite://argus.db

# HTTP endpoints (/healthz, /readyz, /v1/reports): HOST:PORT, HOST:0 for a free port (logged),
# or off.
http: off

# trace, debug (logs every OD-pair decision), info, warn, error, off
log_level: info

# Inputs a pipeline worker takes at once; one store transaction covers one such batch.
max_batch: 256

# Pipeline worker threads; 0 = one per CPU core (--workers). Objects are split between them by
# the same id hash as shards, so each object's ODs are processed in order, by one worker, while
# different objects run in parallel. The DDS reader thread that feeds them is light.
workers: 0

# ODs waiting per worker before the DDS reader stops taking. The OD readers then fill up to
# their bound (16384 samples) and refuse further samples, which reliable producers hold back and
# send again: a daemon that falls behind slows its producers down instead of dropping ODs.
# /metrics: argus_queue_depth{queue="worker-K"}, argus_queue_full_waits_total,
# argus_dds_samples_rejected_total (held back), argus_dds_samples_lost_total (lost upstream).
queue_capacity: 4096

# Scale-out: instance `index` of `count` takes only the objects whose id hashes to it (FNV-1a
# 64 of the id's bytes, modulo count) through a DDS content filter on its OD readers, and
# resumes only their tracks. Run one instance per index against one PostgreSQL store.
# Absent: this instance takes every object. (--shard K/N)
# shard: {index: 0, count: 2}

pipeline:
  # Dynamics of the prediction from the last OD to the new one: auto (the orbit regime's: leo =
  # EGM96 12x12 + Harris-Priester drag + Sun + Moon for LEO; geo = EGM96 8x8 + Sun + Moon + SRP
  # for MEO, GEO and HEO), or one preset for all: twobody, j2, leo, geo.
  force_model: auto
  # Probability that a quiet OD pair is flagged. The test: squared Mahalanobis distance of the
  # RTN residual against predicted (STM + process noise) + new covariance, compared with the
  # chi-square quantile (6 dof) of this probability (27.86 at 1e-4).
  false_alarm_probability: 1.0e-4
  # true: a jump is held until the object's next OD: continuing the post-jump orbit -> maneuver
  # (confirmed report); continuing the old track -> the jump OD was an outlier ("outlier" event,
  # no report); neither -> "cross-tag" event. Costs one OD of latency, but a bad OD never becomes
  # a maneuver report. false (argus detect --no-confirm): report every jump at once, unconfirmed.
  confirm: true
  # A jump pending this long without an OD of its object (in OD time: the newest epoch seen) is
  # reported as an unconfirmed maneuver; never dropped.
  pending_timeout_days: 3
  # ODs kept per track to check ODs that arrive out of order.
  history_length: 8
  # true: a report's burns are seed 001's first guesses for every model (impulsive-1/2,
  # lowthrust-1/2), refined by Ceres against the prior OD and every post-maneuver OD, the model
  # chosen by BIC, with 1-sigma values. false: the orbit-intersection impulse alone (about 100x
  # cheaper, no sigmas, noise-sensitive).
  refine_estimates: true
  # The longest finite burn fitted, in revolutions of the orbit before it: one is seed 001's
  # one-burn arc (a thrust fixed in RTN for longer cancels its own radial and cross-track effect).
  # Raise it for objects that thrust along-track for many revolutions.
  max_burn_revolutions: 1
  # The prior odds that a long burn thrusts radially at all, against along T and N only. Over half
  # a revolution a radial thrust trades against the arc's centre and length, so the ODs rarely
  # rule it out; these odds decide. 0.01: operated satellites (none of the 313 burns in the
  # operators' records of shared/data thrusts radially); 1 for a population with thrust in any
  # direction (argus simulate --burn-directions random).
  radial_thrust_prior_odds: 0.01
  # A maneuver with an OD inside that two post ODs explain is reported at once; the next OD that
  # continues its orbit refits it with three (two long burns need the third) and, when that fit
  # explains the ODs, publishes the report again under the same report_id. false: reported once.
  revise_with_next_od: true
  # Per-regime uncertainties (defaults shown; the reasons are in libs/maneuver jump_test.hpp).
  # od_*: 1-sigma OD errors in RTN for ODs without covariance; unmodelled_accel: 1-sigma of an
  # unmodelled acceleration (drag, SRP) in RTN, the process noise of the prediction.
  regimes:
    leo:
      od_position_sigma_rtn_m: [30, 100, 30]
      od_velocity_sigma_rtn_mps: [0.1, 0.03, 0.03]
      unmodelled_accel_sigma_rtn_mps2: [1.0e-8, 1.0e-7, 1.0e-8]
    meo:
      od_position_sigma_rtn_m: [20, 100, 50]
      od_velocity_sigma_rtn_mps: [0.02, 0.005, 0.005]
      unmodelled_accel_sigma_rtn_mps2: [5.0e-9, 5.0e-9, 5.0e-9]
    geo:
      od_position_sigma_rtn_m: [100, 500, 200]
      od_velocity_sigma_rtn_mps: [0.04, 0.01, 0.015]
      unmodelled_accel_sigma_rtn_mps2: [5.0e-9, 5.0e-9, 5.0e-9]
    heo:
      od_position_sigma_rtn_m: [200, 1000, 200]
      od_velocity_sigma_rtn_mps: [0.1, 0.05, 0.05]
      unmodelled_accel_sigma_rtn_mps2: [3.0e-8, 3.0e-8, 3.0e-8]
  # TLE-to-TLE test (SGP4 space, plus mean semi-major axis and inclination jumps): sigmas at zero
  # gap plus growth per day of gap, for the SGP4 (near_earth) and SDP4 (deep_space) branches.
  tle:
    false_alarm_probability: 1.0e-3
    near_earth:
      position_sigma_rtn_m: [150, 400, 150]
      position_growth_rtn_m_per_day: [50, 1000, 50]
      semi_major_axis_sigma_m: 20
      semi_major_axis_growth_m_per_day: 10
      inclination_sigma_deg: 0.002
      inclination_growth_deg_per_day: 0.0005
    deep_space:
      position_sigma_rtn_m: [2000, 5000, 2000]
      position_growth_rtn_m_per_day: [500, 3000, 500]
      semi_major_axis_sigma_m: 300
      semi_major_axis_growth_m_per_day: 100
      inclination_sigma_deg: 0.005
      inclination_growth_deg_per_day: 0.002
    # Per-object thresholds from the object's own TLE noise: the median and 1.4826 MAD of the
    # mean-a and inclination jumps over its last window_pairs consistent pairs (the fixed sigmas
    # above apply until min_pairs are known). Tuned on the four histories of Shorten et al.
    # (tools/bench/tle_score_bench).
    adaptive:
      enabled: true
      window_pairs: 30
      min_pairs: 8
      threshold_sigma: 8           # near-Earth (SGP4), robust sigmas
      deep_space_threshold_sigma: 60
      gap_exponent: 0              # > 0: the sigmas grow as gap^exponent (off: lost Jason-2 burns)
      sigma_floor_fraction: 0.05   # of the fixed sigmas
      position_threshold_scale: 3  # the SGP4-space position test flags at this x its threshold
    # Sets that go on jumping within this many days of the first set that jumped are one
    # maneuver whose catalog fit is still settling: one report spanning them, dv the whole
    # change (0: a report per jumping pair). Holds such a report until the orbit settles.
    settling_days: 4
  # ODs farther apart than this are not compared; the track restarts ("lost" event).
  max_prediction_gap_days: 10
  # Integrator: automatic (the fixed-step Stormer-Cowell multistep method on near-circular arcs
  # of more than ~40 steps without shadow or table switching: 2.5x fewer force evaluations than
  # DOP853 for a LEO day at the same accuracy; DOP853 elsewhere) or dop853 (DOP853 everywhere).
  integrator: automatic
  # Integrator tolerances (relative; absolute in m and m/s). 1e-10 keeps a 6-hour LEO prediction
  # within a millimetre (pipeline_integrator_defaults() in config.hpp says how it was measured).
  relative_tolerance: 1.0e-10
  absolute_tolerance: 1.0e-6
