// TLE parsing (see tle.hpp). Column layout: Vallado et al., AIAA 2006-6753, and the Space-Track
// "Basic Description of the Two Line Element Set Format"; columns below are 1-based as there.
#include "argus/io/tle.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace argus::io {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kMinutesPerDay = 1440.0;
// Revolutions per day -> radians per minute divides by this (Vallado 2006 twoline2rv, xpdotp).
constexpr double kXpdotp = kMinutesPerDay / (2.0 * kPi);

std::string location(std::size_t line_number, std::size_t column) {
  std::string s;
  if (line_number > 0) s += "line " + std::to_string(line_number) + ", ";
  s += "column " + std::to_string(column) + ": ";
  return s;
}

// One TLE line being read, with its file line number for errors.
struct LineView {
  std::string_view text;  // without line end and trailing blanks
  std::size_t line_number;
  int which;  // 1 or 2

  std::string_view columns(std::size_t first, std::size_t last) const {
    return text.substr(first - 1, last - first + 1);
  }
  [[noreturn]] void fail(std::string reason, std::string field, std::size_t column,
                         const std::string& detail) const {
    throw TleError(std::move(reason), std::move(field), line_number, column,
                   "TLE line " + std::to_string(which) + ": " + detail);
  }
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

std::string_view trim_right(std::string_view s) {
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

bool parse_double_text(std::string_view text, double& value) {
  // from_chars takes no leading '+'; TLE fields may carry one.
  bool negative = false;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return false;
  if (negative) value = -value;
  return true;
}

// A decimal field in columns [first, last]; blank is an error.
double decimal_field(const LineView& line, std::size_t first, std::size_t last, const char* field) {
  const std::string_view raw = line.columns(first, last);
  double value = 0.0;
  if (!parse_double_text(trim(raw), value)) {
    line.fail("tle-field", field, first,
              std::string(field) + " \"" + std::string(raw) + "\" is not a number");
  }
  return value;
}

// An integer field; blank reads as `blank_value` when allowed.
int integer_field(const LineView& line, std::size_t first, std::size_t last, const char* field,
                  std::optional<int> blank_value) {
  const std::string_view raw = line.columns(first, last);
  const std::string_view text = trim(raw);
  if (text.empty() && blank_value) return *blank_value;
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    line.fail("tle-field", field, first,
              std::string(field) + " \"" + std::string(raw) + "\" is not an integer");
  }
  return value;
}

// Digits with an implied leading decimal point ("1859667" -> 0.1859667).
double implied_decimal_field(const LineView& line, std::size_t first, std::size_t last,
                             const char* field) {
  const std::string_view raw = line.columns(first, last);
  const std::string_view digits = trim(raw);
  std::array<char, 32> buffer{};
  bool ok = !digits.empty() && digits.size() + 2 < buffer.size();
  for (char c : digits) ok = ok && c >= '0' && c <= '9';
  double value = 0.0;
  if (ok) {
    buffer[0] = '0';
    buffer[1] = '.';
    for (std::size_t i = 0; i < digits.size(); ++i) buffer[i + 2] = digits[i];
    const auto [end, ec] = std::from_chars(buffer.data(), buffer.data() + digits.size() + 2, value);
    ok = ec == std::errc();
  }
  if (!ok) {
    line.fail("tle-field", field, first,
              std::string(field) + " \"" + std::string(raw) + "\" is not a string of digits");
  }
  return value;
}

// The "exponent" fields, e.g. " 28098-4" = 0.28098e-4, "-13525-3" = -0.13525e-3: a sign, an
// implied-decimal mantissa, a signed one-digit power of ten.
double exponent_field(const LineView& line, std::size_t first, std::size_t last,
                      const char* field) {
  const std::string_view raw = line.columns(first, last);
  std::string_view text = trim(raw);
  auto bad = [&]() {
    line.fail("tle-field", field, first,
              std::string(field) + " \"" + std::string(raw) +
                  "\" is not of the form [sign]DDDDD[sign]D (e.g. \" 28098-4\")");
  };
  std::array<char, 32> buffer{};
  std::size_t n = 0;
  if (!text.empty() && (text.front() == '-' || text.front() == '+')) {
    if (text.front() == '-') buffer[n++] = '-';
    text.remove_prefix(1);
  }
  // Some producers write the decimal point; accept it.
  if (!text.empty() && text.front() == '.') text.remove_prefix(1);
  buffer[n++] = '0';
  buffer[n++] = '.';
  std::size_t mantissa_digits = 0;
  while (!text.empty() && text.front() >= '0' && text.front() <= '9' && n < buffer.size() - 4) {
    buffer[n++] = text.front();
    text.remove_prefix(1);
    ++mantissa_digits;
  }
  if (mantissa_digits == 0) bad();
  if (!text.empty()) {
    if (text.size() != 2 || (text[0] != '-' && text[0] != '+') || text[1] < '0' || text[1] > '9') {
      bad();
    }
    buffer[n++] = 'e';
    buffer[n++] = text[0];
    buffer[n++] = text[1];
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(buffer.data(), buffer.data() + n, value);
  if (ec != std::errc() || end != buffer.data() + n) bad();
  return value;
}

LineView check_line(std::string_view raw, int which, std::size_t line_number,
                    const TleParseOptions& options) {
  LineView line{trim_right(raw), line_number, which};
  const std::size_t minimum = options.verify_checksum ? 69 : 68;
  if (line.text.size() < minimum) {
    line.fail("tle-length", "line", line.text.size() + 1,
              "has " + std::to_string(line.text.size()) + " columns, expected 69");
  }
  if (line.text.size() > 69) {
    line.fail("tle-length", "line", 70,
              "has " + std::to_string(line.text.size()) +
                  " columns, expected 69 (unexpected text after the checksum)");
  }
  if (line.text[0] != static_cast<char>('0' + which) || line.text[1] != ' ') {
    line.fail("tle-line-number", "line_number", 1,
              "does not start with \"" + std::to_string(which) + " \"");
  }
  if (options.verify_checksum) {
    const int expected = tle_checksum(line.text);
    const char actual = line.text[68];
    if (actual < '0' || actual > '9' || actual - '0' != expected) {
      line.fail("tle-checksum", "checksum", 69,
                "checksum mismatch: expected " + std::to_string(expected) + ", found '" +
                    std::string(1, actual) + "'");
    }
  }
  return line;
}

std::uint32_t catalog_field(const LineView& line) {
  const std::string_view raw = line.columns(3, 7);
  const auto number = parse_alpha5(raw);
  if (!number) {
    line.fail("tle-field", "catalog_number", 3,
              "catalog number \"" + std::string(raw) + "\" is neither 5 digits nor alpha-5");
  }
  return *number;
}

}  // namespace

TleError::TleError(std::string reason, std::string field, std::size_t line_number,
                   std::size_t column, const std::string& detail)
    : ParseError(std::move(reason), std::move(field), location(line_number, column) + detail),
      line_number_(line_number),
      column_(column),
      detail_(detail) {}

int tle_checksum(std::string_view line) {
  int sum = 0;
  const std::size_t n = line.size() < 68 ? line.size() : 68;
  for (std::size_t i = 0; i < n; ++i) {
    const char c = line[i];
    if (c >= '0' && c <= '9') sum += c - '0';
    if (c == '-') sum += 1;
  }
  return sum % 10;
}

std::optional<std::uint32_t> parse_alpha5(std::string_view text) {
  text = trim(text);
  if (text.empty() || text.size() > 5) return std::nullopt;
  std::uint32_t leading = 0;
  const char first = text.front();
  std::string_view digits = text;
  if (first >= 'A' && first <= 'Z') {
    // Alpha-5 needs all five characters; I and O are skipped (they look like 1 and 0).
    if (text.size() != 5 || first == 'I' || first == 'O') return std::nullopt;
    std::uint32_t index = static_cast<std::uint32_t>(first - 'A');
    if (first > 'I') --index;
    if (first > 'O') --index;
    leading = 10 + index;
    digits = text.substr(1);
  }
  std::uint32_t value = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + static_cast<std::uint32_t>(c - '0');
  }
  return leading * 10000 + value;
}

std::optional<std::string> format_alpha5(std::uint32_t catalog_number) {
  if (catalog_number < 100000) {
    std::string s = std::to_string(catalog_number);
    return std::string(5 - s.size(), '0') + s;
  }
  const std::uint32_t leading = catalog_number / 10000;
  if (leading > 33) return std::nullopt;
  char letter = static_cast<char>('A' + (leading - 10));
  if (letter >= 'I') ++letter;
  if (letter >= 'O') ++letter;
  std::string rest = std::to_string(catalog_number % 10000);
  return std::string(1, letter) + std::string(4 - rest.size(), '0') + rest;
}

Tle parse_tle(std::string_view line1_text, std::string_view line2_text,
              const TleParseOptions& options, std::size_t first_line_number) {
  const std::size_t second_line_number = first_line_number == 0 ? 0 : first_line_number + 1;
  const LineView l1 = check_line(line1_text, 1, first_line_number, options);
  const LineView l2 = check_line(line2_text, 2, second_line_number, options);
  Tle tle;
  tle.line_number = first_line_number;

  // Line 1.
  tle.catalog_number = catalog_field(l1);
  const char classification = l1.text[7];
  tle.classification = classification == ' ' ? 'U' : classification;
  tle.international_designator = std::string(trim(l1.columns(10, 17)));
  const int year2 = integer_field(l1, 19, 20, "epoch_year", std::nullopt);
  if (year2 < 0 || year2 > 99) {
    l1.fail("tle-field", "epoch_year", 19, "epoch year must have two digits");
  }
  // Two-digit years: 57..99 are 1957..1999 (Sputnik), 00..56 are 2000..2056.
  tle.epoch_year = year2 < 57 ? 2000 + year2 : 1900 + year2;
  tle.epoch_day_of_year = decimal_field(l1, 21, 32, "epoch_day");
  if (tle.epoch_day_of_year < 1.0 || tle.epoch_day_of_year >= 367.0) {
    l1.fail("tle-field", "epoch_day", 21,
            "epoch day of year " + std::string(l1.columns(21, 32)) + " is not within [1, 367)");
  }
  tle.mean_motion_dot_revpd2 = decimal_field(l1, 34, 43, "mean_motion_dot");
  tle.mean_motion_ddot_revpd3 = exponent_field(l1, 45, 52, "mean_motion_ddot");
  tle.bstar_per_earth_radii = exponent_field(l1, 54, 61, "bstar");
  tle.ephemeris_type = integer_field(l1, 63, 63, "ephemeris_type", 0);
  tle.element_set_number = integer_field(l1, 65, 68, "element_set_number", 0);

  // Line 2.
  const std::uint32_t catalog2 = catalog_field(l2);
  if (catalog2 != tle.catalog_number) {
    l2.fail("tle-catalog-mismatch", "catalog_number", 3,
            "catalog number " + std::to_string(catalog2) + " differs from line 1's " +
                std::to_string(tle.catalog_number));
  }
  tle.inclination_deg = decimal_field(l2, 9, 16, "inclination");
  tle.raan_deg = decimal_field(l2, 18, 25, "raan");
  tle.eccentricity = implied_decimal_field(l2, 27, 33, "eccentricity");
  tle.arg_perigee_deg = decimal_field(l2, 35, 42, "arg_perigee");
  tle.mean_anomaly_deg = decimal_field(l2, 44, 51, "mean_anomaly");
  tle.mean_motion_revpd = decimal_field(l2, 53, 63, "mean_motion");
  tle.revolution_number = integer_field(l2, 64, 68, "revolution_number", 0);
  return tle;
}

Tle parse_tle(std::string_view name, std::string_view line1, std::string_view line2,
              const TleParseOptions& options, std::size_t first_line_number) {
  Tle tle = parse_tle(line1, line2, options, first_line_number);
  std::string_view n = trim(name);
  // Space-Track's three-line format prefixes the name with "0 ".
  if (n.size() >= 2 && n[0] == '0' && n[1] == ' ') n = trim(n.substr(2));
  tle.name = std::string(n);
  return tle;
}

double Tle::epoch_days_since_1950() const {
  // Days from 1949-12-31T00:00 to January 1, 00:00 of epoch_year: the JD of Jan 1 by Vallado's
  // jday (valid 1901..2099) minus 2433281.5, in integers: 367 y - floor(7 y / 4) - 712237.
  const long y = epoch_year;
  const long jan1_jd_minus_half = 367 * y - (7 * y) / 4 + 1721044;  // JD(Jan 1, 0h) - 0.5
  const double whole_days = std::floor(epoch_day_of_year);
  // The reference (Vallado 2006 twoline2rv: days2mdhms, then jday) goes through a Julian date
  // held in one double, i.e. it rounds the epoch to about 40 microseconds, and splits the day
  // fraction into h, min, s first. Highly eccentric deep-space orbits (23333 of the verification
  // set, e = 0.97) move by millimetres with that rounding, so it is reproduced here.
  double temp = (epoch_day_of_year - whole_days) * 24.0;
  const double hour = std::floor(temp);
  temp = (temp - hour) * 60.0;
  const double minute = std::floor(temp);
  const double second = (temp - minute) * 60.0;
  const double day_fraction = (second + minute * 60.0 + hour * 3600.0) / 86400.0;
  const double jd_day = static_cast<double>(jan1_jd_minus_half) + 0.5 + (whole_days - 1.0);
  return (jd_day + day_fraction) - 2433281.5;
}

astro::Sgp4Elements to_sgp4_elements(const Tle& tle) {
  astro::Sgp4Elements e;
  e.epoch_days_since_1950 = tle.epoch_days_since_1950();
  e.bstar_per_earth_radii = tle.bstar_per_earth_radii;
  e.eccentricity = tle.eccentricity;
  e.inclination_rad = tle.inclination_deg * kDegToRad;
  e.raan_rad = tle.raan_deg * kDegToRad;
  e.arg_perigee_rad = tle.arg_perigee_deg * kDegToRad;
  e.mean_anomaly_rad = tle.mean_anomaly_deg * kDegToRad;
  e.mean_motion_radpmin = tle.mean_motion_revpd / kXpdotp;
  return e;
}

bool TleReader::read_line(std::string& line) {
  if (has_pending_) {
    line = std::move(pending_);
    has_pending_ = false;
    return true;
  }
  if (!std::getline(in_, line)) return false;
  ++line_number_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::optional<TleReader::Item> TleReader::next() {
  std::string line;
  std::string name;
  bool have_name = false;
  std::size_t name_line = 0;
  auto is_line = [](const std::string& s, char which) {
    return s.size() >= 2 && s[0] == which && s[1] == ' ';
  };
  for (;;) {
    if (!read_line(line)) {
      if (have_name) {
        return Item{
            Rejected{name_line, TleError("tle-missing-line", "line1", name_line, 1,
                                         "name line \"" + name + "\" is not followed by a TLE")}};
      }
      return std::nullopt;
    }
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    if (is_line(line, '1')) break;
    if (is_line(line, '2')) {
      const std::size_t at = line_number_;
      return Item{Rejected{at, TleError("tle-missing-line", "line1", at, 1,
                                        "TLE line 2 without a line 1 before it")}};
    }
    if (have_name) {
      // Two name lines in a row: the first one had no TLE.
      pending_ = std::move(line);
      has_pending_ = true;
      return Item{
          Rejected{name_line, TleError("tle-missing-line", "line1", name_line, 1,
                                       "name line \"" + name + "\" is not followed by a TLE")}};
    }
    name = std::string(t);
    have_name = true;
    name_line = line_number_;
  }
  const std::size_t line1_number = line_number_;
  std::string line1 = std::move(line);
  std::string line2;
  const bool got_line = read_line(line2);
  if (!got_line || !is_line(line2, '2')) {
    if (got_line) {  // not a line 2: it starts the next record
      pending_ = std::move(line2);
      has_pending_ = true;
    }
    const std::size_t at = line1_number;
    return Item{Rejected{at, TleError("tle-missing-line", "line2", at + 1, 1,
                                      "TLE line 1 is not followed by a line 2")}};
  }
  try {
    if (have_name) return Item{parse_tle(name, line1, line2, options_, line1_number)};
    return Item{parse_tle(line1, line2, options_, line1_number)};
  } catch (const TleError& e) {
    return Item{Rejected{e.line_number(), e}};
  }
}

TleFile read_tle_file(std::istream& in, const TleParseOptions& options) {
  TleFile file;
  TleReader reader(in, options);
  while (auto item = reader.next()) {
    if (auto* tle = std::get_if<Tle>(&*item)) {
      file.element_sets.push_back(std::move(*tle));
    } else {
      file.rejected.push_back(std::get<TleReader::Rejected>(std::move(*item)));
    }
  }
  return file;
}

}  // namespace argus::io
