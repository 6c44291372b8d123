#pragma once
// State JSON Lines (DESIGN.md, "File contract: state JSON Lines"): one OD per line, km and km/s.
//
//   {"object_id":"90001","epoch":"2026-03-01T12:00:00.000000Z","frame":"GCRF",
//    "position_km":[x,y,z],"velocity_kms":[vx,vy,vz],
//    "covariance":[21 numbers],"drag_m2kg":0.01,"srp_m2kg":0.01,"source":"...",
//    "od_sequence":17,"time_scale":"UTC"}
//
// Required: object_id (1..64 bytes, the DDS key bound), epoch (UTC ISO-8601), frame (GCRF,
// EME2000/J2000, TEME, ITRF), position_km, velocity_kms. Optional (absent or null): covariance
// (lower triangle of the 6x6 of (x,y,z,vx,vy,vz) row by row, km^2, km^2/s, km^2/s^2; the record
// holds the full symmetric matrix in m^2, m^2/s, m^2/s^2), drag_m2kg and srp_m2kg (>= 0),
// source, od_sequence (integer >= 0; 0 = unknown), time_scale (the scale the producer's epoch
// came in: UTC, TAI, TT, GPS; the epoch text itself is always UTC). Unknown members are ignored,
// except that a number too large for a double (1e999) rejects the line as "non-finite" wherever
// it stands (JSON has no infinity; NaN and Infinity literals are "bad-json").
//
// Units are converted on the decimal text, not by a double multiply: "6778.137" reads as exactly
// the double nearest 6778137 m, and format_state_line -> parse_state_line gives back every
// number bit for bit. Epochs are written to the microsecond (Epoch::to_utc_iso(6)), so a state
// round-trips to 1 us in time. The DOM functions (state_to_json / state_from_json) hold km as
// doubles, which cannot name every metre double: through them a value may move by one unit in
// the last place. Use the line functions for files.
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "argus/io/errors.hpp"
#include "argus/io/records.hpp"

namespace argus::io {

// One line -> record. Throws ParseError. Unknown members are ignored; values must be finite.
StateRecord parse_state_line(std::string_view line);
// Record -> one line (no trailing newline), full double precision, round-trips exactly.
// Throws std::invalid_argument for a NaN or infinite number (JSON cannot carry them).
std::string format_state_line(const StateRecord& record);
nlohmann::json state_to_json(const StateRecord& record);
StateRecord state_from_json(const nlohmann::json& j);  // throws ParseError

// Streams a JSONL file line by line; blank lines and lines starting with '#' (after optional
// blanks) are skipped. A line that does not parse comes back as Rejected, with its 1-based line
// number and the ParseError, and reading goes on with the next line.
class StateJsonlReader {
 public:
  struct Rejected {
    std::size_t line_number;  // 1-based
    ParseError error;
  };
  struct Item {
    std::size_t line_number;
    std::variant<StateRecord, Rejected> value;
  };
  explicit StateJsonlReader(std::istream& in) : in_(in) {}
  // Next non-blank line, parsed or rejected; nullopt at end of input.
  std::optional<Item> next();

 private:
  std::istream& in_;
  std::size_t line_number_ = 0;
  std::string line_;
};

}  // namespace argus::io
