#pragma once
// Errors of the DDS layer.
//
// Every Cyclone call that can fail goes through check(): a negative dds_return_t becomes a
// DdsError that says which call failed and why (dds_strretcode), and keeps the code so that
// callers can tell a timeout from a broken entity. Records that the wire types cannot hold
// (a string over its IDL bound, too many burns) are refused before writing with an EncodeError.
#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace argus::bus {

class DdsError : public std::runtime_error {
 public:
  DdsError(dds_return_t code, std::string_view call);
  dds_return_t code() const { return code_; }
  // The Cyclone function (or Argus operation) that failed, e.g. "dds_create_participant".
  const std::string& call() const { return call_; }

 private:
  dds_return_t code_;
  std::string call_;
};

// Returns `result` when it is not an error (>= 0: entity handles, counts, DDS_RETCODE_OK);
// throws DdsError naming `call` otherwise. dds_entity_t and dds_return_t are both int32_t.
dds_return_t check(dds_return_t result, std::string_view call);

// A record that does not fit the IDL type: `field` names the member, `reason` is a stable code
// ("too-long": string over its bound, "too-many": sequence over its bound, "embedded-nul":
// a string with a NUL byte, which C strings would silently cut).
class EncodeError : public std::invalid_argument {
 public:
  EncodeError(std::string reason, std::string field, const std::string& message)
      : std::invalid_argument(message), reason_(std::move(reason)), field_(std::move(field)) {}
  const std::string& reason() const { return reason_; }
  const std::string& field() const { return field_; }

 private:
  std::string reason_;
  std::string field_;
};

}  // namespace argus::bus
