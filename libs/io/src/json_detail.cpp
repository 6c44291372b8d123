#include "json_detail.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "argus/io/records.hpp"

namespace argus::io::detail {

using nlohmann::json;

namespace {

// Exponents beyond this are far outside double range (|e| <= 324 + 17 digits); refusing them keeps
// the exponent arithmetic free of overflow whatever the input says.
constexpr std::int64_t kMaxDecimalExponent = 1'000'000'000;

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

std::string escape_pointer_token(std::string_view token) {
  // RFC 6901, section 3: '~' is written "~0" and '/' is written "~1".
  std::string out;
  out.reserve(token.size());
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

// Deeper nesting is refused: no Argus line needs more than a few levels, and a bound keeps the
// recursive parts of nlohmann (dump, comparison) within the stack whatever the input.
constexpr std::size_t kMaxNestingDepth = 128;
// Raw text is kept only for numbers whose JSON pointer is at most this long: every number the
// codecs scale has a short one ("/post_state/covariance/20"), and the bound keeps the table
// linear in the line length even for a long key over a long array.
constexpr std::size_t kMaxRawPointerLength = 128;

// Builds the DOM as nlohmann's own parser would, and also keeps the text of floating-point
// numbers by JSON pointer, which the DOM alone cannot give back (see json_detail.hpp).
class RawKeepingDomBuilder final : public nlohmann::json_sax<json> {
 public:
  explicit RawKeepingDomBuilder(ParsedJson& out) : out_(out) {}

  bool null() override { return put(nullptr); }
  bool boolean(bool value) override { return put(value); }
  bool number_integer(number_integer_t value) override { return put(value); }
  bool number_unsigned(number_unsigned_t value) override { return put(value); }
  bool number_float(number_float_t value, const string_t& text) override {
    const Segment next = next_segment();
    if (pointer_length_ + 1 + next.token.size() <= kMaxRawPointerLength) {
      std::string pointer;
      for (const Segment& segment : path_) {
        pointer += '/';
        pointer += segment.token;
      }
      pointer += '/';
      pointer += next.token;
      out_.raw_numbers[std::move(pointer)] = text;
    }
    return put(value);
  }
  bool string(string_t& value) override { return put(std::move(value)); }
  bool binary(binary_t& value) override { return put(json::binary_t(std::move(value))); }
  bool start_object(std::size_t /*elements*/) override { return open(json::object()); }
  bool key(string_t& name) override {
    pending_key_ = std::move(name);
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t /*elements*/) override { return open(json::array()); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    error_position_ = position;
    error_message_ = ex.what();
    // out_of_range.406: a number too large for a double ("1e999"). nlohmann stops there, before
    // the value reaches the DOM; it is still a number, so the error names where it stood.
    if (ex.id == 406) {
      overflow_field_ = next_value_field();
      overflow_token_ = last_token;
    }
    return false;
  }

  std::size_t error_position() const { return error_position_; }
  const std::string& error_message() const { return error_message_; }
  bool too_deep() const { return too_deep_; }
  const std::optional<Field>& overflow_field() const { return overflow_field_; }
  const std::string& overflow_token() const { return overflow_token_; }

 private:
  // How a container sits in its parent: under a key or at an index.
  struct Segment {
    bool is_index = false;
    std::size_t index = 0;
    std::string key;
    std::string token;  // escaped for a JSON pointer
  };

  Segment next_segment() const {
    Segment s;
    if (containers_.empty()) {
      return s;
    }
    if (containers_.back()->is_array()) {
      s.is_index = true;
      s.index = containers_.back()->size();
      s.token = std::to_string(s.index);
    } else {
      s.key = pending_key_;
      s.token = escape_pointer_token(pending_key_);
    }
    return s;
  }

  // The full Field of the value about to be inserted (built only for an error message).
  Field next_value_field() const {
    if (containers_.empty()) {
      return Field();
    }
    Field field;
    std::vector<Segment> segments(path_.begin(), path_.end());
    segments.push_back(next_segment());
    for (const Segment& segment : segments) {
      field = segment.is_index ? field.at(segment.index) : field.child(segment.key);
    }
    return field;
  }

  // Inserts a value into the innermost open container (or makes it the root); returns where.
  template <class Value>
  json* insert(Value&& value) {
    if (containers_.empty()) {
      out_.value = json(std::forward<Value>(value));
      return &out_.value;
    }
    json& top = *containers_.back();
    if (top.is_array()) {
      top.push_back(json(std::forward<Value>(value)));
      return &top.back();
    }
    // A repeated key keeps the last value, as nlohmann's own parser does.
    json& slot = top[pending_key_];
    slot = json(std::forward<Value>(value));
    return &slot;
  }
  template <class Value>
  bool put(Value&& value) {
    insert(std::forward<Value>(value));
    return true;
  }
  // A container's element pointers stay valid while it is open: nothing is added to its parent
  // until it is closed.
  bool open(json empty_container) {
    if (containers_.size() >= kMaxNestingDepth) {
      too_deep_ = true;
      return false;
    }
    const bool nested = !containers_.empty();
    Segment segment = next_segment();
    containers_.push_back(insert(std::move(empty_container)));
    if (nested) {
      pointer_length_ += 1 + segment.token.size();
      path_.push_back(std::move(segment));
    }
    return true;
  }
  bool close() {
    containers_.pop_back();
    if (!path_.empty() && path_.size() == containers_.size()) {
      pointer_length_ -= 1 + path_.back().token.size();
      path_.pop_back();
    }
    return true;
  }

  ParsedJson& out_;
  std::vector<json*> containers_;
  std::vector<Segment> path_;  // of each open container but the root
  std::size_t pointer_length_ = 0;
  std::string pending_key_;
  std::size_t error_position_ = 0;
  std::string error_message_;
  bool too_deep_ = false;
  std::optional<Field> overflow_field_;
  std::string overflow_token_;
};

std::string type_name(const json& value) {
  if (value.is_number()) {
    return "number";
  }
  return value.type_name();
}

// The shortest decimal that reads back as a finite double, as Decimal holds it (no leading
// zeros, "0" for zero), but on the stack: 15 to 17 digits do not fit a std::string's small
// buffer, and the JSON Lines writers format tens of numbers per record (an allocation each,
// and three more string copies on the way to the text, were most of writing a record).
struct ShortestDigits {
  bool negative = false;
  std::array<char, 24> digits{};
  std::size_t count = 0;
  std::int64_t exponent = 0;
  std::string_view view() const { return {digits.data(), count}; }
  bool zero() const { return count == 1 && digits[0] == '0'; }
};

ShortestDigits shortest_digits(double value) {
  // Shortest round-trip digits (C++17 std::to_chars without precision), scientific form
  // "-d.ddde+XX": at most 17 significant digits.
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::scientific);
  if (!std::isfinite(value)) {
    throw std::invalid_argument("not a finite number: " + std::string(buffer.data(), result.ptr));
  }
  ShortestDigits d;
  const char* p = buffer.data();
  if (*p == '-') {
    d.negative = true;
    ++p;
  }
  std::int64_t fraction_digits = 0;
  bool seen_point = false;
  for (; p < result.ptr && *p != 'e'; ++p) {
    if (*p == '.') {
      seen_point = true;
      continue;
    }
    if (!(d.count == 0 && *p == '0')) {
      d.digits[d.count++] = *p;
    }
    if (seen_point) {
      ++fraction_digits;
    }
  }
  int exponent10 = 0;
  if (p < result.ptr) {
    ++p;  // 'e'
    if (p < result.ptr && *p == '+') {
      ++p;
    }
    std::from_chars(p, result.ptr, exponent10);
  }
  if (d.count == 0) {
    d.digits[0] = '0';
    d.count = 1;
  } else {
    d.exponent = exponent10 - fraction_digits;
  }
  return d;
}

// JSON number text of negative, digits x 10^exponent (digits canonical, "0" for zero): plain
// notation for everyday magnitudes, always with a '.' or an exponent so that readers see a
// floating-point number. Decimal::to_json_text and the writers' fast path share it.
void append_json_number_text(std::string& out, bool negative, std::string_view digits,
                             std::int64_t exponent) {
  if (negative) {
    out += '-';
  }
  if (digits == "0") {
    out += "0.0";
    return;
  }
  const auto count = static_cast<std::int64_t>(digits.size());
  const std::int64_t integer_digits = count + exponent;  // digits left of the decimal point
  if (exponent >= 0 && integer_digits <= 21) {
    out += digits;
    out.append(static_cast<std::size_t>(exponent), '0');
    out += ".0";
  } else if (exponent < 0 && integer_digits > 0) {
    const auto split = static_cast<std::size_t>(integer_digits);
    out += digits.substr(0, split);
    out += '.';
    out += digits.substr(split);
  } else if (integer_digits <= 0 && integer_digits > -6) {
    out += "0.";
    out.append(static_cast<std::size_t>(-integer_digits), '0');
    out += digits;
  } else {
    out += digits[0];
    if (count > 1) {
      out += '.';
      out += digits.substr(1);
    }
    out += 'e';
    out += std::to_string(integer_digits - 1);
  }
}

// The double `text` reads as, read whole; nullopt when it overflows or underflows.
std::optional<double> read_double(std::string_view text) {
  double value = 0.0;
  // std::from_chars rounds correctly (to nearest) and, unlike strtod, ignores the locale.
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    return std::nullopt;
  }
  return value;
}

// The double nearest negative, digits x 10^exponent; nullopt when it overflows or underflows.
std::optional<double> nearest_double(bool negative, std::string_view digits,
                                     std::int64_t exponent) {
  std::array<char, 64> text{};
  if (digits.size() + 24 > text.size()) {
    // Longer than any shortest form (only a Decimal read from text gets here).
    return read_double(std::string(negative ? "-" : "") + std::string(digits) + "e" +
                       std::to_string(exponent));
  }
  std::size_t n = 0;
  if (negative) {
    text[n++] = '-';
  }
  digits.copy(text.data() + n, digits.size());
  n += digits.size();
  text[n++] = 'e';
  const auto written = std::to_chars(text.data() + n, text.data() + text.size(), exponent);
  return read_double(
      std::string_view(text.data(), static_cast<std::size_t>(written.ptr - text.data())));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Decimal

std::optional<Decimal> Decimal::from_text(std::string_view text) {
  Decimal d;
  std::size_t i = 0;
  if (i < text.size() && text[i] == '-') {
    d.negative = true;
    ++i;
  }
  std::string digits;
  std::int64_t fraction_digits = 0;
  bool seen_point = false;
  bool any_digit = false;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    const char c = text[i];
    if (is_digit(c)) {
      any_digit = true;
      // Leading zeros carry no value; dropping them keeps `digits` canonical.
      if (!(digits.empty() && c == '0')) {
        digits += c;
      }
      if (seen_point) {
        ++fraction_digits;
      }
    } else if (!seen_point && (c == '.' || c == ',')) {
      // nlohmann's lexer hands over the locale's decimal separator in place of '.'.
      seen_point = true;
    } else {
      return std::nullopt;
    }
  }
  if (!any_digit) {
    return std::nullopt;
  }
  std::int64_t exponent = 0;
  if (i < text.size()) {
    ++i;  // 'e' or 'E'
    if (i < text.size() && text[i] == '+') {
      ++i;
    }
    const char* first = text.data() + i;
    const char* last = text.data() + text.size();
    if (first == last) {
      return std::nullopt;
    }
    const auto [end, ec] = std::from_chars(first, last, exponent);
    if (ec != std::errc() || end != last || exponent > kMaxDecimalExponent ||
        exponent < -kMaxDecimalExponent) {
      return std::nullopt;
    }
  }
  if (fraction_digits > kMaxDecimalExponent) {
    return std::nullopt;
  }
  if (digits.empty()) {
    d.digits = "0";
    d.exponent = 0;
  } else {
    d.digits = std::move(digits);
    d.exponent = exponent - fraction_digits;
  }
  return d;
}

Decimal Decimal::from_double(double value) {
  const ShortestDigits shortest = shortest_digits(value);
  Decimal d;
  d.negative = shortest.negative;
  d.digits = std::string(shortest.view());
  d.exponent = shortest.exponent;
  return d;
}

Decimal Decimal::from_integer(std::int64_t value) {
  Decimal d;
  d.negative = value < 0;
  // The magnitude as unsigned, so that INT64_MIN has one too.
  const std::uint64_t magnitude = d.negative ? static_cast<std::uint64_t>(-(value + 1)) + 1u
                                             : static_cast<std::uint64_t>(value);
  d.digits = std::to_string(magnitude);
  return d;
}

Decimal Decimal::from_unsigned(std::uint64_t value) {
  Decimal d;
  d.digits = std::to_string(value);
  return d;
}

Decimal Decimal::shifted(int powers_of_ten) const {
  Decimal d = *this;
  if (d.digits != "0") {
    d.exponent += powers_of_ten;
  }
  return d;
}

std::optional<double> Decimal::to_double() const {
  return nearest_double(negative, digits, exponent);
}

std::string Decimal::to_json_text() const {
  std::string out;
  append_json_number_text(out, negative, digits, exponent);
  return out;
}

double scale_exact(double value, int powers_of_ten) {
  if (!std::isfinite(value)) {
    return value;
  }
  const ShortestDigits shortest = shortest_digits(value);
  const auto scaled = nearest_double(shortest.negative, shortest.view(),
                                     shortest.zero() ? 0 : shortest.exponent + powers_of_ten);
  // Out of double range: the plain product gives the right infinity or (sub)normal tail.
  return scaled ? *scaled : value * std::pow(10.0, powers_of_ten);
}

// ---------------------------------------------------------------------------------------------
// Parsing

ParsedJson parse_json_text(std::string_view text) {
  ParsedJson parsed;
  RawKeepingDomBuilder builder(parsed);
  const bool ok = json::sax_parse(text.data(), text.data() + text.size(), &builder);
  if (!ok && builder.too_deep()) {
    throw ParseError(
        reason::kBadJson, "",
        "bad-json: nested deeper than " + std::to_string(kMaxNestingDepth) + " levels");
  }
  if (!ok && builder.overflow_field()) {
    const std::string token = builder.overflow_token().substr(0, 40);
    fail(reason::kNonFinite, *builder.overflow_field(), token + " overflows a double");
  }
  if (!ok) {
    throw ParseError(reason::kBadJson, "",
                     "bad-json at byte " + std::to_string(builder.error_position()) + ": " +
                         builder.error_message());
  }
  return parsed;
}

Field Field::child(std::string_view key) const {
  Field f;
  f.name_ = name_.empty() ? std::string(key) : name_ + "." + std::string(key);
  f.pointer_ = pointer_ + "/" + escape_pointer_token(key);
  return f;
}

Field Field::at(std::size_t index) const {
  Field f;
  f.name_ = name_ + "[" + std::to_string(index) + "]";
  f.pointer_ = pointer_ + "/" + std::to_string(index);
  return f;
}

void fail(const char* reason_code, const Field& field, const std::string& what) {
  const std::string where = field.name().empty() ? std::string("line") : field.name();
  throw ParseError(reason_code, field.name(),
                   std::string(reason_code) + ": " + where + ": " + what);
}

const json* Decoder::optional_member(const json& object, std::string_view key) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) {
    return nullptr;
  }
  return &*it;
}

const json& Decoder::required_member(const json& object, const Field& parent,
                                     std::string_view key) {
  const json* member = optional_member(object, key);
  if (member == nullptr) {
    fail(reason::kMissingField, parent.child(key), "required member is absent or null");
  }
  return *member;
}

void Decoder::expect_object(const json& value, const Field& field) {
  if (!value.is_object()) {
    fail(reason::kWrongType, field, "expected an object, got " + type_name(value));
  }
}

const json::array_t& Decoder::expect_array(const json& value, const Field& field) {
  if (!value.is_array()) {
    fail(reason::kWrongType, field, "expected an array, got " + type_name(value));
  }
  return value.get_ref<const json::array_t&>();
}

std::string Decoder::string(const json& value, const Field& field) {
  if (!value.is_string()) {
    fail(reason::kWrongType, field, "expected a string, got " + type_name(value));
  }
  return value.get<std::string>();
}

bool Decoder::boolean(const json& value, const Field& field) {
  if (!value.is_boolean()) {
    fail(reason::kWrongType, field, "expected true or false, got " + type_name(value));
  }
  return value.get<bool>();
}

std::uint64_t Decoder::unsigned_integer(const json& value, const Field& field) {
  if (value.is_number_unsigned()) {
    return value.get<std::uint64_t>();
  }
  if (value.is_number_integer()) {
    const auto signed_value = value.get<std::int64_t>();
    if (signed_value < 0) {
      fail(reason::kBadValue, field, "must not be negative, got " + std::to_string(signed_value));
    }
    return static_cast<std::uint64_t>(signed_value);
  }
  fail(reason::kWrongType, field,
       "expected a non-negative integer, got " + type_name(value) + " " +
           value.dump().substr(0, 40));
}

const std::string* Decoder::raw_text(const Field& field) const {
  if (raw_numbers_ == nullptr) {
    return nullptr;
  }
  const auto it = raw_numbers_->find(field.pointer());
  return it == raw_numbers_->end() ? nullptr : &it->second;
}

std::string Decoder::describe(const json& value, const Field& field) const {
  if (value.is_number_float()) {
    if (const std::string* raw = raw_text(field)) {
      return raw->size() <= 40 ? *raw : raw->substr(0, 40) + "...";
    }
  }
  std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  return text.size() <= 64 ? text : text.substr(0, 64) + "...";
}

double Decoder::number(const json& value, const Field& field) const {
  if (!value.is_number()) {
    fail(reason::kWrongType, field,
         "expected a number, got " + type_name(value) + " " + describe(value, field));
  }
  const double x = value.get<double>();
  if (!std::isfinite(x)) {
    fail(reason::kNonFinite, field, describe(value, field) + " is not a finite double");
  }
  return x;
}

double Decoder::non_negative(const json& value, const Field& field) const {
  const double x = number(value, field);
  if (x < 0.0) {
    fail(reason::kBadValue, field, "must not be negative, got " + describe(value, field));
  }
  return x;
}

double Decoder::scaled(const json& value, const Field& field, int powers_of_ten) const {
  const double text_value = number(value, field);
  if (powers_of_ten == 0) {
    return text_value;
  }
  std::optional<Decimal> decimal;
  if (value.is_number_unsigned()) {
    decimal = Decimal::from_unsigned(value.get<std::uint64_t>());
  } else if (value.is_number_integer()) {
    decimal = Decimal::from_integer(value.get<std::int64_t>());
  } else if (const std::string* raw = raw_text(field)) {
    decimal = Decimal::from_text(*raw);
    // The raw text must be the number the DOM holds (it always is; this only guards the table).
    // (When it underflows a double the DOM holds 0 or a subnormal; the text is then the better
    // source, as it is for 5e-327 km = 5e-324 m.)
    const auto unscaled = decimal ? decimal->to_double() : std::nullopt;
    if (!decimal || (unscaled && *unscaled != text_value)) {
      decimal.reset();
    }
  }
  if (!decimal) {
    decimal = Decimal::from_double(text_value);
  }
  const auto si = decimal->shifted(powers_of_ten).to_double();
  const double si_value = si ? *si : text_value * std::pow(10.0, powers_of_ten);
  if (!std::isfinite(si_value)) {
    fail(reason::kNonFinite, field,
         describe(value, field) + " overflows a double in SI units (x 1e" +
             std::to_string(powers_of_ten) + ")");
  }
  return si_value;
}

Eigen::Vector3d Decoder::vector3(const json& value, const Field& field, int powers_of_ten) const {
  const auto& array = expect_array(value, field);
  if (array.size() != 3) {
    fail(reason::kBadValue, field,
         "expected 3 numbers, got " + std::to_string(array.size()) + " elements");
  }
  Eigen::Vector3d out;
  for (std::size_t i = 0; i < 3; ++i) {
    out[static_cast<Eigen::Index>(i)] = scaled(array[i], field.at(i), powers_of_ten);
  }
  return out;
}

astro::Matrix6d Decoder::covariance(const json& value, const Field& field) const {
  if (!value.is_array()) {
    fail(reason::kWrongType, field, "expected an array of 21 numbers, got " + type_name(value));
  }
  const auto& array = value.get_ref<const json::array_t&>();
  if (array.size() != 21) {
    fail(reason::kBadCovariance, field,
         "expected 21 numbers (lower triangle of the 6x6, row by row), got " +
             std::to_string(array.size()));
  }
  astro::Matrix6d covariance_si;
  std::size_t k = 0;
  for (Eigen::Index row = 0; row < 6; ++row) {
    for (Eigen::Index col = 0; col <= row; ++col, ++k) {
      // km^2, km^2/s and km^2/s^2 all become SI by the same factor 1e6.
      const double element = scaled(array[k], field.at(k), kKm2ToM2);
      if (row == col && element < 0.0) {
        fail(
            reason::kBadCovariance, field.at(k),
            "variance " + std::to_string(row) + " is negative: " + describe(array[k], field.at(k)));
      }
      covariance_si(row, col) = element;
      covariance_si(col, row) = element;
    }
  }
  return covariance_si;
}

astro::Epoch Decoder::epoch(const json& value, const Field& field) {
  const std::string text = string(value, field);
  try {
    return astro::Epoch::from_utc_iso(text);
  } catch (const std::exception& e) {
    // astro::TimeError in the normal case; anything else the time library throws about this
    // text is still a bad epoch, not a crash.
    fail(reason::kBadEpoch, field, "cannot read \"" + text.substr(0, 64) + "\": " + e.what());
  }
}

astro::Frame Decoder::frame(const json& value, const Field& field) {
  const std::string text = string(value, field);
  const auto parsed = astro::parse_frame(text);
  if (!parsed) {
    fail(reason::kUnknownFrame, field,
         "\"" + text.substr(0, 64) + "\" is not one of GCRF, EME2000 (J2000), TEME, ITRF");
  }
  return *parsed;
}

std::string Decoder::object_id(const json& value, const Field& field, bool allow_empty) {
  std::string id = string(value, field);
  if (id.empty() && !allow_empty) {
    fail(reason::kEmptyObjectId, field, "must not be empty");
  }
  if (id.size() > kMaxObjectIdLength) {
    fail(reason::kObjectIdTooLong, field,
         "\"" + id.substr(0, 24) + "...\" is " + std::to_string(id.size()) +
             " bytes, more than the DDS key bound of " + std::to_string(kMaxObjectIdLength));
  }
  return id;
}

Kinematics decode_kinematics(const Decoder& decoder, const json& object, const Field& base) {
  Kinematics k;
  k.state.epoch =
      Decoder::epoch(Decoder::required_member(object, base, "epoch"), base.child("epoch"));
  k.frame = Decoder::frame(Decoder::required_member(object, base, "frame"), base.child("frame"));
  k.state.position_m = decoder.vector3(Decoder::required_member(object, base, "position_km"),
                                       base.child("position_km"), kKmToM);
  k.state.velocity_mps = decoder.vector3(Decoder::required_member(object, base, "velocity_kms"),
                                         base.child("velocity_kms"), kKmToM);
  if (const json* cov = Decoder::optional_member(object, "covariance")) {
    k.covariance = decoder.covariance(*cov, base.child("covariance"));
  }
  return k;
}

}  // namespace argus::io::detail

namespace argus::io {

// ---------------------------------------------------------------------------------------------
// Writing

void JsonWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_in_container_.empty()) {
    if (!first_in_container_.back()) {
      out_ += ',';
    }
    first_in_container_.back() = false;
  }
}

void JsonWriter::begin_object() {
  before_value();
  out_ += '{';
  first_in_container_.push_back(true);
}

void JsonWriter::end_object() {
  out_ += '}';
  first_in_container_.pop_back();
}

void JsonWriter::begin_array() {
  before_value();
  out_ += '[';
  first_in_container_.push_back(true);
}

void JsonWriter::end_array() {
  out_ += ']';
  first_in_container_.pop_back();
}

void JsonWriter::key(std::string_view name) {
  before_value();
  append_string(name);
  out_ += ':';
  after_key_ = true;
  last_key_ = std::string(name);
}

void JsonWriter::append_string(std::string_view text) {
  // Printable ASCII is written as nlohmann's escaping writes it: as it is, with '"' and '\\'
  // preceded by a backslash. Keys, epochs, frames, ids and sources nearly always are, and so are
  // the state lines that a track's stored state embeds; the detour through a json value and its
  // dump cost three allocations per string.
  const bool printable =
      std::all_of(text.begin(), text.end(), [](char c) { return c >= 0x20 && c < 0x7f; });
  if (printable) {
    out_.reserve(out_.size() + text.size() + 2);
    out_ += '"';
    for (const char c : text) {
      if (c == '"' || c == '\\') {
        out_ += '\\';
      }
      out_ += c;
    }
    out_ += '"';
    return;
  }
  // nlohmann's escaping; invalid UTF-8 (only possible in hand-built records) becomes U+FFFD
  // rather than an exception.
  out_ += nlohmann::json(std::string(text))
              .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void JsonWriter::string(std::string_view text) {
  before_value();
  append_string(text);
}

void JsonWriter::boolean(bool value) {
  before_value();
  out_ += value ? "true" : "false";
}

void JsonWriter::null() {
  before_value();
  out_ += "null";
}

void JsonWriter::number(double value) {
  scaled(value, 0);
}

void JsonWriter::integer(std::int64_t value) {
  before_value();
  out_ += std::to_string(value);
}

void JsonWriter::unsigned_integer(std::uint64_t value) {
  before_value();
  out_ += std::to_string(value);
}

void JsonWriter::scaled(double si_value, int powers_of_ten) {
  if (!std::isfinite(si_value)) {
    throw std::invalid_argument("JSON has no NaN or infinity: cannot write member \"" + last_key_ +
                                "\"");
  }
  before_value();
  const detail::ShortestDigits shortest = detail::shortest_digits(si_value);
  detail::append_json_number_text(out_, shortest.negative, shortest.view(),
                                  shortest.zero() ? 0 : shortest.exponent - powers_of_ten);
}

void JsonWriter::vector3(const Eigen::Vector3d& value, int powers_of_ten) {
  begin_array();
  for (Eigen::Index i = 0; i < 3; ++i) {
    scaled(value[i], powers_of_ten);
  }
  end_array();
}

void JsonWriter::covariance(const astro::Matrix6d& covariance_si) {
  begin_array();
  for (Eigen::Index row = 0; row < 6; ++row) {
    for (Eigen::Index col = 0; col <= row; ++col) {
      scaled(covariance_si(row, col), detail::kKm2ToM2);
    }
  }
  end_array();
}

void JsonWriter::epoch(astro::Epoch value) {
  string(value.to_utc_iso(6));
}

void JsonWriter::value(const nlohmann::json& j) {
  before_value();
  out_ += j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace argus::io

namespace argus::io::detail {

void write_kinematics(JsonWriter& w, const Kinematics& value) {
  w.key("epoch");
  w.epoch(value.state.epoch);
  w.key("frame");
  w.string(astro::to_string(value.frame));
  w.key("position_km");
  w.vector3(value.state.position_m, kKmToM);
  w.key("velocity_kms");
  w.vector3(value.state.velocity_mps, kKmToM);
  if (value.covariance) {
    w.key("covariance");
    w.covariance(*value.covariance);
  }
}

nlohmann::json covariance_to_json(const astro::Matrix6d& covariance_si) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index row = 0; row < 6; ++row) {
    for (Eigen::Index col = 0; col <= row; ++col) {
      out.push_back(scale_exact(covariance_si(row, col), -kKm2ToM2));
    }
  }
  return out;
}

void kinematics_to_json(const Kinematics& kinematics, nlohmann::json& object) {
  const auto to_km = [](const Eigen::Vector3d& v) {
    return nlohmann::json::array(
        {scale_exact(v.x(), -kKmToM), scale_exact(v.y(), -kKmToM), scale_exact(v.z(), -kKmToM)});
  };
  object["epoch"] = kinematics.state.epoch.to_utc_iso(6);
  object["frame"] = std::string(astro::to_string(kinematics.frame));
  object["position_km"] = to_km(kinematics.state.position_m);
  object["velocity_kms"] = to_km(kinematics.state.velocity_mps);
  if (kinematics.covariance) {
    object["covariance"] = covariance_to_json(*kinematics.covariance);
  }
}

}  // namespace argus::io::detail
