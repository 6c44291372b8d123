// libFuzzer target for the CCSDS OEM reader (libs/io/ccsds.hpp), KVN and XML. Properties: any
// bytes either parse or throw CcsdsError; a parsed OEM has, per segment, strictly increasing
// epochs within START_TIME..STOP_TIME, one line number per state, and accelerations for all
// states or none; its conversion to Argus records gives one record per state or throws
// CcsdsError.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "argus/io/ccsds.hpp"

namespace {
[[noreturn]] void broken(const char* what, const std::string& text) {
  std::fprintf(stderr, "OEM invariant broken: %s\n%s\n", what, text.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  argus::io::OemMessage oem;
  try {
    oem = argus::io::parse_oem(text);
  } catch (const argus::io::CcsdsError&) {
    return 0;
  }
  std::size_t total = 0;
  for (const auto& segment : oem.segments) {
    if (segment.states.empty()) broken("empty segment", text);
    if (segment.state_lines.size() != segment.states.size()) broken("state lines", text);
    if (!segment.accelerations_mps2.empty() &&
        segment.accelerations_mps2.size() != segment.states.size()) {
      broken("accelerations", text);
    }
    for (std::size_t i = 0; i < segment.states.size(); ++i) {
      const auto epoch = segment.states[i].epoch;
      if (epoch < segment.start_time || segment.stop_time < epoch) broken("span", text);
      if (i > 0 && !(segment.states[i - 1].epoch < epoch)) broken("order", text);
    }
    total += segment.states.size();
  }
  try {
    if (argus::io::to_state_records(oem).size() != total) broken("record count", text);
  } catch (const argus::io::ParseError&) {
  }
  return 0;
}
