#pragma once
// CCSDS Orbit Data Messages (CCSDS 502.0-B-3, April 2023; "the blue book"): readers of the Orbit
// Parameter Message (OPM, sect. 3), the Orbit Mean-Elements Message (OMM, sect. 4) and the Orbit
// Ephemeris Message (OEM, sect. 5), in KVN (sect. 7) and in XML (sect. 8, the NDM/XML schema of
// CCSDS 505.0-B-3), and a writer of the OPM in KVN. Versions 2.0 and 3.0 are read (3.0 only adds
// optional header keywords: CLASSIFICATION, MESSAGE_ID).
//
// Reading is strict. A message with a keyword the blue book's tables do not list for its place,
// a mandatory keyword missing, a keyword twice, a value that is not a number or not an epoch, a
// unit annotation ("[km]", units="km") other than the one the table prescribes, an incomplete
// covariance matrix, an OPM maneuver without all its seven keywords, an OEM data line without
// 7 or 10 values or with epochs that go backwards, or an unknown TIME_SYSTEM is rejected with a
// CcsdsError naming the reason, the 1-based line and the keyword. XML files are parsed whole by
// tinyxml2 (they are small; its line numbers locate the errors).
//
// Values are held in SI (m, m/s, m/s^2, m^2..., kg, s) and epochs as astro::Epoch, read on the
// message's TIME_SYSTEM (UTC, TAI, TT or GPS; 7.5.10 formats "YYYY-MM-DDThh:mm:ss[.d...][Z]" and
// "YYYY-DDDThh:mm:ss[.d...][Z]"), to the nanosecond. Units are converted on the decimal text (the
// exponent is shifted), so "6503.514" km is exactly the double nearest 6503514 m and a message
// written by format_opm reads back bit for bit.
//
// The frame texts (CENTER_NAME, REF_FRAME, COV_REF_FRAME, MAN_REF_FRAME) are kept as written:
// every blue-book example reads, including its Mars-centred OEM. Only the conversions to Argus
// records (to_state_record, to_state_records, to_tle) require an Earth-centred frame Argus knows
// and reject the rest with the line of the offending keyword (earth_frame below).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "argus/astro/state.hpp"
#include "argus/astro/time.hpp"
#include "argus/io/errors.hpp"
#include "argus/io/records.hpp"
#include "argus/io/tle.hpp"

namespace argus::io {

// Stable reason codes of CcsdsError (ParseError::reason()).
namespace ccsds_reason {
inline constexpr char kSyntax[] = "ccsds-syntax";  // not "KEYWORD = value", bad data line, bad XML
inline constexpr char kUnknownKeyword[] = "ccsds-unknown-keyword";  // not allowed here
inline constexpr char kMissingKeyword[] = "ccsds-missing-keyword";
inline constexpr char kDuplicateKeyword[] = "ccsds-duplicate-keyword";
inline constexpr char kBadNumber[] = "ccsds-bad-number";  // not a number, or not finite in SI
inline constexpr char kBadEpoch[] = "ccsds-bad-epoch";
inline constexpr char kBadUnits[] = "ccsds-bad-units";
inline constexpr char kBadValue[] = "ccsds-bad-value";  // out of range (negative mass, e >= 1...)
inline constexpr char kBadCovariance[] = "ccsds-bad-covariance";  // incomplete, negative variance
inline constexpr char kEpochOrder[] = "ccsds-epoch-order";        // OEM epochs not increasing
inline constexpr char kTimeSystem[] = "ccsds-unsupported-time-system";
inline constexpr char kFrame[] = "ccsds-unsupported-frame";     // for conversion to Argus records
inline constexpr char kCenter[] = "ccsds-unsupported-center";   // for conversion to Argus records
inline constexpr char kTheory[] = "ccsds-unsupported-theory";   // OMM not SGP4, for to_tle
inline constexpr char kWrongMessage[] = "ccsds-wrong-message";  // an OEM where an OPM was asked
}  // namespace ccsds_reason

class CcsdsError : public ParseError {
 public:
  CcsdsError(std::string reason, std::string keyword, std::size_t line_number,
             const std::string& detail);
  std::size_t line_number() const { return line_number_; }  // 1-based (0: the message as a whole)
  const std::string& keyword() const { return field(); }    // e.g. "MAN_DV_2", "EPOCH"
  const std::string& detail() const { return detail_; }     // what() without the location

 private:
  std::size_t line_number_;
  std::string detail_;
};

struct CcsdsHeader {
  std::string version;  // "2.0", "3.0"
  std::vector<std::string> comments;
  std::optional<std::string> classification;  // 3.0
  astro::Epoch creation_date;                 // always UTC (7.5.10)
  std::string originator;
  std::optional<std::string> message_id;  // 3.0
};

// The metadata common to the three messages (tables 3-2, 4-2, 5-3).
struct OdmMetadata {
  std::vector<std::string> comments;
  std::string object_name;
  std::string object_id;
  std::string center_name;
  std::string ref_frame;
  std::optional<astro::Epoch> ref_frame_epoch;
  astro::TimeScale time_system = astro::TimeScale::UTC;
  // Lines of CENTER_NAME and REF_FRAME, so that a conversion can say where the frame came from.
  std::size_t center_name_line = 0;
  std::size_t ref_frame_line = 0;
};

// A 6x6 position/velocity covariance (lower triangle in the message), SI: m^2, m^2/s, m^2/s^2.
struct CcsdsCovariance {
  std::vector<std::string> comments;
  std::optional<astro::Epoch> epoch;  // OEM only (EPOCH of the matrix)
  std::string ref_frame;              // COV_REF_FRAME; empty: the metadata's REF_FRAME
  astro::Matrix6d matrix = astro::Matrix6d::Zero();
  std::size_t line_number = 0;  // of its first line (EPOCH in an OEM, COV_REF_FRAME or CX_X)
};

struct OpmKeplerianElements {
  std::vector<std::string> comments;
  double semi_major_axis_m = 0.0;
  double eccentricity = 0.0;
  double inclination_deg = 0.0;
  double raan_deg = 0.0;
  double arg_pericenter_deg = 0.0;
  std::optional<double> true_anomaly_deg;  // exactly one of the two anomalies
  std::optional<double> mean_anomaly_deg;
  double gm_m3ps2 = 0.0;
};

struct SpacecraftParameters {
  std::vector<std::string> comments;
  std::optional<double> mass_kg;
  std::optional<double> solar_rad_area_m2;
  std::optional<double> solar_rad_coeff;
  std::optional<double> drag_area_m2;
  std::optional<double> drag_coeff;
  bool empty() const {
    return comments.empty() && !mass_kg && !solar_rad_area_m2 && !solar_rad_coeff &&
           !drag_area_m2 && !drag_coeff;
  }
};

// One OPM maneuver block (table 3-3): all seven keywords are mandatory in a block.
struct OpmManeuver {
  std::vector<std::string> comments;
  astro::Epoch epoch_ignition;  // MAN_EPOCH_IGNITION
  double duration_s = 0.0;      // MAN_DURATION, 0 for an impulse
  double delta_mass_kg = 0.0;   // MAN_DELTA_MASS (<= 0)
  std::string ref_frame;        // MAN_REF_FRAME: RTN, RSW, TNW, or an inertial frame
  Eigen::Vector3d dv_mps = Eigen::Vector3d::Zero();  // MAN_DV_1..3
  std::size_t line_number = 0;                       // of MAN_EPOCH_IGNITION
};

struct OpmMessage {
  CcsdsHeader header;
  OdmMetadata metadata;
  std::vector<std::string> state_comments;
  astro::CartesianState state;  // SI, in metadata.ref_frame
  std::size_t epoch_line = 0;
  std::optional<OpmKeplerianElements> keplerian;
  SpacecraftParameters spacecraft;
  std::optional<CcsdsCovariance> covariance;
  std::vector<OpmManeuver> maneuvers;
  std::map<std::string, std::string> user_defined;  // USER_DEFINED_x = value (x as key)
};

struct OmmMeanElements {
  std::vector<std::string> comments;
  astro::Epoch epoch;
  std::optional<double> semi_major_axis_m;  // exactly one of SEMI_MAJOR_AXIS ...
  std::optional<double> mean_motion_revpd;  // ... and MEAN_MOTION [rev/day]
  double eccentricity = 0.0;
  double inclination_deg = 0.0;
  double raan_deg = 0.0;
  double arg_pericenter_deg = 0.0;
  double mean_anomaly_deg = 0.0;
  std::optional<double> gm_m3ps2;
};

// TLE-related parameters (table 4-3), in the units a TLE uses.
struct OmmTleParameters {
  std::vector<std::string> comments;
  int ephemeris_type = 0;
  char classification_type = 'U';
  std::optional<std::uint32_t> norad_cat_id;
  int element_set_no = 0;
  int rev_at_epoch = 0;
  std::optional<double> bstar_per_earth_radii;    // BSTAR (SGP4)
  std::optional<double> bterm_m2kg;               // BTERM (SGP4-XP)
  double mean_motion_dot_revpd2 = 0.0;            // as in a TLE: ndot/2 (4.2.4.7 note 2)
  std::optional<double> mean_motion_ddot_revpd3;  // as in a TLE: nddot/6
  std::optional<double> agom_m2kg;                // AGOM (SGP4-XP)
};

struct OmmMessage {
  CcsdsHeader header;
  OdmMetadata metadata;
  std::string mean_element_theory;  // "SGP4", "SGP/SGP4", "DSST", ...
  OmmMeanElements mean;
  std::size_t epoch_line = 0;
  SpacecraftParameters spacecraft;
  std::optional<OmmTleParameters> tle;
  std::optional<CcsdsCovariance> covariance;
  std::map<std::string, std::string> user_defined;
};

// One OEM segment: a metadata block, its ephemeris data lines and optional covariances.
struct OemEphemeris {
  OdmMetadata metadata;
  astro::Epoch start_time;
  std::optional<astro::Epoch> useable_start_time;
  std::optional<astro::Epoch> useable_stop_time;
  astro::Epoch stop_time;
  std::optional<std::string> interpolation;
  std::optional<int> interpolation_degree;
  std::vector<std::string> data_comments;
  std::vector<astro::CartesianState> states;        // SI, in metadata.ref_frame
  std::vector<std::size_t> state_lines;             // line of each state (its EPOCH in XML)
  std::vector<Eigen::Vector3d> accelerations_mps2;  // empty, or one per state
  std::vector<CcsdsCovariance> covariances;
  std::size_t line_number = 0;  // of META_START (KVN) or <segment> (XML)
};

struct OemMessage {
  CcsdsHeader header;
  std::vector<OemEphemeris> segments;
};

using OdmMessage = std::variant<OpmMessage, OmmMessage, OemMessage>;

// A whole document: one KVN message (recognised by its CCSDS_xxx_VERS line), or an XML file
// whose root is <opm>, <omm>, <oem> or an <ndm> combining several of them (8.12). Throws
// CcsdsError.
std::vector<OdmMessage> parse_odm_document(std::string_view text);
// One message of the given kind, KVN or XML; an <ndm> must hold exactly that one message.
OpmMessage parse_opm(std::string_view text);
OmmMessage parse_omm(std::string_view text);
OemMessage parse_oem(std::string_view text);

// The Argus frame of an ODM frame: CENTER_NAME EARTH with REF_FRAME GCRF, ICRF (taken as GCRF:
// the geocentric ICRS), EME2000 (also J2000), TEME, or ITRF in any realisation (ITRF, ITRF2000,
// ITRF-97, ITRF1997, ITRF2014...). Anything else throws CcsdsError kFrame/kCenter at the line of
// REF_FRAME/CENTER_NAME.
astro::Frame earth_frame(const OdmMetadata& metadata);
// The frame text alone (no centre check); nullopt when unknown.
std::optional<astro::Frame> odm_frame(std::string_view ref_frame);

// Conversions to the pipeline's inputs. The covariance must be in REF_FRAME (COV_REF_FRAME absent
// or naming the same frame), else CcsdsError kFrame. drag_m2kg = DRAG_COEFF * DRAG_AREA / MASS and
// srp_m2kg = SOLAR_RAD_COEFF * SOLAR_RAD_AREA / MASS when all three are given. source names the
// message ("OPM JAXA"); epoch_scale is the TIME_SYSTEM.
StateRecord to_state_record(const OpmMessage& opm);
// Every state of every segment, in message order; a state gets the covariance whose EPOCH equals
// its epoch (to the nanosecond), if any.
std::vector<StateRecord> to_state_records(const OemMessage& oem);
// An OMM with MEAN_ELEMENT_THEORY SGP4 (or "SGP/SGP4", as the blue book's example writes), EARTH,
// TEME, UTC, MEAN_MOTION, NORAD_CAT_ID and BSTAR carries exactly a TLE's fields (4.2.4.6-7): the
// Tle that SGP4 can use. Throws CcsdsError otherwise.
Tle to_tle(const OmmMessage& omm);

// OPM 3.0 KVN (table 3-1 order). Numbers are written in scientific notation with the shortest
// mantissa that reads back to the same double (e.g. "6.503514e+03" km), so that parse_opm gives
// back every SI value bit for bit; epochs with 9 decimals of the second. Throws
// std::invalid_argument for non-finite numbers, empty mandatory values or control characters.
std::string format_opm(const OpmMessage& opm);

struct OpmFromReportOptions {
  std::string originator = "ARGUS";
  astro::Epoch creation_date;  // CREATION_DATE; the caller passes "now"
  std::string object_name;     // OBJECT_NAME; empty: the report's object_id
};
// The orbit a maneuver report leaves (DESIGN.md: post_state), as an OPM with one maneuver block
// per burn: MAN_EPOCH_IGNITION = burn start, MAN_DURATION = duration_s, MAN_DELTA_MASS = 0 (Argus
// does not know the mass; 0 is allowed by 502.0-B-3 table 3-3 "<= 0"), MAN_REF_FRAME = RTN,
// MAN_DV_1..3 = dv_rtn_mps in km/s. The covariance of post_state, if any, is written too. The
// burns precede the state's epoch (they explain how the object got there); a COMMENT says so.
OpmMessage opm_from_report(const ManeuverReport& report, const OpmFromReportOptions& options);
std::string format_opm_report(const ManeuverReport& report, const OpmFromReportOptions& options);

}  // namespace argus::io
