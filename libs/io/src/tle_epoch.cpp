// Tle::epoch(), apart from tle.cpp so that parsing alone does not pull in the time library.
#include <cmath>

#include "argus/io/tle.hpp"

namespace argus::io {

astro::Epoch Tle::epoch() const {
  // Day of year -> calendar date (day 1.0 = January 1, 00:00 UTC).
  const bool leap = (epoch_year % 4 == 0 && epoch_year % 100 != 0) || epoch_year % 400 == 0;
  static constexpr int kDaysInMonth[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const double whole_days = std::floor(epoch_day_of_year);
  int day = static_cast<int>(whole_days);
  int month = 1;
  for (int m = 0; m < 12; ++m) {
    const int length = kDaysInMonth[m] + (m == 1 && leap ? 1 : 0);
    if (day <= length) break;
    day -= length;
    ++month;
  }
  const double seconds_of_day = (epoch_day_of_year - whole_days) * 86400.0;
  const int hour = static_cast<int>(seconds_of_day / 3600.0);
  const int minute = static_cast<int>((seconds_of_day - hour * 3600.0) / 60.0);
  const double second = seconds_of_day - hour * 3600.0 - minute * 60.0;
  return astro::Epoch::from_calendar(epoch_year, month, day, hour, minute, second,
                                     astro::TimeScale::UTC);
}

}  // namespace argus::io
