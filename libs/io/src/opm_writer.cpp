// OPM 3.0 KVN writer (CCSDS 502.0-B-3 sect. 3 and 7; see ccsds.hpp) and the report -> OPM map.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "argus/io/oem.hpp"
#include "ccsds_detail.hpp"

namespace argus::io {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("OPM: " + message);
}

void require_printable(std::string_view text, std::string_view what) {
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    require(code >= 0x20 && code <= 0x7E,
            std::string(what) + " holds a character outside printable ASCII (7.3.4)");
  }
}

class KvnWriter {
 public:
  void keyword(std::string_view key, std::string_view value, std::string_view units = {}) {
    require_printable(value, key);
    require(value.find_first_not_of(' ') != std::string_view::npos,
            std::string(key) + " must not be empty (7.5.1)");
    // A value ending in ']' would read back as a units annotation (7.4.7).
    require(units.empty() ? value.back() != ']' : true,
            std::string(key) + " ends in ']', which KVN reads as units");
    require(value.front() != ' ' && value.back() != ' ',
            std::string(key) + " has leading or trailing blanks, which KVN drops");
    std::string line(key);
    if (line.size() < 20) line.resize(20, ' ');
    line += " = ";
    line += value;
    if (!units.empty()) {
      line += " [";
      line += units;
      line += ']';
    }
    out_ += line;
    out_ += '\n';
  }
  // SI value written in the table's units: the decimal point moves by `shift` digits.
  void number(std::string_view key, double si_value, int shift, std::string_view units = {}) {
    require(std::isfinite(si_value), std::string(key) + " is not finite");
    keyword(key, detail::format_scaled_number(si_value, shift), units);
  }
  void epoch(std::string_view key, astro::Epoch epoch, astro::TimeScale scale) {
    try {
      keyword(key, format_epoch(epoch, scale));
    } catch (const astro::TimeError& e) {
      throw std::invalid_argument("OPM: " + std::string(key) + ": " + e.what());
    }
  }
  void comments(const std::vector<std::string>& lines) {
    for (const std::string& c : lines) {
      require_printable(c, "COMMENT");
      out_ += "COMMENT " + c + "\n";
    }
  }
  void blank() { out_ += '\n'; }
  std::string take() { return std::move(out_); }

  // 7.5.10 on the message's time system, 9 decimals (the reader keeps nanoseconds).
  static std::string format_epoch(astro::Epoch epoch, astro::TimeScale scale) {
    if (scale == astro::TimeScale::UTC) {
      std::string text = epoch.to_utc_iso(9);
      if (!text.empty() && text.back() == 'Z') text.pop_back();
      return text;
    }
    // TAI, TT and GPS are UTC-free counts: shift by their offset from TAI and print the
    // calendar of that reading (the leap-second-free ISO form of the same clock).
    const std::int64_t reading_ns = epoch.scale_ns(scale);
    // Days and nanoseconds since 2000-01-01T12:00:00 on that scale.
    constexpr std::int64_t kDayNs = 86400LL * 1000000000LL;
    std::int64_t ns = reading_ns + kDayNs / 2;  // since 2000-01-01T00:00:00
    std::int64_t days = ns / kDayNs;
    ns -= days * kDayNs;
    if (ns < 0) {
      ns += kDayNs;
      --days;
    }
    // Civil date from days since 2000-01-01 (Howard Hinnant's days_from_civil inverse, the
    // algorithm published in "chrono-Compatible Low-Level Date Algorithms").
    std::int64_t z = days + 10957 + 719468;  // days since 0000-03-01
    const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
    const std::int64_t doe = z - era * 146097;
    const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    std::int64_t year = yoe + era * 400;
    const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const std::int64_t mp = (5 * doy + 2) / 153;
    const std::int64_t day = doy - (153 * mp + 2) / 5 + 1;
    const std::int64_t month = mp < 10 ? mp + 3 : mp - 9;
    if (month <= 2) ++year;
    const std::int64_t second_ns = ns % 1000000000LL;
    const std::int64_t seconds = ns / 1000000000LL;
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "%04lld-%02lld-%02lldT%02lld:%02lld:%02lld.%09lld",
                  static_cast<long long>(year), static_cast<long long>(month),
                  static_cast<long long>(day), static_cast<long long>(seconds / 3600),
                  static_cast<long long>(seconds / 60 % 60), static_cast<long long>(seconds % 60),
                  static_cast<long long>(second_ns));
    return buffer;
  }

 private:
  std::string out_;
};

void write_covariance(KvnWriter& w, const CcsdsCovariance& covariance) {
  w.comments(covariance.comments);
  if (!covariance.ref_frame.empty()) w.keyword("COV_REF_FRAME", covariance.ref_frame);
  std::size_t index = 0;
  for (int row = 0; row < 6; ++row) {
    for (int column = 0; column <= row; ++column, ++index) {
      const char* units = row < 3 ? "km**2" : column < 3 ? "km**2/s" : "km**2/s**2";
      w.number(detail::kCovarianceKeywords[index], covariance.matrix(row, column), 6, units);
    }
  }
}

void optional_number(KvnWriter& w, const char* key, const std::optional<double>& value,
                     const char* units = {}) {
  if (value) w.number(key, *value, 0, units != nullptr ? units : "");
}

}  // namespace

std::string format_opm(const OpmMessage& opm) {
  KvnWriter w;
  const astro::TimeScale scale = opm.metadata.time_system;
  // Header (table 3-1): the version, then its comments.
  w.keyword("CCSDS_OPM_VERS", "3.0");
  w.comments(opm.header.comments);
  if (opm.header.classification) w.keyword("CLASSIFICATION", *opm.header.classification);
  w.epoch("CREATION_DATE", opm.header.creation_date, astro::TimeScale::UTC);
  w.keyword("ORIGINATOR", opm.header.originator);
  if (opm.header.message_id) w.keyword("MESSAGE_ID", *opm.header.message_id);
  w.blank();
  // Metadata (table 3-2).
  w.comments(opm.metadata.comments);
  w.keyword("OBJECT_NAME", opm.metadata.object_name);
  w.keyword("OBJECT_ID", opm.metadata.object_id);
  w.keyword("CENTER_NAME", opm.metadata.center_name);
  w.keyword("REF_FRAME", opm.metadata.ref_frame);
  if (opm.metadata.ref_frame_epoch)
    w.epoch("REF_FRAME_EPOCH", *opm.metadata.ref_frame_epoch, scale);
  w.keyword("TIME_SYSTEM", astro::to_string(scale));
  w.blank();
  // Data (table 3-3): state vector, Keplerian elements, spacecraft, covariance, maneuvers.
  w.comments(opm.state_comments);
  w.epoch("EPOCH", opm.state.epoch, scale);
  static constexpr const char* kPosition[3] = {"X", "Y", "Z"};
  static constexpr const char* kVelocity[3] = {"X_DOT", "Y_DOT", "Z_DOT"};
  for (int axis = 0; axis < 3; ++axis)
    w.number(kPosition[axis], opm.state.position_m[axis], 3, "km");
  for (int axis = 0; axis < 3; ++axis) {
    w.number(kVelocity[axis], opm.state.velocity_mps[axis], 3, "km/s");
  }
  if (opm.keplerian) {
    const OpmKeplerianElements& k = *opm.keplerian;
    w.blank();
    w.comments(k.comments);
    w.number("SEMI_MAJOR_AXIS", k.semi_major_axis_m, 3, "km");
    w.number("ECCENTRICITY", k.eccentricity, 0);
    w.number("INCLINATION", k.inclination_deg, 0, "deg");
    w.number("RA_OF_ASC_NODE", k.raan_deg, 0, "deg");
    w.number("ARG_OF_PERICENTER", k.arg_pericenter_deg, 0, "deg");
    require(k.true_anomaly_deg.has_value() != k.mean_anomaly_deg.has_value(),
            "exactly one of the true and the mean anomaly");
    optional_number(w, "TRUE_ANOMALY", k.true_anomaly_deg, "deg");
    optional_number(w, "MEAN_ANOMALY", k.mean_anomaly_deg, "deg");
    w.number("GM", k.gm_m3ps2, 9, "km**3/s**2");
  }
  if (!opm.spacecraft.empty()) {
    const SpacecraftParameters& s = opm.spacecraft;
    w.blank();
    w.comments(s.comments);
    optional_number(w, "MASS", s.mass_kg, "kg");
    optional_number(w, "SOLAR_RAD_AREA", s.solar_rad_area_m2, "m**2");
    optional_number(w, "SOLAR_RAD_COEFF", s.solar_rad_coeff);
    optional_number(w, "DRAG_AREA", s.drag_area_m2, "m**2");
    optional_number(w, "DRAG_COEFF", s.drag_coeff);
  }
  if (opm.covariance) {
    w.blank();
    write_covariance(w, *opm.covariance);
  }
  for (const OpmManeuver& m : opm.maneuvers) {
    require(m.duration_s >= 0.0, "negative MAN_DURATION");
    require(m.delta_mass_kg <= 0.0, "positive MAN_DELTA_MASS");
    w.blank();
    w.comments(m.comments);
    w.epoch("MAN_EPOCH_IGNITION", m.epoch_ignition, scale);
    w.number("MAN_DURATION", m.duration_s, 0, "s");
    w.number("MAN_DELTA_MASS", m.delta_mass_kg, 0, "kg");
    w.keyword("MAN_REF_FRAME", m.ref_frame);
    w.number("MAN_DV_1", m.dv_mps[0], 3, "km/s");
    w.number("MAN_DV_2", m.dv_mps[1], 3, "km/s");
    w.number("MAN_DV_3", m.dv_mps[2], 3, "km/s");
  }
  if (!opm.user_defined.empty()) {
    w.blank();
    for (const auto& [name, value] : opm.user_defined) {
      // KVN keywords are upper-case letters, digits and underscores (7.4.3).
      for (const char c : name) {
        require((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_',
                "USER_DEFINED_" + name + " is not a KVN keyword");
      }
      w.keyword("USER_DEFINED_" + name, value);
    }
  }
  return w.take();
}

OpmMessage opm_from_report(const ManeuverReport& report, const OpmFromReportOptions& options) {
  OpmMessage opm;
  opm.header.version = "3.0";
  opm.header.creation_date = options.creation_date;
  opm.header.originator = options.originator;
  opm.header.message_id =
      report.report_id.empty() ? std::nullopt : std::optional<std::string>(report.report_id);
  opm.header.comments = {"Orbit after the maneuver detected by Argus between " +
                             report.detected_before.to_utc_iso(3) + " and " +
                             report.detected_after.to_utc_iso(3),
                         "model " + report.model + ", total dv " +
                             detail::format_scaled_number(report.dv_total_mps, 0) + " m/s"};
  opm.metadata.object_name = options.object_name.empty() ? report.object_id : options.object_name;
  opm.metadata.object_id = report.object_id;
  opm.metadata.center_name = "EARTH";
  opm.metadata.ref_frame = oem_ref_frame(report.post_state.frame);
  opm.metadata.time_system = astro::TimeScale::UTC;
  opm.state = report.post_state.state;
  if (report.post_state.covariance) {
    CcsdsCovariance covariance;
    covariance.matrix = *report.post_state.covariance;
    opm.covariance = covariance;
  }
  for (std::size_t i = 0; i < report.burns.size(); ++i) {
    const Burn& burn = report.burns[i];
    OpmManeuver m;
    m.comments.push_back("Burn " + std::to_string(i + 1) + " of " +
                         std::to_string(report.burns.size()) +
                         ", estimated: executed before EPOCH, dv in the RTN frame of the state "
                         "at ignition");
    m.comments.push_back("MAN_DELTA_MASS unknown to Argus (no spacecraft mass), written as 0");
    m.epoch_ignition = burn.start;
    m.duration_s = burn.duration_s;
    m.delta_mass_kg = 0.0;
    m.ref_frame = "RTN";
    m.dv_mps = burn.dv_rtn_mps;
    opm.maneuvers.push_back(std::move(m));
  }
  return opm;
}

std::string format_opm_report(const ManeuverReport& report, const OpmFromReportOptions& options) {
  return format_opm(opm_from_report(report, options));
}

}  // namespace argus::io
