#include "argus/bus/error.hpp"

#include <string>

namespace argus::bus {

namespace {

std::string describe(dds_return_t code, std::string_view call) {
  std::string text(call);
  text += ": ";
  text += dds_strretcode(code);
  text += " (";
  text += std::to_string(code);
  text += ")";
  return text;
}

}  // namespace

DdsError::DdsError(dds_return_t code, std::string_view call)
    : std::runtime_error(describe(code, call)), code_(code), call_(call) {}

dds_return_t check(dds_return_t result, std::string_view call) {
  if (result < 0) {
    throw DdsError(result, call);
  }
  return result;
}

}  // namespace argus::bus
