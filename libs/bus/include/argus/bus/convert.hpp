#pragma once
// Records (argus/io/records.hpp) <-> the C types idlc generates from proto/argus.idl (argus.h).
// No DDS calls here: everything is testable on plain structs.
//
// Writing: a *Sample object builds the wire struct of one record, with its sequences pointing
// into storage the object owns (so nothing is allocated through Cyclone and nothing must be
// freed); it throws EncodeError for anything the IDL cannot hold (strings over their bound,
// too many burns or alternatives). It is neither copyable nor movable (it points into itself).
//
// Reading: to_record() validates a received struct and returns either the record or a
// ConversionError with a stable reason code (same vocabulary as io::ParseError):
//   "bad-string"      a bounded string without its terminating NUL
//   "missing-field"   an empty key (object_id, report_id)
//   "unknown-frame"   / "unknown-time-scale": an enumerator this build does not know
//   "non-finite"      NaN or infinity in any floating-point member
//   "bad-covariance"  a covariance that is neither empty nor 21 values, or a negative variance
//   "bad-sequence"    a sequence longer than its IDL bound, or with a null buffer
//   "inconsistent-report" report_json names another report or object than the typed fields
//   "bad-elements"    an element set outside SGP4's domain (eccentricity not in [0, 1), mean
//                     motion <= 0, inclination not in [0, 180] deg, classification not U/C/S,
//                     epoch year not 1957..2099 or day of year not in [1, 367))
//   "inconsistent-element-set" object_id is not the catalog number, or epoch_tai_ns is not the
//                     TLE epoch (year, day) within 1 ms
// Cyclone refuses to serialize out-of-range enums and over-long sequences, but a foreign or
// buggy peer is not Cyclone, and the reader must never crash on what arrives.
#include <array>
#include <cstdint>
#include <string>
#include <variant>

#include "argus.h"
#include "argus/bus/error.hpp"
#include "argus/io/records.hpp"
#include "argus/io/tle.hpp"

namespace argus::bus {

struct ConversionError {
  std::string object_id;  // as far as it could be read (may be empty)
  std::string reason;     // stable code, see above
  std::string detail;     // for people: which member, which value
};

template <class Record>
using Converted = std::variant<Record, ConversionError>;

// Lower triangle of a symmetric 6x6, row by row: (0,0), (1,0), (1,1), (2,0), ... (5,5).
// The order of DESIGN.md's JSON covariance and of the IDL's covariance sequences.
inline constexpr std::size_t kCovarianceLength = 21;
std::array<double, kCovarianceLength> lower_triangle(const astro::Matrix6d& matrix);
astro::Matrix6d from_lower_triangle(const double* values);

class OrbitStateSample {
 public:
  explicit OrbitStateSample(const io::StateRecord& record);
  OrbitStateSample(const OrbitStateSample&) = delete;
  OrbitStateSample& operator=(const OrbitStateSample&) = delete;
  const argus_OrbitState& get() const { return sample_; }

 private:
  std::array<double, kCovarianceLength> covariance_{};
  double drag_m2kg_ = 0.0;
  double srp_m2kg_ = 0.0;
  argus_OrbitState sample_{};
};

Converted<io::StateRecord> to_record(const argus_OrbitState& sample);

class ManeuverReportSample {
 public:
  // report_json is io::format_report_line(report), the text the store holds. Throws
  // std::invalid_argument for a non-finite number (as the store refuses it).
  explicit ManeuverReportSample(const io::ManeuverReport& report);
  ManeuverReportSample(const ManeuverReportSample&) = delete;
  ManeuverReportSample& operator=(const ManeuverReportSample&) = delete;
  const argus_ManeuverReport& get() const { return sample_; }

 private:
  static constexpr std::size_t kMaxBurns = 2;         // sequence<Burn, 2>
  static constexpr std::size_t kMaxAlternatives = 8;  // sequence<ModelAlternative, 8>
  struct BurnStorage {
    double accel_mps2 = 0.0;
    double sigma_start_s = 0.0;
    double sigma_duration_s = 0.0;
    std::array<double, 3> sigma_dv_rtn_mps{};
    double sigma_accel_mps2 = 0.0;
  };
  std::array<argus_Burn, kMaxBurns> burns_{};
  std::array<BurnStorage, kMaxBurns> burn_storage_{};
  std::array<argus_ModelAlternative, kMaxAlternatives> alternatives_{};
  std::array<double, kCovarianceLength> post_covariance_{};
  std::string report_json_;
  argus_ManeuverReport sample_{};
};

// The typed fields are authoritative for every member they mirror: they carry the exact binary
// values (metres, TAI nanoseconds), whereas report_json has the text forms of DESIGN.md (km, UTC
// ISO strings) that round to fewer digits. report_json, when it parses as a report, supplies the
// members the IDL does not type (fit.method, and extension members such as "reentry"); when it
// is empty or does not parse, the record is built from the typed fields alone and
// `used_report_json` (if given) is set false.
Converted<io::ManeuverReport> to_record(const argus_ManeuverReport& sample,
                                        bool* used_report_json = nullptr);

class TrackEventSample {
 public:
  explicit TrackEventSample(const io::TrackEvent& event);
  TrackEventSample(const TrackEventSample&) = delete;
  TrackEventSample& operator=(const TrackEventSample&) = delete;
  const argus_TrackEvent& get() const { return sample_; }

 private:
  std::int64_t epoch_tai_ns_ = 0;
  std::string detail_;
  argus_TrackEvent sample_{};
};

Converted<io::TrackEvent> to_record(const argus_TrackEvent& sample);

// What travels on the ElementSet topic: a TLE (or SGP4 OMM) with the producer's bookkeeping.
struct ElementSetRecord {
  io::Tle tle;  // line_number is not carried (0 on receipt)
  std::string source;
  std::uint64_t od_sequence = 0;
};

class ElementSetSample {
 public:
  explicit ElementSetSample(const ElementSetRecord& record);
  ElementSetSample(const ElementSetSample&) = delete;
  ElementSetSample& operator=(const ElementSetSample&) = delete;
  const argus_ElementSet& get() const { return sample_; }

 private:
  argus_ElementSet sample_{};
};

Converted<ElementSetRecord> to_record(const argus_ElementSet& sample);

}  // namespace argus::bus
