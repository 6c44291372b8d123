#pragma once
// Private machinery shared by the JSON Lines codecs (state_jsonl.cpp, report_jsonl.cpp): exact
// decimal unit scaling, a parser that keeps the text of every number, typed field readers that
// throw ParseError with the field's path, and a small writer that emits numbers exactly.
//
// Why exact decimal scaling: the files carry km, the records m. Converting with a double
// multiply (x_km * 1000) loses the last bit for about 4 % of values, and no double in km can
// name every double in m (the km doubles are half as dense in some binades). So the codecs scale
// the *decimal text* instead: writing prints the shortest decimal that reads back as the metre
// value and moves its decimal point three places; reading moves the point back and rounds once.
// A record written and read again is then bit-for-bit the same, and "6778.137" reads as exactly
// the double nearest 6778137.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "argus/astro/state.hpp"
#include "argus/astro/time.hpp"
#include "argus/io/errors.hpp"
#include "argus/io/json_writer.hpp"
#include "argus/io/records.hpp"

namespace argus::io::detail {

// Powers of ten between the text units and SI: km -> m, km/s -> m/s, km^2(/s, /s^2) -> m^2(...).
inline constexpr int kKmToM = 3;
inline constexpr int kKm2ToM2 = 6;

// A finite decimal number digits * 10^exponent, with its sign (so that -0 survives).
struct Decimal {
  bool negative = false;
  std::string digits = "0";  // no leading zeros; "0" for zero
  std::int64_t exponent = 0;

  // Text in JSON number grammar (what nlohmann's lexer hands over; a locale decimal separator is
  // accepted too). nullopt when the text is not a number or its exponent is absurdly large.
  static std::optional<Decimal> from_text(std::string_view text);
  // The shortest decimal that reads back as `value` (finite).
  static Decimal from_double(double value);
  static Decimal from_integer(std::int64_t value);
  static Decimal from_unsigned(std::uint64_t value);

  Decimal shifted(int powers_of_ten) const;
  // The double nearest this decimal; nullopt when it overflows or underflows a double.
  std::optional<double> to_double() const;
  // JSON number text: plain notation for everyday magnitudes, always with a '.' or an exponent
  // so that readers see a floating-point number.
  std::string to_json_text() const;
};

// value * 10^powers_of_ten, rounded once from the exact decimal (see the file comment).
double scale_exact(double value, int powers_of_ten);

// Text of the floating-point numbers of a parsed line, by JSON pointer (RFC 6901).
using RawNumbers = std::unordered_map<std::string, std::string>;

struct ParsedJson {
  nlohmann::json value;
  RawNumbers raw_numbers;
};

// Parses one JSON text (strict: no comments, nothing after the value). Throws ParseError
// "bad-json" with the byte position.
ParsedJson parse_json_text(std::string_view text);

// Where a value sits in a document: `name` for messages ("burns[0].start"), `pointer` for the raw
// number table ("/burns/0/start").
class Field {
 public:
  Field() = default;
  Field child(std::string_view key) const;
  Field at(std::size_t index) const;
  const std::string& name() const { return name_; }
  const std::string& pointer() const { return pointer_; }

 private:
  std::string name_;
  std::string pointer_;
};

// Typed readers. Each throws ParseError naming `field` and quoting the offending value.
class Decoder {
 public:
  explicit Decoder(const RawNumbers* raw_numbers) : raw_numbers_(raw_numbers) {}

  // The member `key` of `object` (which must be an object); nullptr when absent or null.
  static const nlohmann::json* optional_member(const nlohmann::json& object, std::string_view key);
  // As above; throws "missing-field" when absent or null.
  static const nlohmann::json& required_member(const nlohmann::json& object, const Field& parent,
                                               std::string_view key);
  static void expect_object(const nlohmann::json& value, const Field& field);
  static const nlohmann::json::array_t& expect_array(const nlohmann::json& value,
                                                     const Field& field);

  static std::string string(const nlohmann::json& value, const Field& field);
  static bool boolean(const nlohmann::json& value, const Field& field);
  // A non-negative integer (od_sequence, iterations); floats are "wrong-type".
  static std::uint64_t unsigned_integer(const nlohmann::json& value, const Field& field);
  // A finite number; integers are accepted.
  double number(const nlohmann::json& value, const Field& field) const;
  double non_negative(const nlohmann::json& value, const Field& field) const;
  // A finite number in text units, returned times 10^powers_of_ten (SI), scaled exactly.
  double scaled(const nlohmann::json& value, const Field& field, int powers_of_ten) const;
  Eigen::Vector3d vector3(const nlohmann::json& value, const Field& field,
                          int powers_of_ten = 0) const;
  // 21 numbers, lower triangle row by row, km-based; returns the full symmetric 6x6 in SI.
  astro::Matrix6d covariance(const nlohmann::json& value, const Field& field) const;

  static astro::Epoch epoch(const nlohmann::json& value, const Field& field);
  static astro::Frame frame(const nlohmann::json& value, const Field& field);
  // Non-empty (unless allow_empty) and at most kMaxObjectIdLength bytes.
  static std::string object_id(const nlohmann::json& value, const Field& field,
                               bool allow_empty = false);

  // The text of a value for a message: the number as written when known, else compact JSON,
  // cut to a readable length.
  std::string describe(const nlohmann::json& value, const Field& field) const;

 private:
  const std::string* raw_text(const Field& field) const;
  const RawNumbers* raw_numbers_;
};

[[noreturn]] void fail(const char* reason_code, const Field& field, const std::string& what);

// Epoch, frame, position, velocity and covariance: the part a state line and a report's
// post_state share.
struct Kinematics {
  astro::Frame frame = astro::Frame::GCRF;
  astro::CartesianState state;
  std::optional<astro::Matrix6d> covariance;
};
Kinematics decode_kinematics(const Decoder& decoder, const nlohmann::json& object,
                             const Field& base);

// The kinematics members, with the writer of every codec (argus/io/json_writer.hpp).
void write_kinematics(JsonWriter& w, const Kinematics& value);

// The same kinematics as a JSON DOM (numbers as doubles in text units).
void kinematics_to_json(const Kinematics& kinematics, nlohmann::json& object);
nlohmann::json covariance_to_json(const astro::Matrix6d& covariance_si);

}  // namespace argus::io::detail
