#pragma once
// CCSDS Orbit Ephemeris Message (OEM) in KVN, version 2.0: the writer. CCSDS 502.0-B-2 (Orbit
// Data Messages, 2009) sect. 5 and 7; the layout also matches 502.0-B-3 (2023) sect. 5, whose
// keyword tables for the OEM header and metadata are the same apart from the optional
// CLASSIFICATION and MESSAGE_ID header keywords that 3.0 added (not written here).
//
// The message written is:
//
//   CCSDS_OEM_VERS       = 2.0
//   COMMENT ...                           (header comments, optional)
//   CREATION_DATE        = 2026-03-01T12:00:00
//   ORIGINATOR           = ARGUS
//
//   META_START                            (one metadata block per segment)
//   COMMENT ...                           (metadata comments, optional)
//   OBJECT_NAME          = ...
//   OBJECT_ID            = ...
//   CENTER_NAME          = EARTH
//   REF_FRAME            = GCRF           (from astro::Frame: GCRF, EME2000, TEME, ITRF)
//   TIME_SYSTEM          = UTC
//   START_TIME           = <first epoch>
//   USEABLE_START_TIME   = ...            (optional)
//   USEABLE_STOP_TIME    = ...            (optional)
//   STOP_TIME            = <last epoch>
//   INTERPOLATION        = HERMITE        (optional, with INTERPOLATION_DEGREE)
//   INTERPOLATION_DEGREE = 7
//   META_STOP
//   COMMENT ...                           (ephemeris data comments, optional)
//
//   <epoch> <x> <y> <z> <x_dot> <y_dot> <z_dot>     (km, km/s; 502.0-B-2 5.2.4, 7.7.2)
//
// Keywords follow the order of the blue book's tables 5-2 and 5-3 (7.4.8 makes it fixed). Epochs
// are "YYYY-MM-DDThh:mm:ss.d..d" (7.5.10) on UTC with OemFormat::epoch_decimals digits and no
// "Z"; CREATION_DATE is written to the second. Numbers are fixed-point (7.5.6), with at most 16
// digits: a value whose integer part leaves fewer digits than the requested decimals is written
// with fewer decimals. Blank lines (meaningless by 7.3.5) separate the header, each metadata
// block and each block of data lines. No covariance section is written (it is optional, 5.2.5).
//
// 502.0-B-2 5.1.3 calls an OEM "orbit data for a single object"; a message with segments of
// several objects (as `argus propagate --format oem` writes for a multi-object input) is an
// Argus convenience that most readers accept, since each segment names its object; split it per
// object when exchanging with a strict partner.
#include <optional>
#include <string>
#include <vector>

#include "argus/astro/state.hpp"
#include "argus/astro/time.hpp"

namespace argus::io {

struct OemHeader {
  astro::Epoch creation_date;  // CREATION_DATE, UTC, written to the second
  std::string originator;      // ORIGINATOR, e.g. "ARGUS"
  std::vector<std::string> comments;
};

struct OemInterpolation {
  std::string method;  // "HERMITE", "LAGRANGE", "LINEAR"
  int degree = 0;      // INTERPOLATION_DEGREE (mandatory with INTERPOLATION)
};

// One metadata block and its ephemeris data lines.
struct OemSegment {
  std::string object_name;
  std::string object_id;
  std::string center_name = "EARTH";
  astro::Frame frame = astro::Frame::GCRF;  // the frame the states are expressed in
  std::optional<astro::Epoch> useable_start;
  std::optional<astro::Epoch> useable_stop;
  std::optional<OemInterpolation> interpolation;
  std::vector<std::string> metadata_comments;  // after META_START
  std::vector<std::string> data_comments;      // after META_STOP, before the data lines
  // SI (m, m/s), in `frame`, strictly increasing epochs; START_TIME and STOP_TIME are the first
  // and last epochs.
  std::vector<astro::CartesianState> states;
};

struct OemFormat {
  int epoch_decimals = 6;     // digits of the second in epochs (0..9)
  int position_decimals = 6;  // digits after the point of x, y, z [km]
  int velocity_decimals = 9;  // of x_dot, y_dot, z_dot [km/s]
};

// The REF_FRAME value of a frame: "GCRF", "EME2000", "TEME", "ITRF" (the generic name of the
// latest ITRS realisation; 502.0-B-2 annex A lists only dated ones such as ITRF2000).
std::string oem_ref_frame(astro::Frame frame);

// The header lines, then one segment (metadata block and data lines). Both end with a newline.
// Throw std::invalid_argument for a message the blue book forbids: an empty mandatory value
// (7.5.1), a value or comment with a control character or a line over 254 characters (7.3.2,
// 7.3.4), a segment without states or with epochs that do not strictly increase as written, a
// useable span outside START_TIME..STOP_TIME or reversed, an interpolation degree < 1, a
// non-finite number, or a number too large for 16 digits.
std::string format_oem_header(const OemHeader& header);
std::string format_oem_segment(const OemSegment& segment, const OemFormat& format = {});

// A whole message: the header and every segment in order. Throws as above, and for no segment.
std::string format_oem(const OemHeader& header, const std::vector<OemSegment>& segments,
                       const OemFormat& format = {});

// The same message in the NDM/XML form (CCSDS 505.0-B-3, 502.0-B-3 sect. 8): <oem id=
// "CCSDS_OEM_VERS" version="2.0"> with <header>, and per segment <metadata> and <data> of
// <stateVector> elements (units="km", "km/s"), numbers and epochs written as in the KVN. Text is
// escaped (&lt; &amp; ...). Throws as format_oem. parse_oem (ccsds.hpp) reads it back.
std::string format_oem_xml(const OemHeader& header, const std::vector<OemSegment>& segments,
                           const OemFormat& format = {});

}  // namespace argus::io
