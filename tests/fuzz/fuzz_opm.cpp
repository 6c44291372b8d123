// libFuzzer target for the CCSDS OPM reader (libs/io/ccsds.hpp), KVN and XML. Properties: any
// bytes either parse or throw CcsdsError (nothing else, no crash); a parsed OPM converts to an
// Argus record or throws CcsdsError; a parsed OPM that the writer accepts reads back with the
// same state, covariance and maneuvers, bit for bit.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "argus/io/ccsds.hpp"

namespace {

[[noreturn]] void broken(const char* what, const std::string& text) {
  std::fprintf(stderr, "OPM round trip broken: %s\n%s\n", what, text.c_str());
  std::abort();
}

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  argus::io::OpmMessage opm;
  try {
    opm = argus::io::parse_opm(text);
  } catch (const argus::io::CcsdsError&) {
    return 0;
  }
  try {
    (void)argus::io::to_state_record(opm);
  } catch (const argus::io::ParseError&) {
  }
  std::string written;
  try {
    written = argus::io::format_opm(opm);
  } catch (const std::invalid_argument&) {
    return 0;  // e.g. a comment with a control character: the writer refuses it
  }
  argus::io::OpmMessage back;
  try {
    back = argus::io::parse_opm(written);
  } catch (const argus::io::CcsdsError& e) {
    broken(e.what(), written);
  }
  if (back.state.epoch != opm.state.epoch) broken("epoch", written);
  for (int i = 0; i < 3; ++i) {
    if (!same(back.state.position_m[i], opm.state.position_m[i]) ||
        !same(back.state.velocity_mps[i], opm.state.velocity_mps[i])) {
      broken("state", written);
    }
  }
  if (back.covariance.has_value() != opm.covariance.has_value()) broken("covariance", written);
  if (back.covariance) {
    for (int i = 0; i < 36; ++i) {
      if (!same(back.covariance->matrix.data()[i], opm.covariance->matrix.data()[i])) {
        broken("covariance term", written);
      }
    }
  }
  if (back.maneuvers.size() != opm.maneuvers.size()) broken("maneuver count", written);
  for (std::size_t k = 0; k < opm.maneuvers.size(); ++k) {
    const auto& a = opm.maneuvers[k];
    const auto& b = back.maneuvers[k];
    if (a.epoch_ignition != b.epoch_ignition || !same(a.duration_s, b.duration_s) ||
        !same(a.delta_mass_kg, b.delta_mass_kg) || a.ref_frame != b.ref_frame) {
      broken("maneuver", written);
    }
    for (int i = 0; i < 3; ++i) {
      if (!same(a.dv_mps[i], b.dv_mps[i])) broken("maneuver dv", written);
    }
  }
  return 0;
}
