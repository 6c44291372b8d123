#pragma once
// Two-Line Element sets (NORAD/Space-Track format, as in Hoots & Roehrich, Spacetrack Report #3,
// and Vallado et al., AIAA 2006-6753, "TLE format"): parsing of single sets and of whole files.
//
// Accepted: two-line sets, three-line sets (a name line before line 1, with or without the
// "0 " prefix Space-Track writes), blank lines and '#' comment lines between sets, CRLF line
// ends, alpha-5 catalog numbers ("A0001" = 100001), history files with any number of sets.
// Every rejection says where: the line number in the file, the 1-based column, the field, and for
// checksums the expected and the actual digit.
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "argus/astro/sgp4.hpp"
#include "argus/astro/time.hpp"
#include "argus/io/errors.hpp"

namespace argus::io {

// One element set, with every field as the TLE writes it (TLE units: degrees, revolutions per
// day, Earth radii).
struct Tle {
  std::string name;                      // from the name line; empty for a two-line set
  std::uint32_t catalog_number = 0;      // NORAD id, alpha-5 decoded
  char classification = 'U';             // U, C or S
  std::string international_designator;  // "58002B" (trimmed; may be empty)
  int epoch_year = 0;                    // four digits: 57..99 -> 19xx, 00..56 -> 20xx
  double epoch_day_of_year = 0.0;        // 1.0 = January 1, 00:00 UTC
  double mean_motion_dot_revpd2 = 0.0;   // first derivative of mean motion / 2 [rev/day^2]
  double mean_motion_ddot_revpd3 = 0.0;  // second derivative / 6 [rev/day^3]
  double bstar_per_earth_radii = 0.0;    // B* drag term
  int ephemeris_type = 0;
  int element_set_number = 0;
  double inclination_deg = 0.0;
  double raan_deg = 0.0;
  double eccentricity = 0.0;
  double arg_perigee_deg = 0.0;
  double mean_anomaly_deg = 0.0;
  double mean_motion_revpd = 0.0;  // Kozai mean motion [rev/day]
  int revolution_number = 0;
  std::size_t line_number = 0;  // 1-based line of "line 1" in its file (0 when parsed alone)

  // The epoch as an instant (UTC calendar -> TAI through the leap-second table; tle_epoch.cpp).
  astro::Epoch epoch() const;
  // UTC days since 1949-12-31T00:00Z, the epoch count SGP4 takes.
  double epoch_days_since_1950() const;
};

// A TLE that cannot be read. reason(): "tle-checksum", "tle-length", "tle-field",
// "tle-line-number", "tle-catalog-mismatch", "tle-missing-line"; field(): the field name.
class TleError : public ParseError {
 public:
  TleError(std::string reason, std::string field, std::size_t line_number, std::size_t column,
           const std::string& detail);
  std::size_t line_number() const { return line_number_; }  // 1-based line in the file (0: n/a)
  std::size_t column() const { return column_; }            // 1-based column in that line
  const std::string& detail() const { return detail_; }     // the message without the location

 private:
  std::size_t line_number_;
  std::size_t column_;
  std::string detail_;
};

struct TleParseOptions {
  // Reject a line whose column-69 checksum does not match (sum of digits, '-' counts 1, mod 10).
  bool verify_checksum = true;
};

// The checksum digit of one TLE line, over its first 68 columns.
int tle_checksum(std::string_view line);

// Alpha-5 catalog numbers: "12345" -> 12345, "A0001" -> 100001 (letters A..Z without I and O
// stand for 10..33). Leading blanks are allowed. nullopt for anything else.
std::optional<std::uint32_t> parse_alpha5(std::string_view text);
// The five-character form: numbers below 100000 as digits, up to 339999 in alpha-5.
std::optional<std::string> format_alpha5(std::uint32_t catalog_number);

// One set from its two lines (and optional name). `first_line_number` is the file line of
// `line1`, for error messages. Throws TleError.
Tle parse_tle(std::string_view line1, std::string_view line2, const TleParseOptions& options = {},
              std::size_t first_line_number = 0);
Tle parse_tle(std::string_view name, std::string_view line1, std::string_view line2,
              const TleParseOptions& options = {}, std::size_t first_line_number = 0);

// Streams a TLE file set by set; a bad set is reported with its line number and the reader goes
// on with the next one.
class TleReader {
 public:
  struct Rejected {
    std::size_t line_number = 0;  // 1-based
    TleError error;
  };
  using Item = std::variant<Tle, Rejected>;

  explicit TleReader(std::istream& in, TleParseOptions options = {}) : in_(in), options_(options) {}
  // Next set, parsed or rejected; nullopt at end of input.
  std::optional<Item> next();

 private:
  bool read_line(std::string& line);  // next line without its line end; false at end
  std::istream& in_;
  TleParseOptions options_;
  std::size_t line_number_ = 0;
  std::string pending_;  // a line read ahead
  bool has_pending_ = false;
};

// Everything in a file: the sets in file order and the rejections.
struct TleFile {
  std::vector<Tle> element_sets;
  std::vector<TleReader::Rejected> rejected;
};
TleFile read_tle_file(std::istream& in, const TleParseOptions& options = {});

// TLE fields -> SGP4 mean elements (radians, rad/min; Vallado 2006 twoline2rv conversions).
astro::Sgp4Elements to_sgp4_elements(const Tle& tle);

}  // namespace argus::io
