#pragma once
// The syntax layer of the ODM readers: KVN (502.0-B-3 sect. 7) and XML (sect. 8) are both turned
// into the same RawMessage of "keyword = value [units]" entries, each with its line, so that one
// semantic layer (ccsds_read.cpp) checks and converts both notations alike.
#include <string>
#include <string_view>
#include <vector>

#include "argus/io/ccsds.hpp"

namespace argus::io::detail {

struct RawEntry {
  std::string keyword;  // "EPOCH", "X", "COMMENT", "USER_DEFINED_ABC"...
  std::string value;    // trimmed
  std::string units;    // from "[km]" (KVN) or units="km" (XML); empty when absent
  std::size_t line = 0;
};

// One OEM ephemeris data line: EPOCH X Y Z X_DOT Y_DOT Z_DOT [X_DDOT Y_DDOT Z_DDOT].
struct RawStateLine {
  std::vector<RawEntry> values;  // keyword = field name
  std::size_t line = 0;
};

// One OEM covariance matrix: EPOCH, COV_REF_FRAME, comments, then 21 numbers.
struct RawCovariance {
  std::vector<RawEntry> entries;  // EPOCH, COV_REF_FRAME, COMMENT
  std::vector<RawEntry> values;   // keyword = CX_X, CY_X, ... (row by row of the lower triangle)
  std::size_t line = 0;
};

struct RawSegment {
  std::vector<RawEntry> metadata;
  std::vector<RawEntry> data;  // OPM/OMM data keywords, and OEM data comments
  std::vector<RawStateLine> states;
  std::vector<RawCovariance> covariances;
  std::size_t line = 0;
};

enum class OdmKind { Opm, Omm, Oem };

struct RawMessage {
  OdmKind kind = OdmKind::Opm;
  RawEntry version;  // CCSDS_xxx_VERS
  std::vector<RawEntry> header;
  std::vector<RawSegment> segments;  // OPM/OMM: exactly one
};

[[noreturn]] void fail(const char* reason, std::string_view keyword, std::size_t line,
                       const std::string& detail);

// The 21 covariance keywords, row by row of the lower triangle (table 3-3).
extern const char* const kCovarianceKeywords[21];
// OEM data line fields in order.
extern const char* const kStateFields[10];

std::vector<RawMessage> lex_kvn(std::string_view text);
std::vector<RawMessage> lex_xml(std::string_view text);
bool looks_like_xml(std::string_view text);

OpmMessage build_opm(const RawMessage& raw);
OmmMessage build_omm(const RawMessage& raw);
OemMessage build_oem(const RawMessage& raw);

// Numbers and epochs, shared with the writer and the tests of round trips.
// A CCSDS number (7.5.4-7.5.7) times 10^decimal_shift, rounded once from the decimal text.
double parse_scaled_number(const RawEntry& entry, int decimal_shift);
astro::Epoch parse_odm_epoch(const RawEntry& entry, astro::TimeScale scale);
// The shortest text that reads back (through parse_scaled_number with -decimal_shift) to `value`.
std::string format_scaled_number(double value, int decimal_shift);

}  // namespace argus::io::detail
