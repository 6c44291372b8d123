#pragma once
#include <stdexcept>
#include <string>
#include <utility>

namespace argus::io {

// The stable reason codes of ParseError (counted by the daemon, shown in track events).
namespace reason {
inline constexpr char kBadJson[] = "bad-json";            // not JSON; the message has the byte
inline constexpr char kMissingField[] = "missing-field";  // a required member is absent or null
inline constexpr char kWrongType[] = "wrong-type";        // e.g. a string where a number belongs
inline constexpr char kUnknownFrame[] = "unknown-frame";
inline constexpr char kNonFinite[] = "non-finite";  // a number overflows (1e999, or in SI units)
inline constexpr char kBadEpoch[] = "bad-epoch";
inline constexpr char kBadCovariance[] = "bad-covariance";  // not 21 numbers, negative variance
inline constexpr char kObjectIdTooLong[] = "object-id-too-long";  // > kMaxObjectIdLength bytes
inline constexpr char kEmptyObjectId[] = "empty-object-id";
inline constexpr char kBadValue[] = "bad-value";  // out of range: negative drag, unknown model...
}  // namespace reason

// A record that cannot be read. `reason` is a stable machine-readable code ("bad-json",
// "missing-field", "unknown-frame", "non-finite", "bad-epoch", "bad-covariance", ...; see
// `reason` above) that the daemon counts; `field` is the path of the offending member
// ("position_km[1]", "burns[0].start"; empty for the line as a whole); what() says which field
// and value, for people.
class ParseError : public std::runtime_error {
 public:
  ParseError(std::string reason, std::string field, const std::string& message)
      : std::runtime_error(message), reason_(std::move(reason)), field_(std::move(field)) {}
  const std::string& reason() const { return reason_; }
  const std::string& field() const { return field_; }

 private:
  std::string reason_;
  std::string field_;
};

}  // namespace argus::io
