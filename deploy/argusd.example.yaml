# argusd configuration: every setting, with its default. Flags override the file
# (argusd --domain N --store URL --http HOST:PORT --log-level L). `argusd --help` lists the same.

# DDS domain id. The transport profile (interfaces, peers, security) comes from the Cyclone
# XML named by CYCLONEDDS_URI, e.g. file:///etc/argus/cyclonedds.xml; tests and the demo use
# deploy/cyclonedds-loopback.xml.
domain: 0

# Report and track store: sqlite:///abs/path.db, sqlite://relative.db or a plain path.
# (postgresql://... arrives with issue 6.)
store: sqlite://argus.db

# HTTP endpoints (/healthz, /readyz, /v1/reports): HOST:PORT, HOST:0 for a free port (logged),
# or off.
http: off

# trace, debug (logs every OD-pair decision), info, warn, error, off
log_level: info

# DDS samples taken per pipeline step; one store transaction covers one step.
max_batch: 256

pipeline:
  # Dynamics of the prediction from the last OD to the new one: twobody, j2, leo, geo.
  force_model: j2
  # A jump when the new OD is farther than this from the prediction...
  position_threshold_m: 5000
  # ... or its velocity differs by more than this.
  velocity_threshold_mps: 5
  # 1-sigma OD uncertainty assumed when an OD has no covariance (sets the chi-square scale).
  default_position_sigma_m: 100
  default_velocity_sigma_mps: 0.1
  # ODs farther apart than this are not compared; the track restarts ("lost" event).
  max_prediction_gap_days: 10
  # Integrator tolerances (relative; absolute in m and m/s).
  relative_tolerance: 1.0e-12
  absolute_tolerance: 1.0e-6
