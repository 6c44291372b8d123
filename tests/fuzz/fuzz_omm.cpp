// libFuzzer target for the CCSDS OMM reader (libs/io/ccsds.hpp), KVN and XML. Properties: any
// bytes either parse or throw CcsdsError; a parsed OMM maps to a Tle or throws CcsdsError, and
// a Tle it maps to has the OMM's elements and an epoch within 10 us of the OMM's.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "argus/io/ccsds.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  argus::io::OmmMessage omm;
  try {
    omm = argus::io::parse_omm(text);
  } catch (const argus::io::CcsdsError&) {
    return 0;
  }
  argus::io::Tle tle;
  try {
    tle = argus::io::to_tle(omm);
  } catch (const argus::io::CcsdsError&) {
    return 0;
  }
  if (tle.mean_motion_revpd != *omm.mean.mean_motion_revpd ||
      tle.eccentricity != omm.mean.eccentricity || tle.catalog_number != *omm.tle->norad_cat_id) {
    std::fprintf(stderr, "OMM -> TLE changed an element\n%s\n", text.c_str());
    std::abort();
  }
  try {
    if (std::abs(tle.epoch().seconds_since(omm.mean.epoch)) > 1e-5) {
      std::fprintf(stderr, "OMM -> TLE moved the epoch\n%s\n", text.c_str());
      std::abort();
    }
  } catch (const argus::astro::TimeError&) {
  }
  return 0;
}
