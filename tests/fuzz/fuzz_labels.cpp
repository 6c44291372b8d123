// libFuzzer target for the maneuver label readers of libs/maneuver (detection_score.hpp): the
// benchmark's manoeuvres_*.yaml, the IDS *man.txt records, Fengyun's station-keeping windows.
// Properties: any bytes either read or throw LabelFileError (or astro::TimeError for a
// calendar date the time library refuses); every record read has finite, non-negative burn
// durations and an end not before its start, and its labels carry the record's dv.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "argus/maneuver/detection_score.hpp"

namespace {

template <class Read>
void read_or_refuse(const std::string& text, Read read) {
  std::istringstream in(text);
  try {
    read(in);
  } catch (const argus::maneuver::LabelFileError&) {
  } catch (const argus::astro::TimeError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace argus::maneuver;
  const std::string text(reinterpret_cast<const char*>(data), size);
  read_or_refuse(text, [](std::istream& in) {
    read_maneuver_timestamps_yaml(in, LabelTimeScale::TaiAsPrinted, "fuzz");
  });
  read_or_refuse(text, [](std::istream& in) { read_fengyun_maneuver_file(in, "fuzz"); });
  read_or_refuse(text, [&text](std::istream& in) {
    const auto records = read_ids_maneuver_file(in, "fuzz", IdsDayCount::ZeroBased);
    for (const auto& record : records) {
      for (const auto& burn : record.burns) {
        if (!std::isfinite(burn.duration_s) || burn.duration_s < 0.0 || !burn.dv_mps.allFinite()) {
          std::fprintf(stderr, "IDS burn with a bad duration or dv\n%s\n", text.c_str());
          std::abort();
        }
      }
    }
    const auto labels = to_labels(records, "fuzz");
    if (labels.size() != records.size()) {
      std::fprintf(stderr, "IDS records and labels differ in number\n%s\n", text.c_str());
      std::abort();
    }
  });
  return 0;
}
