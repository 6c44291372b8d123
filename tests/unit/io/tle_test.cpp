// TLE parsing: fields of a published set, checksums, alpha-5, exponent fields, epoch years,
// three-line and history files, and errors that say where they are.
#include "argus/io/tle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace {

using argus::io::parse_tle;
using argus::io::Tle;
using argus::io::TleError;

// The first set of Vallado's verification file (AIAA 2006-6753, SGP4-VER.TLE): Vanguard 1.
const std::string kLine1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
const std::string kLine2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

// `line` with its checksum digit (column 69) recomputed.
std::string with_checksum(std::string line) {
  line.resize(68);
  line += static_cast<char>('0' + argus::io::tle_checksum(line));
  return line;
}

std::string replace(std::string line, std::size_t first_column, const std::string& text) {
  line.replace(first_column - 1, text.size(), text);
  return with_checksum(line);
}

TEST(Tle, ParsesEveryFieldOfAPublishedSet) {
  const Tle tle = parse_tle(kLine1, kLine2);
  EXPECT_EQ(tle.catalog_number, 5u);
  EXPECT_EQ(tle.classification, 'U');
  EXPECT_EQ(tle.international_designator, "58002B");
  EXPECT_EQ(tle.epoch_year, 2000);
  EXPECT_DOUBLE_EQ(tle.epoch_day_of_year, 179.78495062);
  EXPECT_DOUBLE_EQ(tle.mean_motion_dot_revpd2, 0.00000023);
  EXPECT_DOUBLE_EQ(tle.mean_motion_ddot_revpd3, 0.0);
  EXPECT_DOUBLE_EQ(tle.bstar_per_earth_radii, 0.28098e-4);
  EXPECT_EQ(tle.ephemeris_type, 0);
  EXPECT_EQ(tle.element_set_number, 475);
  EXPECT_DOUBLE_EQ(tle.inclination_deg, 34.2682);
  EXPECT_DOUBLE_EQ(tle.raan_deg, 348.7242);
  EXPECT_DOUBLE_EQ(tle.eccentricity, 0.1859667);
  EXPECT_DOUBLE_EQ(tle.arg_perigee_deg, 331.7664);
  EXPECT_DOUBLE_EQ(tle.mean_anomaly_deg, 19.3264);
  EXPECT_DOUBLE_EQ(tle.mean_motion_revpd, 10.82419157);
  EXPECT_EQ(tle.revolution_number, 41366);
  EXPECT_TRUE(tle.name.empty());
}

TEST(Tle, ChecksumOfPublishedLines) {
  EXPECT_EQ(argus::io::tle_checksum(kLine1), 3);
  EXPECT_EQ(argus::io::tle_checksum(kLine2), 7);
  // '-' counts one, letters and '+' nothing.
  EXPECT_EQ(argus::io::tle_checksum("1 -+A9"), (1 + 1 + 9) % 10);
}

TEST(Tle, ChecksumErrorSaysLineColumnExpectedAndActual) {
  std::string bad = kLine2;
  bad[68] = '2';
  try {
    parse_tle(kLine1, bad, {}, 41);
    FAIL() << "no error";
  } catch (const TleError& e) {
    EXPECT_EQ(e.reason(), "tle-checksum");
    EXPECT_EQ(e.line_number(), 42u);  // line 2 of a set whose line 1 is file line 41
    EXPECT_EQ(e.column(), 69u);
    const std::string what = e.what();
    EXPECT_NE(what.find("line 42"), std::string::npos) << what;
    EXPECT_NE(what.find("expected 7"), std::string::npos) << what;
    EXPECT_NE(what.find("found '2'"), std::string::npos) << what;
  }
  // A corrupted digit elsewhere is caught by the checksum too.
  std::string corrupted = kLine1;
  corrupted[21] = '1';  // day 179.78... -> 171.78...
  EXPECT_THROW(parse_tle(corrupted, kLine2), TleError);
  // ... unless checks are off.
  argus::io::TleParseOptions lenient;
  lenient.verify_checksum = false;
  EXPECT_NO_THROW(parse_tle(kLine1, bad, lenient));
}

TEST(Tle, Alpha5CatalogNumbers) {
  EXPECT_EQ(argus::io::parse_alpha5("A0001"), 100001u);
  EXPECT_EQ(argus::io::parse_alpha5("B1234"), 111234u);
  EXPECT_EQ(argus::io::parse_alpha5("H9999"), 179999u);
  EXPECT_EQ(argus::io::parse_alpha5("J0000"), 180000u);  // I is skipped
  EXPECT_EQ(argus::io::parse_alpha5("P0000"), 230000u);  // O is skipped
  EXPECT_EQ(argus::io::parse_alpha5("Z9999"), 339999u);
  EXPECT_EQ(argus::io::parse_alpha5("25544"), 25544u);
  EXPECT_EQ(argus::io::parse_alpha5("    5"), 5u);
  EXPECT_FALSE(argus::io::parse_alpha5("I0001"));
  EXPECT_FALSE(argus::io::parse_alpha5("O0001"));
  EXPECT_FALSE(argus::io::parse_alpha5("a0001"));
  EXPECT_FALSE(argus::io::parse_alpha5("A001"));
  EXPECT_FALSE(argus::io::parse_alpha5("12a45"));
  for (std::uint32_t n : {0u, 5u, 99999u, 100000u, 179999u, 180000u, 229999u, 230000u, 339999u}) {
    const auto text = argus::io::format_alpha5(n);
    ASSERT_TRUE(text) << n;
    EXPECT_EQ(text->size(), 5u);
    EXPECT_EQ(argus::io::parse_alpha5(*text), n) << *text;
  }
  EXPECT_FALSE(argus::io::format_alpha5(340000u));

  const Tle tle = parse_tle(replace(kLine1, 3, "A0001"), replace(kLine2, 3, "A0001"));
  EXPECT_EQ(tle.catalog_number, 100001u);
}

TEST(Tle, ExponentFields) {
  // Negative B* and negative second derivative, as in the verification set's 21897 and 16925.
  const Tle tle = parse_tle(replace(kLine1, 45, "-30915-6 -13525-3"), kLine2);
  EXPECT_DOUBLE_EQ(tle.mean_motion_ddot_revpd3, -0.30915e-6);
  EXPECT_DOUBLE_EQ(tle.bstar_per_earth_radii, -0.13525e-3);
  const Tle plus = parse_tle(replace(kLine1, 54, " 12345+1"), kLine2);
  EXPECT_DOUBLE_EQ(plus.bstar_per_earth_radii, 1.2345);
  const Tle zero_minus = parse_tle(replace(kLine1, 54, " 00000-0"), kLine2);
  EXPECT_EQ(zero_minus.bstar_per_earth_radii, 0.0);
  try {
    parse_tle(replace(kLine1, 54, " 1x345-4"), kLine2, {}, 7);
    FAIL() << "no error";
  } catch (const TleError& e) {
    EXPECT_EQ(e.reason(), "tle-field");
    EXPECT_EQ(e.field(), "bstar");
    EXPECT_EQ(e.line_number(), 7u);
    EXPECT_EQ(e.column(), 54u);
  }
}

TEST(Tle, TwoDigitEpochYears) {
  auto year_of = [](const std::string& yy) {
    return parse_tle(replace(kLine1, 19, yy), kLine2).epoch_year;
  };
  EXPECT_EQ(year_of("57"), 1957);
  EXPECT_EQ(year_of("99"), 1999);
  EXPECT_EQ(year_of("00"), 2000);
  EXPECT_EQ(year_of("56"), 2056);
}

TEST(Tle, EpochAsInstantAndAsSgp4Count) {
  const Tle tle = parse_tle(kLine1, kLine2);
  // 2000 day 179.78495062 = 2000-06-27 18:50:19.7336 UTC (tcppver.out prints 2000 6 28
  // 0:50:19.733571 at t = 360 min).
  EXPECT_EQ(tle.epoch().to_utc_iso(3), "2000-06-27T18:50:19.734Z");
  // JD 2451544.5 (2000-01-01T00:00) - 2433281.5 = 18263 days, plus 178.78495062.
  EXPECT_NEAR(tle.epoch_days_since_1950(), 18263.0 + 178.78495062, 2e-9);  // JD double grid

  const auto elements = argus::io::to_sgp4_elements(tle);
  constexpr double kPi = 3.14159265358979323846;
  EXPECT_NEAR(elements.mean_motion_radpmin, 10.82419157 * 2.0 * kPi / 1440.0, 1e-15);
  EXPECT_NEAR(elements.inclination_rad, 34.2682 * kPi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(elements.eccentricity, 0.1859667);
  EXPECT_DOUBLE_EQ(elements.bstar_per_earth_radii, 0.28098e-4);
}

TEST(Tle, RejectsMalformedLines) {
  auto reason_of = [](const std::string& l1, const std::string& l2) -> std::string {
    try {
      parse_tle(l1, l2);
    } catch (const TleError& e) {
      return e.reason();
    }
    return "accepted";
  };
  EXPECT_EQ(reason_of(kLine1.substr(0, 60), kLine2), "tle-length");
  EXPECT_EQ(reason_of(kLine1 + " extra", kLine2), "tle-length");
  EXPECT_EQ(reason_of(kLine2, kLine1), "tle-line-number");
  EXPECT_EQ(reason_of(kLine1, replace(kLine2, 3, "00006")), "tle-catalog-mismatch");
  EXPECT_EQ(reason_of(kLine1, replace(kLine2, 27, "18a9667")), "tle-field");
  // Trailing blanks and CR are not content.
  EXPECT_EQ(reason_of(kLine1 + "  \r", kLine2 + "\r"), "accepted");
}

TEST(TleFile, ThreeLineTwoLineCommentsAndCrlf) {
  std::string l1b = replace(kLine1, 3, "25544");
  std::string l2b = replace(kLine2, 3, "25544");
  std::string l1c = replace(kLine1, 3, "A0001");
  std::string l2c = replace(kLine2, 3, "A0001");
  std::istringstream in("# comment\r\n0 ISS (ZARYA)\r\n" + l1b + "\r\n" + l2b + "\r\n\r\n" +
                        kLine1 + "\n" + kLine2 + "\n" + "VANGUARD 1 DEB  \n" + l1c + "\n" + l2c +
                        "\n");
  const auto file = argus::io::read_tle_file(in);
  ASSERT_TRUE(file.rejected.empty()) << file.rejected.front().error.what();
  ASSERT_EQ(file.element_sets.size(), 3u);
  EXPECT_EQ(file.element_sets[0].name, "ISS (ZARYA)");
  EXPECT_EQ(file.element_sets[0].catalog_number, 25544u);
  EXPECT_EQ(file.element_sets[0].line_number, 3u);
  EXPECT_EQ(file.element_sets[1].name, "");
  EXPECT_EQ(file.element_sets[1].line_number, 6u);
  EXPECT_EQ(file.element_sets[2].name, "VANGUARD 1 DEB");
  EXPECT_EQ(file.element_sets[2].catalog_number, 100001u);
  EXPECT_EQ(file.element_sets[2].line_number, 9u);
}

TEST(TleFile, HistoryFileWithThousandsOfSetsAndErrorsWithLineNumbers) {
  // 5000 sets of one object at successive epochs; set 1234 has a bad checksum and set 3000
  // lacks its line 2. The reader reports both, with their lines, and reads all the others.
  constexpr int kSets = 5000;
  std::ostringstream text;
  std::size_t line = 0;
  std::size_t bad_checksum_line = 0, missing_line = 0;
  for (int i = 0; i < kSets; ++i) {
    // Room for any int in both fields: GCC at -O1 (the sanitizer build) cannot bound them.
    char epoch[32];
    std::snprintf(epoch, sizeof epoch, "%03d.%08d", 1 + i / 20, (i % 20) * 5000000);
    char set_number[8];
    std::snprintf(set_number, sizeof set_number, "%4d", i % 10000);
    std::string l1 = replace(replace(kLine1, 21, epoch), 65, set_number);
    std::string l2 = kLine2;
    if (i == 1234) {
      l2[68] = static_cast<char>('0' + (l2[68] - '0' + 1) % 10);
      bad_checksum_line = line + 2;
    }
    text << l1 << '\n';
    ++line;
    if (i == 3000) {
      missing_line = line;
      continue;
    }
    text << l2 << '\n';
    ++line;
  }
  std::istringstream in(text.str());
  const auto file = argus::io::read_tle_file(in);
  EXPECT_EQ(file.element_sets.size(), static_cast<std::size_t>(kSets - 2));
  ASSERT_EQ(file.rejected.size(), 2u);
  EXPECT_EQ(file.rejected[0].line_number, bad_checksum_line);
  EXPECT_EQ(file.rejected[0].error.reason(), "tle-checksum");
  EXPECT_EQ(file.rejected[1].line_number, missing_line);
  EXPECT_EQ(file.rejected[1].error.reason(), "tle-missing-line");
  // The set after the missing line 2 is still read, from the right line.
  EXPECT_EQ(file.element_sets[2999].element_set_number, 3001);
  EXPECT_EQ(file.element_sets[2999].line_number, missing_line + 1);
  EXPECT_EQ(file.element_sets.back().element_set_number, kSets - 1);
  EXPECT_DOUBLE_EQ(file.element_sets.back().epoch_day_of_year, 250.95);
}

}  // namespace
