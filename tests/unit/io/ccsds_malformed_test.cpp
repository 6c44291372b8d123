// The malformed corpus tests/data/ccsds/malformed/: each file is a blue-book example with one
// defect, and must be rejected with the reason, the 1-based line and the keyword of that defect
// (never a crash, never another exception type).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "argus/io/ccsds.hpp"

namespace argus::io {
namespace {

struct Expected {
  const char* file;
  const char* reason;
  std::size_t line;
  const char* keyword;
};

// Each defect as introduced (see tests/data/README.md); lines counted in the malformed file.
constexpr Expected kCorpus[] = {
    {"opm_bad_number.kvn", ccsds_reason::kBadNumber, 11, "X"},    // "6503.5.14"
    {"opm_bad_epoch.kvn", ccsds_reason::kBadEpoch, 10, "EPOCH"},  // month 13
    // Found by fuzz_opm: a year before UTC existed overflowed the time library.
    {"opm_epoch_year_1012.kvn", ccsds_reason::kBadEpoch, 10, "EPOCH"},
    {"opm_missing_z_dot.kvn", ccsds_reason::kMissingKeyword, 10, "Z_DOT"},  // block from EPOCH
    {"opm_bad_units.kvn", ccsds_reason::kBadUnits, 12, "Y"},                // [m] for km
    {"opm_time_system.kvn", ccsds_reason::kTimeSystem, 9, "TIME_SYSTEM"},   // TDB
    {"opm_duplicate.kvn", ccsds_reason::kDuplicateKeyword, 18, "MASS"},
    {"opm_unknown_keyword.kvn", ccsds_reason::kUnknownKeyword, 22, "WEIGHT"},
    {"opm_no_equals.kvn", ccsds_reason::kSyntax, 3, "ORIGINATOR"},
    {"opm_truncated.kvn", ccsds_reason::kMissingKeyword, 1, "CREATION_DATE"},
    {"opm_maneuver_incomplete.kvn", ccsds_reason::kMissingKeyword, 45, "MAN_DV_3"},
    {"opm_maneuver_positive_mass.kvn", ccsds_reason::kBadValue, 47, "MAN_DELTA_MASS"},
    {"opm_covariance_incomplete.kvn", ccsds_reason::kBadCovariance, 23, "CZ_DOT_Y_DOT"},
    {"opm_negative_variance.kvn", ccsds_reason::kBadCovariance, 25, "CY_Y"},
    {"oem_epoch_order.kvn", ccsds_reason::kEpochOrder, 23, "EPOCH"},
    {"oem_short_line.kvn", ccsds_reason::kSyntax, 22, ""},
    {"oem_no_meta_stop.kvn", ccsds_reason::kSyntax, 20, "META_STOP"},
    {"oem_covariance_short.kvn", ccsds_reason::kBadCovariance, 31, "CZ_DOT_Z_DOT"},
    {"omm_negative_eccentricity.kvn", ccsds_reason::kBadValue, 13, "ECCENTRICITY"},
    {"oem_bad_xml.xml", ccsds_reason::kSyntax, 46, ""},  // "<X_DOT>5.19</X_DOT" unclosed
    {"oem_xml_bad_units.xml", ccsds_reason::kBadUnits, 44, "Y"},
    {"omm_xml_bad_number.xml", ccsds_reason::kBadNumber, 25, "MEAN_MOTION"},
    {"opm_xml_no_originator.xml", ccsds_reason::kMissingKeyword, 6, "ORIGINATOR"},
    {"opm_xml_unknown_element.xml", ccsds_reason::kUnknownKeyword, 37, "SPIN"},
};

std::string malformed_dir() {
  return std::string(ARGUS_TEST_DATA_DIR) + "/ccsds/malformed";
}

TEST(CcsdsMalformed, EveryFileGivesItsPreciseError) {
  for (const Expected& expected : kCorpus) {
    SCOPED_TRACE(expected.file);
    std::ifstream in(malformed_dir() + "/" + expected.file, std::ios::binary);
    ASSERT_TRUE(in);
    std::stringstream text;
    text << in.rdbuf();
    try {
      (void)parse_odm_document(text.str());
      ADD_FAILURE() << "accepted";
    } catch (const CcsdsError& e) {
      EXPECT_EQ(e.reason(), expected.reason) << e.what();
      EXPECT_EQ(e.line_number(), expected.line) << e.what();
      EXPECT_EQ(e.keyword(), expected.keyword) << e.what();
      // The message leads with the location, for people.
      EXPECT_EQ(std::string(e.what()).rfind("line " + std::to_string(expected.line) + ": ", 0), 0u)
          << e.what();
    }
  }
}

TEST(CcsdsMalformed, TheTableCoversTheWholeFolder) {
  std::set<std::string> listed;
  for (const Expected& expected : kCorpus) listed.insert(expected.file);
  std::set<std::string> present;
  for (const auto& entry : std::filesystem::directory_iterator(malformed_dir())) {
    present.insert(entry.path().filename().string());
  }
  EXPECT_EQ(listed, present);
}

}  // namespace
}  // namespace argus::io
