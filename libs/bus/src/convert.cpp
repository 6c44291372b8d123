#include "argus/bus/convert.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>

#include "argus/io/report_jsonl.hpp"

namespace argus::bus {

namespace {

// ---- writing ---------------------------------------------------------------------------------

// Copies `text` into an IDL string<N-1> (a char[N] with its NUL).
template <std::size_t N>
void put_bounded(char (&out)[N], const std::string& text, std::string_view field) {
  constexpr std::size_t kBound = N - 1;
  if (text.size() > kBound) {
    throw EncodeError("too-long", std::string(field),
                      std::string(field) + " is " + std::to_string(text.size()) +
                          " bytes, more than its bound of " + std::to_string(kBound));
  }
  if (text.find('\0') != std::string::npos) {
    throw EncodeError("embedded-nul", std::string(field),
                      std::string(field) + " contains a NUL byte");
  }
  std::memcpy(out, text.data(), text.size());
  out[text.size()] = '\0';
}

// An unbounded IDL string pointing at `text` (which must outlive the sample).
char* put_unbounded(std::string& text, std::string_view field) {
  if (text.find('\0') != std::string::npos) {
    throw EncodeError("embedded-nul", std::string(field),
                      std::string(field) + " contains a NUL byte");
  }
  return text.data();
}

void require_key(const std::string& key, std::string_view field) {
  if (key.empty()) {
    throw EncodeError("missing-field", std::string(field), std::string(field) + " is empty");
  }
}

template <class Sequence, class Element>
void point_sequence(Sequence& sequence, Element* buffer, std::size_t length) {
  sequence._maximum = static_cast<uint32_t>(length);
  sequence._length = static_cast<uint32_t>(length);
  sequence._buffer = length > 0 ? buffer : nullptr;
  sequence._release = false;  // our storage: Cyclone must never free it
}

void put_optional(dds_sequence_double& sequence, double& storage,
                  const std::optional<double>& value) {
  if (value) {
    storage = *value;
  }
  point_sequence(sequence, &storage, value ? 1 : 0);
}

void put_vector3(double (&out)[3], const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    out[i] = v[i];
  }
}

argus_Frame wire_frame(astro::Frame frame) {
  switch (frame) {
    case astro::Frame::GCRF:
      return argus_FRAME_GCRF;
    case astro::Frame::EME2000:
      return argus_FRAME_EME2000;
    case astro::Frame::TEME:
      return argus_FRAME_TEME;
    case astro::Frame::ITRF:
      return argus_FRAME_ITRF;
  }
  throw EncodeError("unknown-frame", "frame",
                    "frame " + std::to_string(static_cast<int>(frame)) + " has no IDL enumerator");
}

argus_TimeScale wire_scale(astro::TimeScale scale) {
  switch (scale) {
    case astro::TimeScale::UTC:
      return argus_SCALE_UTC;
    case astro::TimeScale::TAI:
      return argus_SCALE_TAI;
    case astro::TimeScale::TT:
      return argus_SCALE_TT;
    case astro::TimeScale::GPS:
      return argus_SCALE_GPS;
  }
  throw EncodeError(
      "unknown-time-scale", "epoch_scale",
      "time scale " + std::to_string(static_cast<int>(scale)) + " has no IDL enumerator");
}

// ---- reading ---------------------------------------------------------------------------------

// Thrown inside to_record() only, caught there and turned into a ConversionError.
struct Rejection {
  std::string reason;
  std::string detail;
};

[[noreturn]] void reject(std::string reason, std::string detail) {
  throw Rejection{std::move(reason), std::move(detail)};
}

std::string format_double(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

template <std::size_t N>
std::string get_bounded(const char (&text)[N], std::string_view field) {
  const void* nul = std::memchr(text, '\0', N);
  if (nul == nullptr) {
    reject("bad-string", std::string(field) + " has no terminating NUL within its bound of " +
                             std::to_string(N - 1));
  }
  return std::string(text, static_cast<const char*>(nul));
}

std::string get_unbounded(const char* text) {
  return text == nullptr ? std::string() : text;
}

double get_finite(double value, std::string_view field) {
  if (!std::isfinite(value)) {
    reject("non-finite", std::string(field) + " is " + format_double(value));
  }
  return value;
}

// Element `index` of an array field. The name "field[index]" is built only for a rejection:
// built for every element, it was the largest cost of reading an OrbitState (24 strings per
// sample; 7 % of a DDS reader's CPU in tools/bench/dds_layer_bench).
double get_finite(double value, std::string_view field, std::size_t index) {
  if (!std::isfinite(value)) {
    get_finite(value, std::string(field) + "[" + std::to_string(index) + "]");
  }
  return value;
}

Eigen::Vector3d get_vector3(const double (&values)[3], std::string_view field) {
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    v[static_cast<Eigen::Index>(i)] = get_finite(values[i], field, i);
  }
  return v;
}

// The length of a received sequence, checked against its IDL bound.
template <class Sequence>
std::size_t get_length(const Sequence& sequence, std::size_t bound, std::string_view field) {
  if (sequence._length > bound) {
    reject("bad-sequence", std::string(field) + " has " + std::to_string(sequence._length) +
                               " elements, more than its bound of " + std::to_string(bound));
  }
  if (sequence._length > 0 && sequence._buffer == nullptr) {
    reject("bad-sequence", std::string(field) + " has a length but no buffer");
  }
  return sequence._length;
}

std::optional<double> get_optional(const dds_sequence_double& sequence, std::string_view field) {
  if (get_length(sequence, 1, field) == 0) {
    return std::nullopt;
  }
  return get_finite(sequence._buffer[0], field);
}

std::optional<astro::Matrix6d> get_covariance(const dds_sequence_double& sequence,
                                              std::string_view field) {
  if (sequence._length == 0) {
    return std::nullopt;
  }
  if (sequence._length != kCovarianceLength || sequence._buffer == nullptr) {
    reject("bad-covariance", std::string(field) + " has " + std::to_string(sequence._length) +
                                 " values; expected 0 or 21");
  }
  for (std::size_t k = 0; k < kCovarianceLength; ++k) {
    get_finite(sequence._buffer[k], field, k);
  }
  // Row i's diagonal element sits at i(i+1)/2 + i in the row-by-row lower triangle.
  for (std::size_t i = 0; i < 6; ++i) {
    const double variance = sequence._buffer[i * (i + 1) / 2 + i];
    if (variance < 0.0) {
      reject("bad-covariance", std::string(field) + " has the negative variance " +
                                   format_double(variance) + " at diagonal " + std::to_string(i));
    }
  }
  return from_lower_triangle(sequence._buffer);
}

// Enums are read as their 32-bit representation: a value outside the enumerators is not a valid
// C++ enum value (and UBSan's -fsanitize=enum would trap on loading it as one).
template <class Enum>
std::int32_t raw_enum(const Enum& value) {
  static_assert(sizeof(Enum) == sizeof(std::int32_t));
  std::int32_t raw = 0;
  std::memcpy(&raw, &value, sizeof raw);
  return raw;
}

astro::Frame get_frame(const argus_Frame& frame, std::string_view field) {
  switch (raw_enum(frame)) {
    case argus_FRAME_GCRF:
      return astro::Frame::GCRF;
    case argus_FRAME_EME2000:
      return astro::Frame::EME2000;
    case argus_FRAME_TEME:
      return astro::Frame::TEME;
    case argus_FRAME_ITRF:
      return astro::Frame::ITRF;
    default:
      reject("unknown-frame", std::string(field) + " is " + std::to_string(raw_enum(frame)) +
                                  ", not a Frame enumerator");
  }
}

astro::TimeScale get_scale(const argus_TimeScale& scale) {
  switch (raw_enum(scale)) {
    case argus_SCALE_UTC:
      return astro::TimeScale::UTC;
    case argus_SCALE_TAI:
      return astro::TimeScale::TAI;
    case argus_SCALE_TT:
      return astro::TimeScale::TT;
    case argus_SCALE_GPS:
      return astro::TimeScale::GPS;
    default:
      reject("unknown-time-scale",
             "epoch_scale is " + std::to_string(raw_enum(scale)) + ", not a TimeScale enumerator");
  }
}

bool get_bool(const bool& value) {
  unsigned char raw = 0;  // any non-zero byte is true, without loading an invalid bool
  std::memcpy(&raw, &value, 1);
  return raw != 0;
}

// The best object id of a sample that failed: its key, if that much is readable.
template <std::size_t N>
std::string salvage_id(const char (&text)[N]) {
  const void* nul = std::memchr(text, '\0', N);
  return nul == nullptr ? std::string(text, N) : std::string(text, static_cast<const char*>(nul));
}

}  // namespace

std::array<double, kCovarianceLength> lower_triangle(const astro::Matrix6d& matrix) {
  std::array<double, kCovarianceLength> out{};
  std::size_t k = 0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) {
      out[k++] = matrix(i, j);
    }
  }
  return out;
}

astro::Matrix6d from_lower_triangle(const double* values) {
  astro::Matrix6d matrix;
  std::size_t k = 0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) {
      matrix(i, j) = values[k];
      matrix(j, i) = values[k];
      ++k;
    }
  }
  return matrix;
}

// ---- OrbitState ------------------------------------------------------------------------------

OrbitStateSample::OrbitStateSample(const io::StateRecord& record) {
  require_key(record.object_id, "object_id");
  put_bounded(sample_.object_id, record.object_id, "object_id");
  sample_.epoch_tai_ns = record.state.epoch.tai_ns();
  sample_.epoch_scale = wire_scale(record.epoch_scale);
  sample_.frame = wire_frame(record.frame);
  put_vector3(sample_.position_m, record.state.position_m);
  put_vector3(sample_.velocity_mps, record.state.velocity_mps);
  if (record.covariance) {
    covariance_ = lower_triangle(*record.covariance);
  }
  point_sequence(sample_.covariance, covariance_.data(), record.covariance ? kCovarianceLength : 0);
  put_optional(sample_.drag_m2kg, drag_m2kg_, record.drag_m2kg);
  put_optional(sample_.srp_m2kg, srp_m2kg_, record.srp_m2kg);
  put_bounded(sample_.source, record.source, "source");
  sample_.od_sequence = record.od_sequence;
}

Converted<io::StateRecord> to_record(const argus_OrbitState& sample) {
  try {
    io::StateRecord record;
    record.object_id = get_bounded(sample.object_id, "object_id");
    if (record.object_id.empty()) {
      reject("missing-field", "object_id is empty");
    }
    record.epoch_scale = get_scale(sample.epoch_scale);
    record.frame = get_frame(sample.frame, "frame");
    record.state.epoch = astro::Epoch::from_tai_ns(sample.epoch_tai_ns);
    record.state.position_m = get_vector3(sample.position_m, "position_m");
    record.state.velocity_mps = get_vector3(sample.velocity_mps, "velocity_mps");
    record.covariance = get_covariance(sample.covariance, "covariance");
    record.drag_m2kg = get_optional(sample.drag_m2kg, "drag_m2kg");
    record.srp_m2kg = get_optional(sample.srp_m2kg, "srp_m2kg");
    record.source = get_bounded(sample.source, "source");
    record.od_sequence = sample.od_sequence;
    return record;
  } catch (Rejection& rejection) {
    return ConversionError{salvage_id(sample.object_id), std::move(rejection.reason),
                           std::move(rejection.detail)};
  }
}

// ---- ManeuverReport --------------------------------------------------------------------------

ManeuverReportSample::ManeuverReportSample(const io::ManeuverReport& report) {
  require_key(report.report_id, "report_id");
  put_bounded(sample_.report_id, report.report_id, "report_id");
  put_bounded(sample_.object_id, report.object_id, "object_id");
  sample_.detected_before_tai_ns = report.detected_before.tai_ns();
  sample_.detected_after_tai_ns = report.detected_after.tai_ns();
  put_bounded(sample_.model, report.model, "model");

  if (report.burns.size() > kMaxBurns) {
    throw EncodeError("too-many", "burns",
                      "burns has " + std::to_string(report.burns.size()) +
                          " elements, more than its bound of " + std::to_string(kMaxBurns));
  }
  for (std::size_t b = 0; b < report.burns.size(); ++b) {
    const io::Burn& burn = report.burns[b];
    argus_Burn& out = burns_[b];
    BurnStorage& storage = burn_storage_[b];
    out.start_tai_ns = burn.start.tai_ns();
    out.duration_s = burn.duration_s;
    put_vector3(out.dv_rtn_mps, burn.dv_rtn_mps);
    put_optional(out.accel_mps2, storage.accel_mps2, burn.accel_mps2);
    put_optional(out.sigma.start_s, storage.sigma_start_s, burn.sigma.start_s);
    put_optional(out.sigma.duration_s, storage.sigma_duration_s, burn.sigma.duration_s);
    if (burn.sigma.dv_rtn_mps) {
      for (int i = 0; i < 3; ++i) {
        storage.sigma_dv_rtn_mps[static_cast<std::size_t>(i)] = (*burn.sigma.dv_rtn_mps)[i];
      }
    }
    point_sequence(out.sigma.dv_rtn_mps, storage.sigma_dv_rtn_mps.data(),
                   burn.sigma.dv_rtn_mps ? 3 : 0);
    put_optional(out.sigma.accel_mps2, storage.sigma_accel_mps2, burn.sigma.accel_mps2);
  }
  point_sequence(sample_.burns, burns_.data(), report.burns.size());

  sample_.dv_total_mps = report.dv_total_mps;
  sample_.chi2_before = report.fit.chi2_before;
  sample_.chi2_after = report.fit.chi2_after;
  sample_.iterations = static_cast<int32_t>(report.fit.iterations);

  if (report.alternatives.size() > kMaxAlternatives) {
    throw EncodeError("too-many", "alternatives",
                      "alternatives has " + std::to_string(report.alternatives.size()) +
                          " elements, more than its bound of " + std::to_string(kMaxAlternatives));
  }
  for (std::size_t a = 0; a < report.alternatives.size(); ++a) {
    put_bounded(alternatives_[a].model, report.alternatives[a].model, "alternatives.model");
    alternatives_[a].dv_total_mps = report.alternatives[a].dv_total_mps;
    alternatives_[a].chi2 = report.alternatives[a].chi2;
  }
  point_sequence(sample_.alternatives, alternatives_.data(), report.alternatives.size());

  const io::PostState& post = report.post_state;
  sample_.post_epoch_tai_ns = post.state.epoch.tai_ns();
  sample_.post_frame = wire_frame(post.frame);
  put_vector3(sample_.post_position_m, post.state.position_m);
  put_vector3(sample_.post_velocity_mps, post.state.velocity_mps);
  if (post.covariance) {
    post_covariance_ = lower_triangle(*post.covariance);
  }
  point_sequence(sample_.post_covariance, post_covariance_.data(),
                 post.covariance ? kCovarianceLength : 0);
  sample_.confirmed = report.confirmed;

  // The report line the store holds (and argus detect writes), so that a DDS reader gets the
  // stored bits: the DOM writer can differ from it by one unit in the last place of a value in
  // km. Non-UTF-8 bytes in free text become U+FFFD there, so they cannot make the report
  // unpublishable.
  report_json_ = io::format_report_line(report);
  sample_.report_json = put_unbounded(report_json_, "report_json");
}

namespace {

// The typed fields of a report into `report` (overwriting what they mirror).
void read_typed_report(const argus_ManeuverReport& sample, io::ManeuverReport& report) {
  report.report_id = get_bounded(sample.report_id, "report_id");
  if (report.report_id.empty()) {
    reject("missing-field", "report_id is empty");
  }
  report.object_id = get_bounded(sample.object_id, "object_id");
  report.detected_before = astro::Epoch::from_tai_ns(sample.detected_before_tai_ns);
  report.detected_after = astro::Epoch::from_tai_ns(sample.detected_after_tai_ns);
  report.model = get_bounded(sample.model, "model");

  const std::size_t burn_count = get_length(sample.burns, 2, "burns");
  // What report_json gave (empty without it): the typed fields win, but the sigma of |dv| exists
  // only in the JSON (io::BurnSigma::dv_mps).
  const std::vector<io::Burn> json_burns = std::move(report.burns);
  report.burns.clear();
  for (std::size_t b = 0; b < burn_count; ++b) {
    const argus_Burn& in = sample.burns._buffer[b];
    const std::string prefix = "burns[" + std::to_string(b) + "].";
    io::Burn burn;
    burn.start = astro::Epoch::from_tai_ns(in.start_tai_ns);
    burn.duration_s = get_finite(in.duration_s, prefix + "duration_s");
    burn.dv_rtn_mps = get_vector3(in.dv_rtn_mps, prefix + "dv_rtn_mps");
    burn.accel_mps2 = get_optional(in.accel_mps2, prefix + "accel_mps2");
    burn.sigma.start_s = get_optional(in.sigma.start_s, prefix + "sigma.start_s");
    burn.sigma.duration_s = get_optional(in.sigma.duration_s, prefix + "sigma.duration_s");
    const std::size_t dv_length = get_length(in.sigma.dv_rtn_mps, 3, prefix + "sigma.dv_rtn_mps");
    if (dv_length == 3) {
      Eigen::Vector3d sigma_dv;
      for (int i = 0; i < 3; ++i) {
        sigma_dv[i] = get_finite(in.sigma.dv_rtn_mps._buffer[i], prefix + "sigma.dv_rtn_mps");
      }
      burn.sigma.dv_rtn_mps = sigma_dv;
    } else if (dv_length != 0) {
      reject("bad-sequence", prefix + "sigma.dv_rtn_mps has " + std::to_string(dv_length) +
                                 " elements; expected 0 or 3");
    }
    burn.sigma.accel_mps2 = get_optional(in.sigma.accel_mps2, prefix + "sigma.accel_mps2");
    if (json_burns.size() == burn_count) {
      burn.sigma.dv_mps = json_burns[b].sigma.dv_mps;
    }
    report.burns.push_back(burn);
  }

  report.dv_total_mps = get_finite(sample.dv_total_mps, "dv_total_mps");
  report.fit.chi2_before = get_finite(sample.chi2_before, "chi2_before");
  report.fit.chi2_after = get_finite(sample.chi2_after, "chi2_after");
  report.fit.iterations = sample.iterations;

  const std::size_t alternative_count = get_length(sample.alternatives, 8, "alternatives");
  report.alternatives.clear();
  for (std::size_t a = 0; a < alternative_count; ++a) {
    const argus_ModelAlternative& in = sample.alternatives._buffer[a];
    const std::string prefix = "alternatives[" + std::to_string(a) + "].";
    io::ModelAlternative alternative;
    alternative.model = get_bounded(in.model, prefix + "model");
    alternative.dv_total_mps = get_finite(in.dv_total_mps, prefix + "dv_total_mps");
    alternative.chi2 = get_finite(in.chi2, prefix + "chi2");
    report.alternatives.push_back(alternative);
  }

  report.post_state.frame = get_frame(sample.post_frame, "post_frame");
  report.post_state.state.epoch = astro::Epoch::from_tai_ns(sample.post_epoch_tai_ns);
  report.post_state.state.position_m = get_vector3(sample.post_position_m, "post_position_m");
  report.post_state.state.velocity_mps = get_vector3(sample.post_velocity_mps, "post_velocity_mps");
  report.post_state.covariance = get_covariance(sample.post_covariance, "post_covariance");
  report.confirmed = get_bool(sample.confirmed);
}

}  // namespace

Converted<io::ManeuverReport> to_record(const argus_ManeuverReport& sample,
                                        bool* used_report_json) {
  try {
    io::ManeuverReport report;
    bool from_json = false;
    const std::string json_text = get_unbounded(sample.report_json);
    if (!json_text.empty()) {
      try {
        // The line reader: exact, bit for bit, on what the writer above produced.
        report = io::parse_report_line(json_text);
        from_json = true;
      } catch (const std::exception&) {
        report = io::ManeuverReport{};  // unparseable: typed fields only
      }
    }
    const std::string json_report_id = report.report_id;
    const std::string json_object_id = report.object_id;
    read_typed_report(sample, report);
    if (from_json && (json_report_id != report.report_id || json_object_id != report.object_id)) {
      reject("inconsistent-report", "report_json is report '" + json_report_id + "' of object '" +
                                        json_object_id + "', the typed fields say report '" +
                                        report.report_id + "' of object '" + report.object_id +
                                        "'");
    }
    if (used_report_json != nullptr) {
      *used_report_json = from_json;
    }
    return report;
  } catch (Rejection& rejection) {
    return ConversionError{salvage_id(sample.object_id), std::move(rejection.reason),
                           std::move(rejection.detail)};
  }
}

// ---- TrackEvent ------------------------------------------------------------------------------

TrackEventSample::TrackEventSample(const io::TrackEvent& event) : detail_(event.detail) {
  put_bounded(sample_.object_id, event.object_id, "object_id");
  if (event.epoch) {
    epoch_tai_ns_ = event.epoch->tai_ns();
  }
  point_sequence(sample_.epoch_tai_ns, &epoch_tai_ns_, event.epoch ? 1 : 0);
  put_bounded(sample_.kind, event.kind, "kind");
  put_bounded(sample_.reason, event.reason, "reason");
  sample_.detail = put_unbounded(detail_, "detail");
  put_bounded(sample_.source, event.source, "source");
}

Converted<io::TrackEvent> to_record(const argus_TrackEvent& sample) {
  try {
    io::TrackEvent event;
    event.object_id = get_bounded(sample.object_id, "object_id");
    if (get_length(sample.epoch_tai_ns, 1, "epoch_tai_ns") == 1) {
      event.epoch = astro::Epoch::from_tai_ns(sample.epoch_tai_ns._buffer[0]);
    }
    event.kind = get_bounded(sample.kind, "kind");
    event.reason = get_bounded(sample.reason, "reason");
    event.detail = get_unbounded(sample.detail);
    event.source = get_bounded(sample.source, "source");
    return event;
  } catch (Rejection& rejection) {
    return ConversionError{salvage_id(sample.object_id), std::move(rejection.reason),
                           std::move(rejection.detail)};
  }
}

// ---- ElementSet ------------------------------------------------------------------------------

ElementSetSample::ElementSetSample(const ElementSetRecord& record) {
  const io::Tle& tle = record.tle;
  const std::string object_id = std::to_string(tle.catalog_number);
  put_bounded(sample_.object_id, object_id, "object_id");
  sample_.catalog_number = tle.catalog_number;
  put_bounded(sample_.object_name, tle.name, "object_name");
  put_bounded(sample_.international_designator, tle.international_designator,
              "international_designator");
  sample_.classification = tle.classification;
  sample_.epoch_tai_ns = tle.epoch().tai_ns();
  sample_.epoch_year = tle.epoch_year;
  sample_.epoch_day_of_year = tle.epoch_day_of_year;
  sample_.mean_motion_dot_revpd2 = tle.mean_motion_dot_revpd2;
  sample_.mean_motion_ddot_revpd3 = tle.mean_motion_ddot_revpd3;
  sample_.bstar_per_earth_radii = tle.bstar_per_earth_radii;
  sample_.ephemeris_type = tle.ephemeris_type;
  sample_.element_set_number = tle.element_set_number;
  sample_.inclination_deg = tle.inclination_deg;
  sample_.raan_deg = tle.raan_deg;
  sample_.eccentricity = tle.eccentricity;
  sample_.arg_perigee_deg = tle.arg_perigee_deg;
  sample_.mean_anomaly_deg = tle.mean_anomaly_deg;
  sample_.mean_motion_revpd = tle.mean_motion_revpd;
  sample_.revolution_number = tle.revolution_number;
  put_bounded(sample_.source, record.source, "source");
  sample_.od_sequence = record.od_sequence;
}

Converted<ElementSetRecord> to_record(const argus_ElementSet& sample) {
  try {
    ElementSetRecord record;
    io::Tle& tle = record.tle;
    const std::string object_id = get_bounded(sample.object_id, "object_id");
    if (object_id.empty()) {
      reject("missing-field", "object_id is empty");
    }
    tle.catalog_number = sample.catalog_number;
    if (object_id != std::to_string(tle.catalog_number)) {
      reject("inconsistent-element-set", "object_id '" + object_id +
                                             "' is not the catalog number " +
                                             std::to_string(tle.catalog_number));
    }
    tle.name = get_bounded(sample.object_name, "object_name");
    tle.international_designator =
        get_bounded(sample.international_designator, "international_designator");
    tle.classification = sample.classification;
    if (tle.classification != 'U' && tle.classification != 'C' && tle.classification != 'S') {
      reject("bad-elements", "classification is not U, C or S");
    }
    tle.epoch_year = static_cast<int>(sample.epoch_year);
    tle.epoch_day_of_year = get_finite(sample.epoch_day_of_year, "epoch_day_of_year");
    // SGP4's epoch convention (57..99 -> 19xx) bounds the years a TLE can name.
    if (tle.epoch_year < 1957 || tle.epoch_year > 2099 || !(tle.epoch_day_of_year >= 1.0) ||
        !(tle.epoch_day_of_year < 367.0)) {
      reject("bad-elements", "epoch year " + std::to_string(tle.epoch_year) + " day " +
                                 format_double(tle.epoch_day_of_year) + " is not a TLE epoch");
    }
    tle.mean_motion_dot_revpd2 = get_finite(sample.mean_motion_dot_revpd2, "mean_motion_dot");
    tle.mean_motion_ddot_revpd3 = get_finite(sample.mean_motion_ddot_revpd3, "mean_motion_ddot");
    tle.bstar_per_earth_radii = get_finite(sample.bstar_per_earth_radii, "bstar");
    tle.ephemeris_type = static_cast<int>(sample.ephemeris_type);
    tle.element_set_number = static_cast<int>(sample.element_set_number);
    tle.inclination_deg = get_finite(sample.inclination_deg, "inclination_deg");
    tle.raan_deg = get_finite(sample.raan_deg, "raan_deg");
    tle.eccentricity = get_finite(sample.eccentricity, "eccentricity");
    tle.arg_perigee_deg = get_finite(sample.arg_perigee_deg, "arg_perigee_deg");
    tle.mean_anomaly_deg = get_finite(sample.mean_anomaly_deg, "mean_anomaly_deg");
    tle.mean_motion_revpd = get_finite(sample.mean_motion_revpd, "mean_motion_revpd");
    tle.revolution_number = static_cast<int>(sample.revolution_number);
    if (!(tle.eccentricity >= 0.0 && tle.eccentricity < 1.0)) {
      reject("bad-elements",
             "eccentricity " + format_double(tle.eccentricity) + " is not in [0, 1)");
    }
    if (!(tle.mean_motion_revpd > 0.0)) {
      reject("bad-elements",
             "mean motion " + format_double(tle.mean_motion_revpd) + " rev/day is not positive");
    }
    if (!(tle.inclination_deg >= 0.0 && tle.inclination_deg <= 180.0)) {
      reject("bad-elements",
             "inclination " + format_double(tle.inclination_deg) + " deg is not in [0, 180]");
    }
    // The typed epoch must be the TLE's own (a producer that filled one and not the other).
    std::int64_t epoch_tai_ns = 0;
    try {
      epoch_tai_ns = tle.epoch().tai_ns();
    } catch (const astro::TimeError& e) {
      reject("bad-elements", std::string("epoch: ") + e.what());
    }
    if (std::llabs(epoch_tai_ns - sample.epoch_tai_ns) > 1'000'000) {
      reject("inconsistent-element-set", "epoch_tai_ns " + std::to_string(sample.epoch_tai_ns) +
                                             " is not the element set's epoch (" +
                                             std::to_string(epoch_tai_ns) + ")");
    }
    record.source = get_bounded(sample.source, "source");
    record.od_sequence = sample.od_sequence;
    return record;
  } catch (Rejection& rejection) {
    return ConversionError{salvage_id(sample.object_id), std::move(rejection.reason),
                           std::move(rejection.detail)};
  }
}

}  // namespace argus::bus
