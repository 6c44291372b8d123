#pragma once
#include <gtest/gtest.h>

#include <string>

#include "argus/testing/temp_dir.hpp"

namespace argus::testing {

// Paths of the binaries under test, from tests/integration/CMakeLists.txt.
inline std::string argusd_binary() {
  return ARGUSD_BIN;
}
inline std::string argus_binary() {
  return ARGUS_BIN;
}

}  // namespace argus::testing
