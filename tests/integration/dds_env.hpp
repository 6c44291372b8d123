#pragma once
// For tests whose child processes each need their own DDS profile (suites without a
// CYCLONEDDS_URI of their own; ARGUS_SOURCE_DIR from tests/integration/CMakeLists.txt): runs
// argv through env(1) with CYCLONEDDS_URI = the loopback profile, followed by `extra_profiles`
// (Cyclone merges a comma-separated list, e.g. a DDS Security fragment), and any `variables`
// ("NAME=value") before it.
#include <string>
#include <vector>

namespace argus::testing {

inline std::vector<std::string> with_loopback_dds(std::vector<std::string> argv,
                                                  const std::string& extra_profiles = "",
                                                  const std::vector<std::string>& variables = {}) {
  std::string uri = std::string("file://") + ARGUS_SOURCE_DIR + "/deploy/cyclonedds-loopback.xml";
  if (!extra_profiles.empty()) uri += "," + extra_profiles;
  std::vector<std::string> full{"/usr/bin/env"};
  full.insert(full.end(), variables.begin(), variables.end());
  full.push_back("CYCLONEDDS_URI=" + uri);
  full.insert(full.end(), argv.begin(), argv.end());
  return full;
}

}  // namespace argus::testing
