// Time scales, leap seconds and ISO-8601 text.
#include "argus/astro/time.hpp"

#include <erfa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

namespace argus::astro {
namespace {

constexpr std::int64_t kNs = 1'000'000'000;

Epoch utc(std::string_view text) {
  return Epoch::from_utc_iso(text);
}

TEST(Time, J2000IsTtNoonAndPrintsAsUtc) {
  // J2000.0 = 2000-01-01T12:00:00 TT = 11:59:27.816 TAI; TAI - UTC was 32 s in 2000, so
  // 11:58:55.816 UTC (IERS Conventions 2010, ch. 10; IERS Bulletin C).
  const Epoch j2000 = Epoch::from_tai_ns(0);
  EXPECT_EQ(j2000.to_utc_iso(3), "2000-01-01T11:58:55.816Z");
  EXPECT_EQ(Epoch::from_calendar(2000, 1, 1, 12, 0, 0.0, TimeScale::TT), j2000);
  EXPECT_EQ(Epoch::from_calendar(2000, 1, 1, 11, 59, 27.816, TimeScale::TAI), j2000);
  EXPECT_EQ(utc("2000-01-01T11:58:55.816Z"), j2000);
  EXPECT_EQ(j2000.julian_date(TimeScale::TT).value(), 2451545.0);
  EXPECT_EQ(j2000.scale_ns(TimeScale::TT), 0);
  EXPECT_EQ(j2000.scale_ns(TimeScale::TAI), -32'184'000'000);
  EXPECT_EQ(j2000.scale_ns(TimeScale::UTC), -64'184'000'000);
  EXPECT_EQ(j2000.scale_ns(TimeScale::GPS), -51'184'000'000);
  EXPECT_EQ(j2000.tt_seconds_since_j2000(), 0.0);
}

TEST(Time, LeapSecondTableValues) {
  // IERS Bulletin C: TAI - UTC = 32 s from 1999-01-01, 36 s from 2015-07-01, 37 s from
  // 2017-01-01; 10 s at the start of 1972.
  EXPECT_EQ(tai_minus_utc_s(utc("1999-06-15T00:00:00Z")), 32.0);
  EXPECT_EQ(tai_minus_utc_s(utc("2005-12-31T23:59:59Z")), 32.0);
  EXPECT_EQ(tai_minus_utc_s(utc("2006-01-01T00:00:00Z")), 33.0);
  EXPECT_EQ(tai_minus_utc_s(utc("2016-06-01T00:00:00Z")), 36.0);
  EXPECT_EQ(tai_minus_utc_s(utc("2017-01-01T00:00:00Z")), 37.0);
  EXPECT_EQ(tai_minus_utc_s(utc("2026-03-01T12:00:00Z")), 37.0);
  EXPECT_EQ(tai_minus_utc_s(utc("1972-01-01T00:00:00Z")), 10.0);
}

TEST(Time, LeapSecondParsesPrintsAndCounts) {
  const Epoch before = utc("2016-12-31T23:59:59Z");
  const Epoch leap = utc("2016-12-31T23:59:60.5Z");
  const Epoch after = utc("2017-01-01T00:00:00Z");
  EXPECT_EQ(after.tai_ns() - before.tai_ns(), 2 * kNs);  // the minute had 61 seconds
  EXPECT_EQ(leap.tai_ns() - before.tai_ns(), 1'500'000'000);
  EXPECT_EQ(leap.to_utc_iso(), "2016-12-31T23:59:60.500000Z");
  EXPECT_EQ(before.plus_seconds(1.0).to_utc_iso(0), "2016-12-31T23:59:60Z");
  EXPECT_EQ(before.plus_seconds(2.0), after);
  EXPECT_EQ(tai_minus_utc_s(leap), 36.0);
  EXPECT_EQ(Epoch::from_calendar(2016, 12, 31, 23, 59, 60.5), leap);
  // Rounding to the printed digits may carry into the leap second, and through it.
  EXPECT_EQ(utc("2016-12-31T23:59:59.9999996Z").to_utc_iso(6), "2016-12-31T23:59:60.000000Z");
  EXPECT_EQ(utc("2016-12-31T23:59:60.9999996Z").to_utc_iso(6), "2017-01-01T00:00:00.000000Z");
  // The UTC reading (86400 s days) cannot tell the leap second from the next one; it maps
  // onto the instant after it.
  EXPECT_EQ(Epoch::from_scale_ns(TimeScale::UTC, leap.scale_ns(TimeScale::UTC)),
            after.plus_seconds(0.5));
  // Quasi-Julian dates follow ERFA: the leap day's fraction stretches over 86401 s.
  const JulianDate jd = leap.julian_date(TimeScale::UTC);
  EXPECT_DOUBLE_EQ(jd.jd2, 86400.5 / 86401.0);
  EXPECT_EQ(Epoch::from_julian_date(jd, TimeScale::UTC), leap);
}

TEST(Time, LeapSecondIsRejectedWhereThereIsNone) {
  EXPECT_THROW(utc("2017-12-31T23:59:60Z"), TimeError);
  EXPECT_THROW(utc("2016-12-31T23:58:60Z"), TimeError);
  EXPECT_THROW(utc("2016-12-31T23:59:61Z"), TimeError);
  EXPECT_THROW(Epoch::from_calendar(2016, 12, 31, 23, 59, 60.5, TimeScale::TAI), TimeError);
  EXPECT_THROW(Epoch::from_calendar(2017, 6, 30, 23, 59, 60.0), TimeError);
}

TEST(Time, IsoRoundTrips) {
  for (const char* text : {"2026-03-01T12:00:00.123456Z", "1999-12-31T23:59:59.999999Z",
                           "2004-04-06T07:51:28.386009Z", "1972-01-01T00:00:00.000000Z",
                           "2035-07-04T01:02:03.000001Z", "1980-01-06T00:00:00.000000Z"}) {
    EXPECT_EQ(utc(text).to_utc_iso(6), text);
  }
  const Epoch ns = utc("2026-03-01T12:00:00.123456789Z");
  EXPECT_EQ(ns.to_utc_iso(9), "2026-03-01T12:00:00.123456789Z");
  EXPECT_EQ(ns.to_utc_iso(3), "2026-03-01T12:00:00.123Z");
  EXPECT_EQ(ns.to_utc_iso(0), "2026-03-01T12:00:00Z");
  EXPECT_EQ(utc("2026-03-01T12:00:00.5Z").to_utc_iso(0), "2026-03-01T12:00:01Z");
  EXPECT_EQ(utc("2026-02-28T23:59:59.9999996Z").to_utc_iso(6), "2026-03-01T00:00:00.000000Z");
  EXPECT_THROW(ns.to_utc_iso(10), TimeError);
}

TEST(Time, IsoVariantsAreTheSameInstant) {
  const Epoch reference = utc("2026-03-01T12:00:00Z");
  EXPECT_EQ(utc("2026-03-01T12:00:00"), reference);
  EXPECT_EQ(utc("2026-03-01 12:00:00Z"), reference);
  EXPECT_EQ(utc("2026-03-01T12:00:00.000000000Z"), reference);
  EXPECT_EQ(utc("2026-060T12:00:00Z"), reference);  // 31 + 28 + 1
  EXPECT_EQ(utc("2024-366T00:00:00Z"), utc("2024-12-31T00:00:00Z"));
  // More than nine digits round to the nanosecond.
  EXPECT_EQ(utc("2026-03-01T12:00:00.0000000004Z"), reference);
  EXPECT_EQ(utc("2026-03-01T12:00:00.0000000005Z").tai_ns(), reference.tai_ns() + 1);
  EXPECT_EQ(utc("2026-03-01T12:00:59.9999999999Z"), utc("2026-03-01T12:01:00Z"));
}

TEST(Time, GarbageIsRejectedWithTheText) {
  for (const char* text : {"",
                           "garbage",
                           "2026-03-01",
                           "2026-03-01T12:00",
                           "2026-3-01T12:00:00Z",
                           "2026-03-1T12:00:00Z",
                           "26-03-01T12:00:00Z",
                           "2026-03-01T12:00:00.Z",
                           "2026-03-01T12:00:00ZZ",
                           "2026-03-01T12:00:00+01:00",
                           " 2026-03-01T12:00:00Z",
                           "2026-03-01T12:00:00Z ",
                           "2026-03-01t12:00:00Z",
                           "2026-03-01T24:00:00Z",
                           "2026-03-01T12:60:00Z",
                           "2026-03-01T12:00:60Z",
                           "2026-02-29T00:00:00Z",
                           "2026-13-01T00:00:00Z",
                           "2026-00-10T00:00:00Z",
                           "2026-04-31T00:00:00Z",
                           "2026-366T00:00:00Z",
                           "2026-000T00:00:00Z",
                           "2026-03-01T1:00:00Z",
                           "2026-03-01T12:00:00.12a",
                           "1959-12-31T00:00:00Z",
                           "+2026-03-01T12:00:00Z"}) {
    try {
      (void)utc(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const TimeError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + std::string(text) + "'"), std::string::npos)
          << e.what();
    }
  }
}

TEST(Time, ScalesDifferByTheirDefinitions) {
  const Epoch t = utc("2026-03-01T12:00:00Z");
  // GPS = TAI - 19 s; TT = TAI + 32.184 s; here TAI = UTC + 37 s.
  EXPECT_EQ(Epoch::from_calendar(2026, 3, 1, 12, 0, 37.0, TimeScale::TAI), t);
  EXPECT_EQ(Epoch::from_calendar(2026, 3, 1, 12, 0, 18.0, TimeScale::GPS), t);
  EXPECT_EQ(Epoch::from_calendar(2026, 3, 1, 12, 1, 9.184, TimeScale::TT), t);
  // GPS time started equal to UTC at 1980-01-06T00:00:00 (IS-GPS-200).
  EXPECT_EQ(Epoch::from_calendar(1980, 1, 6, 0, 0, 0.0, TimeScale::GPS),
            utc("1980-01-06T00:00:00Z"));
  for (TimeScale scale : {TimeScale::UTC, TimeScale::TAI, TimeScale::TT, TimeScale::GPS}) {
    EXPECT_EQ(Epoch::from_scale_ns(scale, t.scale_ns(scale)), t) << to_string(scale);
    EXPECT_EQ(Epoch::from_julian_date(t.julian_date(scale), scale), t) << to_string(scale);
  }
  EXPECT_EQ(to_string(TimeScale::GPS), "GPS");
}

TEST(Time, UtcJulianDateAgreesWithErfa) {
  // Independent path: ERFA's own UTC -> TAI -> TT on the quasi-JD we produce.
  for (const char* text : {"2004-04-06T07:51:28.386009Z", "2016-12-31T23:59:60.25Z",
                           "1965-10-01T06:00:00Z", "2026-03-01T12:00:00Z"}) {
    const Epoch t = utc(text);
    const JulianDate jd_utc = t.julian_date(TimeScale::UTC);
    double tai1 = 0.0, tai2 = 0.0, tt1 = 0.0, tt2 = 0.0;
    ASSERT_EQ(eraUtctai(jd_utc.jd1, jd_utc.jd2, &tai1, &tai2), 0) << text;
    ASSERT_EQ(eraTaitt(tai1, tai2, &tt1, &tt2), 0);
    const double erfa_tt_s = ((tt1 - 2451545.0) + tt2) * 86400.0;
    EXPECT_NEAR(t.tt_seconds_since_j2000(), erfa_tt_s, 1e-6) << text;
  }
}

TEST(Time, PreLeapSecondUtcDriftsAsTabulated) {
  // Before 1972 UTC drifted against TAI: from 1962-01-01 to 1963-11-01,
  // TAI - UTC = 1.8458580 s + (MJD - 37665) * 0.0011232 s (USNO tai-utc.dat, as in ERFA eraDat).
  const Epoch a = utc("1962-03-01T00:00:00Z");
  const Epoch b = utc("1962-03-11T00:00:00Z");
  EXPECT_NEAR(tai_minus_utc_s(a), 1.8458580 + (37724 - 37665) * 0.0011232, 1e-9);
  EXPECT_NEAR(tai_minus_utc_s(b) - tai_minus_utc_s(a), 10 * 0.0011232, 1e-9);
  EXPECT_EQ(utc(a.to_utc_iso(9)), a);
  EXPECT_EQ(a.to_utc_iso(6), "1962-03-01T00:00:00.000000Z");
}

TEST(Time, ShiftsAndDifferences) {
  const Epoch t = utc("2026-03-01T12:00:00Z");
  EXPECT_EQ(t.plus_seconds(86400.0), utc("2026-03-02T12:00:00Z"));
  EXPECT_EQ(t.plus_seconds(1e-9).tai_ns(), t.tai_ns() + 1);
  EXPECT_EQ(t.plus_seconds(-0.25).to_utc_iso(3), "2026-03-01T11:59:59.750Z");
  EXPECT_DOUBLE_EQ(utc("2026-03-02T00:00:00Z").seconds_since(t), 43200.0);
  EXPECT_LT(t, t.plus_seconds(1e-9));
  EXPECT_THROW((void)t.plus_seconds(1e300), TimeError);
}

}  // namespace
}  // namespace argus::astro

namespace argus::astro {
namespace {

// Found by fuzzing the state JSONL parser: a year past int64 nanoseconds' reach overflowed.
TEST(Time, YearsBeyondTheEpochRangeAreRejectedNotOverflowed) {
  EXPECT_THROW(Epoch::from_utc_iso("2447-03-01T12:00:00Z"), TimeError);
  EXPECT_THROW(Epoch::from_utc_iso("9999-12-31T23:59:59Z"), TimeError);
  EXPECT_THROW(Epoch::from_calendar(2447, 3, 1, 12, 0, 0.0), TimeError);
  EXPECT_NO_THROW(Epoch::from_utc_iso("2199-12-31T23:59:59Z"));
}

}  // namespace
}  // namespace argus::astro

namespace argus::astro {
namespace {

TEST(Time, DatesBeyondTheInt64NanosecondRangeAreRefused) {
  // An Epoch holds int64 ns from J2000 (+-292 years): a year 11 or 2400 (a label file's
  // mangled year, found by fuzz_labels) is a TimeError, not a signed overflow.
  EXPECT_THROW(Epoch::from_calendar(11, 9, 1, 11, 13, 0.0, TimeScale::TAI), TimeError);
  EXPECT_THROW(Epoch::from_calendar(2400, 1, 1, 0, 0, 0.0, TimeScale::TT), TimeError);
  EXPECT_THROW(Epoch::from_calendar(11, 9, 1, 11, 13, 0.0, TimeScale::UTC), TimeError);
  EXPECT_THROW(Epoch::from_utc_iso("0011-09-01T11:13:00Z"), TimeError);
  // Inside the range, still fine.
  EXPECT_NO_THROW(Epoch::from_calendar(2250, 1, 1, 0, 0, 0.0, TimeScale::TAI));
  EXPECT_NO_THROW(Epoch::from_calendar(1750, 1, 1, 0, 0, 0.0, TimeScale::TT));
  // And the other way: the ends of int64 (a hostile producer's epoch_tai_ns) have no date,
  // refused before the UTC bookkeeping could overflow (UBSan found it).
  for (const std::int64_t tai_ns :
       {std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::min()}) {
    EXPECT_THROW(static_cast<void>(Epoch::from_tai_ns(tai_ns).to_utc_iso()), TimeError);
  }
}

}  // namespace
}  // namespace argus::astro
