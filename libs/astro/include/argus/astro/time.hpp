#pragma once
// Epochs and time scales.
//
// Argus counts time internally as TAI nanoseconds since J2000.0. J2000.0 is defined on TT
// (2000-01-01T12:00:00 TT); since TT - TAI = 32.184 s exactly, the same count is also
// "TT nanoseconds since J2000.0", and J2000.0 is 2000-01-01T11:59:27.816 TAI. UTC appears only
// at text edges (ISO-8601 strings) and is converted with ERFA's leap-second table. An Epoch has
// no scale of its own: it is an instant, and every conversion names the scale it reads or writes,
// so scales never mix silently.
#include <compare>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace argus::astro {

enum class TimeScale : std::uint8_t { UTC, TAI, TT, GPS };

std::string_view to_string(TimeScale scale);

// Thrown for text that is not a valid epoch, or a date outside ERFA's leap-second table range.
class TimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A two-part Julian date (jd1 + jd2), as ERFA takes it, for full double precision.
struct JulianDate {
  double jd1 = 0.0;
  double jd2 = 0.0;
  double value() const { return jd1 + jd2; }
};

class Epoch {
 public:
  constexpr Epoch() = default;

  static constexpr Epoch from_tai_ns(std::int64_t tai_ns_since_j2000) {
    Epoch e;
    e.tai_ns_ = tai_ns_since_j2000;
    return e;
  }
  // `ns_since_j2000` counted on `scale` from that scale's reading of 2000-01-01T12:00:00.
  // For UTC this is the ERFA conversion (leap seconds); TAI/TT/GPS are constant offsets.
  static Epoch from_scale_ns(TimeScale scale, std::int64_t ns_since_j2000);
  // Calendar date and time of day read on `scale` (default UTC).
  static Epoch from_calendar(int year, int month, int day, int hour, int minute, double second,
                             TimeScale scale = TimeScale::UTC);
  // ISO-8601 "YYYY-MM-DDTHH:MM:SS[.ffffff...]Z" (UTC; the trailing Z is optional, a space may
  // replace T, a day-of-year form "YYYY-DDDTHH:MM:SS" is accepted too). Throws TimeError.
  static Epoch from_utc_iso(std::string_view text);
  // A Julian date on `scale`.
  static Epoch from_julian_date(JulianDate jd, TimeScale scale);

  constexpr std::int64_t tai_ns() const { return tai_ns_; }
  // Reading of this instant on `scale`, as ns since that scale's 2000-01-01T12:00:00.
  std::int64_t scale_ns(TimeScale scale) const;
  JulianDate julian_date(TimeScale scale) const;
  // TT seconds since J2000.0: the argument of precession-nutation and of analytic ephemerides.
  constexpr double tt_seconds_since_j2000() const { return static_cast<double>(tai_ns_) * 1e-9; }
  // "2026-03-01T12:00:00.123456Z"; `decimals` digits of the second (0..9). A leap second prints
  // as :60.
  std::string to_utc_iso(int decimals = 6) const;

  // Elapsed SI seconds, and shifts by SI seconds (rounded to the nanosecond).
  constexpr double seconds_since(Epoch earlier) const {
    return static_cast<double>(tai_ns_ - earlier.tai_ns_) * 1e-9;
  }
  Epoch plus_seconds(double seconds) const;

  // NOLINTNEXTLINE(modernize-use-nullptr): clang-tidy 14 misreads a defaulted <=>.
  constexpr auto operator<=>(const Epoch&) const = default;

 private:
  std::int64_t tai_ns_ = 0;
};

// TAI - UTC in seconds at this instant (ERFA's table).
double tai_minus_utc_s(Epoch epoch);

}  // namespace argus::astro
