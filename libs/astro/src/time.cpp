// Epochs and time scales: integer-nanosecond arithmetic on TAI, with ERFA's leap-second table
// (eraDat) for UTC.
//
// UTC is handled as a calendar day number plus nanoseconds into that day: a UTC day starts at
// TAI = day start + (TAI - UTC at 0h of that day) and ends where the next one starts, so a day
// that carries a leap second is 86401 SI seconds long and its last second reads 23:59:60. ERFA's
// quasi-Julian-date convention for UTC (the day fraction stretched over 86401 s on such a day,
// see eraDtf2d / eraUtctai) is what julian_date(UTC) returns and from_julian_date(UTC) reads.
#include "argus/astro/time.hpp"

#include <erfa.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace argus::astro {
namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;
constexpr std::int64_t kNsPerDay = 86'400 * kNsPerSecond;
// An Epoch is int64 ns from J2000: +-292 years. Dates are supported within 106 000 days of
// J2000 (years 1710-2290), which leaves a margin of ~750 days for the scale offsets that the
// conversions add, so that none of them can overflow.
constexpr std::int64_t kMaxDaysFromJ2000 = 106'000;
// TT - TAI = 32.184 s exactly (IAU 1991 Resolution A4; IERS Conventions 2010, sect. 10.1).
constexpr std::int64_t kTtMinusTai_ns = 32'184'000'000;
// TAI - GPS = 19 s exactly (GPS time was set equal to UTC at 1980-01-06, when TAI - UTC = 19 s;
// IS-GPS-200, sect. 3.3.4).
constexpr std::int64_t kTaiMinusGps_ns = 19 * kNsPerSecond;
// J2000.0 day: 2000-01-01 is MJD 51544; its noon is JD 2451545.0.
constexpr int kMjdOf20000101 = 51544;
constexpr double kJdOfJ2000 = 2451545.0;
constexpr double kMjdZeroJd = 2400000.5;
// ERFA's leap-second table starts with UTC itself, in 1960.
constexpr int kFirstUtcYear = 1960;
// int64 nanoseconds from J2000 reach +-292 years; Argus accepts UTC dates up to 2200 and
// refuses later ones rather than overflow.
constexpr int kLastUtcYear = 2200;
constexpr std::int64_t kLastUtcMjd = 124'593;  // 2200-01-01

// Floor division and modulo for int64 (C++ rounds towards zero).
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

struct CivilDate {
  int year = 2000;
  int month = 1;
  int day = 1;
};

// Calendar date -> MJD day number through ERFA (which also validates the date).
std::int64_t mjd_of(const CivilDate& date, std::string_view context) {
  double djm0 = 0.0;
  double djm = 0.0;
  if (eraCal2jd(date.year, date.month, date.day, &djm0, &djm) != 0) {
    throw TimeError("invalid calendar date in '" + std::string(context) + "'");
  }
  return static_cast<std::int64_t>(djm);
}

CivilDate civil_of_mjd(std::int64_t mjd) {
  CivilDate date;
  double fraction = 0.0;
  if (eraJd2cal(kMjdZeroJd, static_cast<double>(mjd), &date.year, &date.month, &date.day,
                &fraction) != 0) {
    throw TimeError("date out of range (MJD " + std::to_string(mjd) + ")");
  }
  return date;
}

// TAI - UTC [ns] at `fraction_of_day` of UTC day `mjd` (ERFA table; before 1972 it drifts within
// the day, from 1972 on it is a whole number of seconds).
std::int64_t tai_minus_utc_ns(std::int64_t mjd, double fraction_of_day) {
  const CivilDate date = civil_of_mjd(mjd);
  if (date.year < kFirstUtcYear) {
    throw TimeError("UTC is not defined before 1960 (year " + std::to_string(date.year) + ")");
  }
  double delta_at_s = 0.0;
  const int status = eraDat(date.year, date.month, date.day, fraction_of_day, &delta_at_s);
  // status 1 = "dubious year" (past the table's last update): the last value still holds, since
  // leap seconds are announced six months ahead.
  if (status < 0) {
    throw TimeError("no leap-second data for " + std::to_string(date.year) + "-" +
                    std::to_string(date.month) + "-" + std::to_string(date.day));
  }
  return std::llround(delta_at_s * 1e9);
}

// TAI ns since 2000-01-01T00:00:00 TAI (the count used for UTC bookkeeping here).
std::int64_t tai_ns_since_2000_midnight(std::int64_t tai_ns_since_j2000) {
  return tai_ns_since_j2000 - kTtMinusTai_ns + kNsPerDay / 2;
}

// Start of UTC day `mjd`, as TAI ns since 2000-01-01T00:00:00 TAI.
std::int64_t utc_day_start(std::int64_t mjd) {
  return (mjd - kMjdOf20000101) * kNsPerDay + tai_minus_utc_ns(mjd, 0.0);
}

// A UTC day and the UTC reading of nanoseconds into it (>= 86400 s only during a leap second);
// the day is `day_length_ns` long on that reading (86400 s plus any step of TAI - UTC at its
// end; before 1972 UTC seconds were not SI seconds, so these are not SI ns then).
std::int64_t utc_day_length_ns(std::int64_t mjd);
struct UtcDayTime {
  std::int64_t mjd = 0;
  std::int64_t ns_of_day = 0;
  std::int64_t day_length_ns = kNsPerDay;
};

// UTC (day, ns of day) -> TAI ns since 2000-01-01T00:00:00 TAI.
std::int64_t tai_from_utc(std::int64_t mjd, std::int64_t ns_of_day) {
  if (mjd > kLastUtcMjd + 366) {
    throw TimeError("date out of range (MJD " + std::to_string(mjd) + ", after year " +
                    std::to_string(kLastUtcYear) + ")");
  }
  // Pre-1972 TAI - UTC depends on the time of day; the drift rate (< 2 ms/day) makes the
  // evaluation at the UTC fraction exact to the ns.
  const double fraction = static_cast<double>(ns_of_day) / static_cast<double>(kNsPerDay);
  return (mjd - kMjdOf20000101) * kNsPerDay + ns_of_day +
         tai_minus_utc_ns(mjd, std::min(fraction, 0.999999999999));
}

UtcDayTime utc_from_tai(std::int64_t tai_ns_since_j2000) {
  // Refuse before computing: near the ends of int64 the offsets below would overflow (UBSan
  // found it, converting an INT64_MAX epoch from a hostile producer).
  if (tai_ns_since_j2000 > kMaxDaysFromJ2000 * kNsPerDay ||
      tai_ns_since_j2000 < -kMaxDaysFromJ2000 * kNsPerDay) {
    throw TimeError("epoch out of the representable range (years 1710-2290): " +
                    std::to_string(tai_ns_since_j2000) + " ns from J2000");
  }
  const std::int64_t t = tai_ns_since_2000_midnight(tai_ns_since_j2000);
  // First guess ignoring TAI - UTC, then step to the day whose [start, next start) holds t.
  std::int64_t mjd = kMjdOf20000101 + floor_div(t, kNsPerDay);
  for (int guard = 0; guard < 4 && utc_day_start(mjd) > t; ++guard) --mjd;
  for (int guard = 0; guard < 4 && utc_day_start(mjd + 1) <= t; ++guard) ++mjd;
  UtcDayTime out;
  out.mjd = mjd;
  out.day_length_ns = utc_day_length_ns(mjd);
  // Solve t = day*86400 + ns_of_day + dAT(fraction(ns_of_day)); two passes converge to the ns
  // even for the drifting 1960s offsets.
  std::int64_t ns_of_day = t - utc_day_start(mjd);
  for (int pass = 0; pass < 2; ++pass) {
    const double fraction =
        std::min(static_cast<double>(ns_of_day) / static_cast<double>(kNsPerDay), 0.999999999999);
    ns_of_day = t - (mjd - kMjdOf20000101) * kNsPerDay - tai_minus_utc_ns(mjd, fraction);
  }
  out.ns_of_day = ns_of_day;
  return out;
}

// Length of the UTC day `mjd` on the UTC reading: 86400 s, or 86401 s with a leap second (and
// fractional steps in the 1960s). This is ERFA's quasi-JD day length (eraUtctai's dleap).
std::int64_t utc_day_length_ns(std::int64_t mjd) {
  const double before = static_cast<double>(tai_minus_utc_ns(mjd, 0.999999999999));
  const double after = static_cast<double>(tai_minus_utc_ns(mjd + 1, 0.0));
  return kNsPerDay + std::llround(after - before);
}

std::int64_t scale_offset_from_tai_ns(TimeScale scale) {
  // Reading on `scale` (ns since that scale's 2000-01-01T12:00:00) = tai_ns - offset.
  switch (scale) {
    case TimeScale::TT:
      return 0;
    case TimeScale::TAI:
      return kTtMinusTai_ns;
    case TimeScale::GPS:
      return kTtMinusTai_ns + kTaiMinusGps_ns;
    case TimeScale::UTC:
      break;
  }
  return 0;
}

// Checks the clock fields of a calendar time on `scale` and returns ns of day. `second` is the
// seconds field as written (before rounding to the ns): it must be below the minute's length,
// which is 61 s only in the last minute of a UTC day that carries a leap second. Rounding the
// fraction to the ns may then land on the minute's end, which is simply the next instant.
std::int64_t ns_of_day_checked(std::int64_t mjd, int hour, int minute, double second,
                               std::int64_t second_ns, TimeScale scale, std::string_view context) {
  const auto fail = [&](const char* what) {
    throw TimeError(std::string(what) + " in '" + std::string(context) + "'");
  };
  if (hour < 0 || hour > 23) fail("hour out of range");
  if (minute < 0 || minute > 59) fail("minute out of range");
  std::int64_t minute_length_ns = 60 * kNsPerSecond;
  if (scale == TimeScale::UTC && hour == 23 && minute == 59) {
    minute_length_ns += utc_day_length_ns(mjd) - kNsPerDay;
  }
  if (!(second >= 0.0) || second * 1e9 >= static_cast<double>(minute_length_ns)) {
    fail(minute_length_ns > 60 * kNsPerSecond ? "second out of range"
                                              : "second out of range (no leap second here)");
  }
  return (static_cast<std::int64_t>(hour) * 3600 + minute * 60) * kNsPerSecond + second_ns;
}

Epoch epoch_from_day_time(std::int64_t mjd, std::int64_t ns_of_day, TimeScale scale) {
  // A date beyond kMaxDaysFromJ2000 (a year "11" in a label file, found by fuzz_labels) must
  // be refused, not overflow.
  if (mjd - kMjdOf20000101 > kMaxDaysFromJ2000 || kMjdOf20000101 - mjd > kMaxDaysFromJ2000) {
    throw TimeError("date out of the representable range (years 1710-2290): MJD " +
                    std::to_string(mjd));
  }
  if (scale == TimeScale::UTC) {
    const std::int64_t t = tai_from_utc(mjd, ns_of_day);
    return Epoch::from_tai_ns(t + kTtMinusTai_ns - kNsPerDay / 2);
  }
  const std::int64_t reading_ns = (mjd - kMjdOf20000101) * kNsPerDay + ns_of_day - kNsPerDay / 2;
  return Epoch::from_scale_ns(scale, reading_ns);
}

// --- strict ISO-8601 parsing -----------------------------------------------------------------

class IsoReader {
 public:
  explicit IsoReader(std::string_view text) : text_(text) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw TimeError("not a UTC ISO-8601 epoch: '" + std::string(text_) + "' (" + why + ")");
  }
  bool at_end() const { return pos_ == text_.size(); }
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  std::size_t digits_ahead() const {
    std::size_t n = 0;
    while (is_digit(peek(n))) ++n;
    return n;
  }
  int number(std::size_t width, const char* field) {
    if (digits_ahead() < width) fail(std::string("expected ") + field);
    int value = 0;
    for (std::size_t i = 0; i < width; ++i) value = value * 10 + (text_[pos_ + i] - '0');
    pos_ += width;
    return value;
  }
  void expect(char c, const char* what) {
    if (peek() != c) fail(std::string("expected ") + what);
    ++pos_;
  }
  // Fractional digits after '.', rounded half up to the nanosecond.
  std::int64_t fraction_ns() {
    const std::size_t n = digits_ahead();
    if (n == 0) fail("expected digits after '.'");
    std::int64_t ns = 0;
    for (std::size_t i = 0; i < 9; ++i) ns = ns * 10 + (i < n ? text_[pos_ + i] - '0' : 0);
    if (n > 9 && text_[pos_ + 9] >= '5') ++ns;
    pos_ += n;
    return ns;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string_view to_string(TimeScale scale) {
  switch (scale) {
    case TimeScale::UTC:
      return "UTC";
    case TimeScale::TAI:
      return "TAI";
    case TimeScale::TT:
      return "TT";
    case TimeScale::GPS:
      return "GPS";
  }
  return "?";
}

Epoch Epoch::from_scale_ns(TimeScale scale, std::int64_t ns_since_j2000) {
  if (scale != TimeScale::UTC) {
    return from_tai_ns(ns_since_j2000 + scale_offset_from_tai_ns(scale));
  }
  // UTC reading: days of 86400 s since 2000-01-01T12:00:00 UTC plus ns into the day. A reading
  // is ambiguous only inside a leap second; the day arithmetic gives the instant after it.
  const std::int64_t since_midnight = ns_since_j2000 + kNsPerDay / 2;
  const std::int64_t mjd = kMjdOf20000101 + floor_div(since_midnight, kNsPerDay);
  const std::int64_t ns_of_day = since_midnight - (mjd - kMjdOf20000101) * kNsPerDay;
  return epoch_from_day_time(mjd, ns_of_day, TimeScale::UTC);
}

std::int64_t Epoch::scale_ns(TimeScale scale) const {
  if (scale != TimeScale::UTC) return tai_ns_ - scale_offset_from_tai_ns(scale);
  const UtcDayTime utc = utc_from_tai(tai_ns_);
  return (utc.mjd - kMjdOf20000101) * kNsPerDay + utc.ns_of_day - kNsPerDay / 2;
}

Epoch Epoch::from_calendar(int year, int month, int day, int hour, int minute, double second,
                           TimeScale scale) {
  char context[96];
  std::snprintf(context, sizeof context, "%04d-%02d-%02d %02d:%02d:%.9f %s", year, month, day, hour,
                minute, second, std::string(to_string(scale)).c_str());
  if (!std::isfinite(second))
    throw TimeError(std::string("non-finite second in '") + context + "'");
  const std::int64_t mjd = mjd_of({year, month, day}, context);
  const std::int64_t second_ns = std::llround(second * 1e9);
  const std::int64_t ns_of_day =
      ns_of_day_checked(mjd, hour, minute, second, second_ns, scale, context);
  return epoch_from_day_time(mjd, ns_of_day, scale);
}

Epoch Epoch::from_utc_iso(std::string_view text) {
  IsoReader in(text);
  if (in.digits_ahead() != 4) in.fail("expected a four-digit year");
  const int year = in.number(4, "year");
  if (year < kFirstUtcYear) in.fail("UTC is not defined before 1960");
  if (year > kLastUtcYear) in.fail("years after 2200 are outside the epoch range");
  in.expect('-', "'-' after the year");
  CivilDate date{year, 1, 1};
  std::int64_t mjd = 0;
  if (in.digits_ahead() == 3) {
    // Day-of-year form YYYY-DDD.
    const int day_of_year = in.number(3, "day of year");
    const std::int64_t jan1 = mjd_of({year, 1, 1}, text);
    const std::int64_t next_jan1 = mjd_of({year + 1, 1, 1}, text);
    if (day_of_year < 1 || day_of_year > next_jan1 - jan1) in.fail("day of year out of range");
    mjd = jan1 + day_of_year - 1;
  } else {
    if (in.digits_ahead() != 2) in.fail("expected a two-digit month or a three-digit day of year");
    date.month = in.number(2, "month");
    in.expect('-', "'-' after the month");
    if (in.digits_ahead() != 2) in.fail("expected a two-digit day");
    date.day = in.number(2, "day");
    if (date.month < 1 || date.month > 12) in.fail("month out of range");
    double djm0 = 0.0;
    double djm = 0.0;
    if (eraCal2jd(date.year, date.month, date.day, &djm0, &djm) != 0) in.fail("no such date");
    mjd = static_cast<std::int64_t>(djm);
  }
  if (in.peek() != 'T' && in.peek() != ' ') in.fail("expected 'T' or ' ' between date and time");
  in.expect(in.peek(), "separator");
  if (in.digits_ahead() != 2) in.fail("expected a two-digit hour");
  const int hour = in.number(2, "hour");
  in.expect(':', "':' after the hour");
  if (in.digits_ahead() != 2) in.fail("expected two-digit minutes");
  const int minute = in.number(2, "minute");
  in.expect(':', "':' after the minutes");
  if (in.digits_ahead() != 2) in.fail("expected two-digit seconds");
  const int whole_second = in.number(2, "second");
  std::int64_t fraction_ns = 0;
  if (in.peek() == '.') {
    in.expect('.', "'.'");
    fraction_ns = in.fraction_ns();
  }
  if (in.peek() == 'Z') in.expect('Z', "'Z'");
  if (!in.at_end()) in.fail("unexpected text after the time");
  const std::int64_t second_ns = whole_second * kNsPerSecond + fraction_ns;
  // whole_second is at most 99 here; the check names the leap-second rule.
  const std::int64_t ns_of_day =
      ns_of_day_checked(mjd, hour, minute, whole_second, second_ns, TimeScale::UTC, text);
  return epoch_from_day_time(mjd, ns_of_day, TimeScale::UTC);
}

Epoch Epoch::from_julian_date(JulianDate jd, TimeScale scale) {
  if (!std::isfinite(jd.jd1) || !std::isfinite(jd.jd2)) throw TimeError("non-finite Julian date");
  if (scale == TimeScale::UTC) {
    // ERFA quasi-JD: calendar day plus a fraction of that day's actual length.
    int year = 0;
    int month = 0;
    int day = 0;
    double fraction = 0.0;
    if (eraJd2cal(jd.jd1, jd.jd2, &year, &month, &day, &fraction) != 0) {
      throw TimeError("Julian date out of range: " + std::to_string(jd.value()));
    }
    const std::int64_t mjd = mjd_of({year, month, day}, "Julian date");
    const std::int64_t length_ns = utc_day_length_ns(mjd);
    return epoch_from_day_time(mjd, std::llround(fraction * static_cast<double>(length_ns)),
                               TimeScale::UTC);
  }
  // Days from the scale's J2000 noon, split into whole days and fraction for precision.
  const double a = jd.jd1 - kJdOfJ2000;
  const double a_whole = std::floor(a);
  const double b_whole = std::floor(jd.jd2);
  const double fraction = (a - a_whole) + (jd.jd2 - b_whole);
  const double whole_days = a_whole + b_whole;
  if (std::abs(whole_days) > 100000.0) throw TimeError("Julian date out of range");
  const std::int64_t reading_ns = static_cast<std::int64_t>(whole_days) * kNsPerDay +
                                  std::llround(fraction * static_cast<double>(kNsPerDay));
  return from_scale_ns(scale, reading_ns);
}

JulianDate Epoch::julian_date(TimeScale scale) const {
  if (scale == TimeScale::UTC) {
    const UtcDayTime utc = utc_from_tai(tai_ns_);
    return {kMjdZeroJd + static_cast<double>(utc.mjd),
            static_cast<double>(utc.ns_of_day) / static_cast<double>(utc.day_length_ns)};
  }
  const std::int64_t reading_ns = scale_ns(scale);
  const std::int64_t days = floor_div(reading_ns, kNsPerDay);
  const std::int64_t rest_ns = reading_ns - days * kNsPerDay;
  return {kJdOfJ2000 + static_cast<double>(days),
          static_cast<double>(rest_ns) / static_cast<double>(kNsPerDay)};
}

std::string Epoch::to_utc_iso(int decimals) const {
  if (decimals < 0 || decimals > 9) {
    throw TimeError("to_utc_iso: decimals must be 0..9, got " + std::to_string(decimals));
  }
  std::int64_t unit_ns = 1;
  for (int i = decimals; i < 9; ++i) unit_ns *= 10;
  // Round the UTC reading to the printed unit; a carry past the day's end (86400 s, or 86401 s
  // with a leap second) moves to the next day.
  UtcDayTime utc = utc_from_tai(tai_ns_);
  utc.ns_of_day = floor_div(utc.ns_of_day + unit_ns / 2, unit_ns) * unit_ns;
  if (utc.ns_of_day >= utc.day_length_ns) {
    utc.ns_of_day -= utc.day_length_ns;
    ++utc.mjd;
  }
  const CivilDate date = civil_of_mjd(utc.mjd);
  std::int64_t ns = utc.ns_of_day;
  int hour = static_cast<int>(ns / (3600 * kNsPerSecond));
  ns -= hour * 3600 * kNsPerSecond;
  int minute = static_cast<int>(ns / (60 * kNsPerSecond));
  ns -= minute * 60 * kNsPerSecond;
  if (hour > 23) {  // inside a leap second: 23:59:60.x
    hour = 23;
    minute = 59;
    ns = utc.ns_of_day - (23 * 3600 + 59 * 60) * kNsPerSecond;
  }
  const int second = static_cast<int>(ns / kNsPerSecond);
  const std::int64_t fraction_units = (ns % kNsPerSecond) / unit_ns;
  char buffer[64];
  int written = std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02d", date.year,
                              date.month, date.day, hour, minute, second);
  if (decimals > 0) {
    written += std::snprintf(buffer + written, sizeof buffer - static_cast<std::size_t>(written),
                             ".%0*lld", decimals, static_cast<long long>(fraction_units));
  }
  std::snprintf(buffer + written, sizeof buffer - static_cast<std::size_t>(written), "Z");
  return buffer;
}

Epoch Epoch::plus_seconds(double seconds) const {
  const double shift_ns = seconds * 1e9;
  if (!std::isfinite(shift_ns) ||
      std::abs(shift_ns) > static_cast<double>(std::numeric_limits<std::int64_t>::max() / 2)) {
    throw TimeError("plus_seconds: shift out of range: " + std::to_string(seconds) + " s");
  }
  return from_tai_ns(tai_ns_ + std::llround(shift_ns));
}

double tai_minus_utc_s(Epoch epoch) {
  const UtcDayTime utc = utc_from_tai(epoch.tai_ns());
  const double fraction =
      std::min(static_cast<double>(utc.ns_of_day) / static_cast<double>(kNsPerDay), 0.999999999999);
  return static_cast<double>(tai_minus_utc_ns(utc.mjd, fraction)) * 1e-9;
}

}  // namespace argus::astro
