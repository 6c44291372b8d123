#include "argus/maneuver/detection_score.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace argus::maneuver {
namespace {

constexpr double kSecondsPerDay = 86400.0;
constexpr double kDaysPerYear = 365.25;
constexpr double kChinaStandardTimeOffsetS = 8.0 * 3600.0;  // CST = UTC+8

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& what) {
  throw LabelFileError(fmt::format("{}:{}: {}", name, line, what));
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

bool is_leap_year(int year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

// Day of year (1-based) -> calendar month and day.
std::pair<int, int> month_day_of(int year, int day_of_year) {
  static constexpr std::array<int, 12> kDays = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  int day = day_of_year;
  for (int month = 1; month <= 12; ++month) {
    const int length =
        kDays[static_cast<std::size_t>(month - 1)] + ((month == 2 && is_leap_year(year)) ? 1 : 0);
    if (day <= length) {
      return {month, day};
    }
    day -= length;
  }
  return {0, 0};
}

astro::Epoch epoch_from_day_of_year(int year, int day_of_year, int hour, int minute, double second,
                                    astro::TimeScale scale, const std::string& name,
                                    std::size_t line, int day_shift = 0) {
  // A zero-based count's last day (365, or 366 in a leap year) is the next year's January 1.
  if (day_shift > 0 && day_of_year + day_shift == (is_leap_year(year) ? 367 : 366)) {
    return epoch_from_day_of_year(year + 1, 1, hour, minute, second, scale, name, line);
  }
  day_of_year += day_shift;
  const auto [month, day] = month_day_of(year, day_of_year);
  if (day_of_year < 1 || month == 0) {
    fail(name, line, fmt::format("day of year {} out of range for {}", day_of_year, year));
  }
  try {
    return astro::Epoch::from_calendar(year, month, day, hour, minute, second, scale);
  } catch (const std::exception& e) {
    fail(name, line, e.what());
  }
}

// "YYYY-MM-DD?HH:MM:SS" (? a space or 'T') on `scale`.
astro::Epoch parse_calendar(const std::string& text, astro::TimeScale scale,
                            const std::string& name, std::size_t line) {
  int year = 0;
  int month = 0;
  int day = 0;
  int hour = 0;
  int minute = 0;
  double second = 0.0;
  char separator = 0;
  char dash1 = 0;
  char dash2 = 0;
  char colon1 = 0;
  char colon2 = 0;
  std::istringstream in(text);
  in >> year >> dash1 >> month >> dash2 >> day;
  separator = static_cast<char>(in.get());
  in >> hour >> colon1 >> minute >> colon2 >> second;
  if (in.fail() || dash1 != '-' || dash2 != '-' || colon1 != ':' || colon2 != ':' ||
      (separator != ' ' && separator != 'T')) {
    fail(name, line, fmt::format("'{}' is not YYYY-MM-DD HH:MM:SS", text));
  }
  try {
    return astro::Epoch::from_calendar(year, month, day, hour, minute, second, scale);
  } catch (const std::exception& e) {
    fail(name, line, e.what());
  }
}

// Gap index of instant t among sorted distinct epochs: g such that epochs[g] <= t < epochs[g+1]
// (-1 before the first set).
std::ptrdiff_t gap_containing(const std::vector<astro::Epoch>& epochs, astro::Epoch t) {
  return (std::upper_bound(epochs.begin(), epochs.end(), t) - epochs.begin()) - 1;
}

// Gap index that ends at t: g such that epochs[g] < t <= epochs[g+1].
std::ptrdiff_t gap_ending_at(const std::vector<astro::Epoch>& epochs, astro::Epoch t) {
  return (std::lower_bound(epochs.begin(), epochs.end(), t) - epochs.begin()) - 1;
}

}  // namespace

double IdsManeuverRecord::dv_total_mps() const {
  double total = 0.0;
  for (const auto& burn : burns) {
    total += burn.dv_mps.norm();
  }
  return total;
}

std::vector<LabelledManeuver> read_maneuver_timestamps_yaml(std::istream& in, LabelTimeScale scale,
                                                            const std::string& name) {
  std::vector<LabelledManeuver> labels;
  std::string line;
  std::size_t line_number = 0;
  bool in_list = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string text = trim(line);
    if (text.empty() || text.front() == '#') {
      continue;
    }
    if (text.front() != '-') {
      // A mapping key: the list is the value of manoeuvre_timestamps.
      in_list = text.rfind("manoeuvre_timestamps:", 0) == 0;
      continue;
    }
    if (!in_list) {
      continue;
    }
    std::string value = trim(text.substr(1));
    if (value.size() >= 2 && (value.front() == '\'' || value.front() == '"')) {
      value = value.substr(1, value.size() - 2);
    }
    LabelledManeuver label;
    label.origin = fmt::format("{}:{}", name, line_number);
    switch (scale) {
      case LabelTimeScale::Utc:
        label.start = parse_calendar(value, astro::TimeScale::UTC, name, line_number);
        break;
      case LabelTimeScale::TaiAsPrinted:
        label.start = parse_calendar(value, astro::TimeScale::TAI, name, line_number);
        break;
      case LabelTimeScale::ChinaStandardTimeAsUtc:
        label.start = parse_calendar(value, astro::TimeScale::UTC, name, line_number)
                          .plus_seconds(-kChinaStandardTimeOffsetS);
        break;
    }
    labels.push_back(std::move(label));
  }
  return labels;
}

std::vector<IdsManeuverRecord> read_ids_maneuver_file(std::istream& in, const std::string& name,
                                                      IdsDayCount day_count) {
  const int day_shift = day_count == IdsDayCount::ZeroBased ? 1 : 0;
  std::vector<IdsManeuverRecord> records;
  std::string line;
  std::size_t line_number = 0;
  constexpr std::size_t kHeaderFields = 11;
  constexpr std::size_t kFieldsPerBurn = 15;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) {
      continue;
    }
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string token; fields >> token;) {
      tokens.push_back(token);
    }
    if (tokens.size() < kHeaderFields) {
      fail(name, line_number,
           fmt::format("{} fields, a record has at least {}", tokens.size(), kHeaderFields));
    }
    auto integer = [&](std::size_t i) {
      try {
        std::size_t used = 0;
        const int value = std::stoi(tokens[i], &used);
        if (used != tokens[i].size()) {
          throw std::invalid_argument("trailing characters");
        }
        return value;
      } catch (const std::exception&) {
        fail(name, line_number, fmt::format("field {} '{}' is not an integer", i + 1, tokens[i]));
      }
    };
    auto real = [&](std::size_t i) {
      try {
        std::size_t used = 0;
        const double value = std::stod(tokens[i], &used);
        if (used != tokens[i].size()) {
          throw std::invalid_argument("trailing characters");
        }
        return value;
      } catch (const std::exception&) {
        fail(name, line_number, fmt::format("field {} '{}' is not a number", i + 1, tokens[i]));
      }
    };
    IdsManeuverRecord record;
    record.line_number = line_number;
    record.satellite = tokens[0];
    record.start = epoch_from_day_of_year(integer(1), integer(2), integer(3), integer(4), 0.0,
                                          astro::TimeScale::TAI, name, line_number, day_shift);
    record.end = epoch_from_day_of_year(integer(5), integer(6), integer(7), integer(8), 0.0,
                                        astro::TimeScale::TAI, name, line_number, day_shift);
    record.type_code = integer(9);
    const int burn_count = integer(10);
    // A record without burns (Jason-2, 2019 day 276-277) says a maneuver happened, dv unknown.
    if (burn_count < 0 ||
        tokens.size() != kHeaderFields + static_cast<std::size_t>(burn_count) * kFieldsPerBurn) {
      fail(name, line_number,
           fmt::format(
               "{} burns need {} fields, the record has {}", burn_count,
               kHeaderFields + static_cast<std::size_t>(std::max(burn_count, 0)) * kFieldsPerBurn,
               tokens.size()));
    }
    for (int b = 0; b < burn_count; ++b) {
      const std::size_t at = kHeaderFields + static_cast<std::size_t>(b) * kFieldsPerBurn;
      IdsBurn burn;
      burn.median =
          epoch_from_day_of_year(integer(at), integer(at + 1), integer(at + 2), integer(at + 3),
                                 real(at + 4), astro::TimeScale::TAI, name, line_number, day_shift);
      burn.duration_s = real(at + 5);
      burn.dv_mps = {real(at + 6), real(at + 7), real(at + 8)};
      burn.acceleration_umps2 = {real(at + 9), real(at + 10), real(at + 11)};
      // stod reads "-1e2", "inf" and "nan" too: a burn cannot last a negative or unbounded time,
      // and a dv that is not a number would poison every score it enters.
      if (!std::isfinite(burn.duration_s) || burn.duration_s < 0.0) {
        fail(name, line_number,
             fmt::format("burn {}: duration '{}' is not a finite number of seconds >= 0", b + 1,
                         tokens[at + 5]));
      }
      if (!burn.dv_mps.allFinite() || !burn.acceleration_umps2.allFinite()) {
        fail(name, line_number, fmt::format("burn {}: a dv or acceleration is not finite", b + 1));
      }
      record.burns.push_back(burn);
    }
    records.push_back(std::move(record));
  }
  return records;
}

std::vector<LabelledManeuver> to_labels(const std::vector<IdsManeuverRecord>& records,
                                        const std::string& name) {
  std::vector<LabelledManeuver> labels;
  labels.reserve(records.size());
  for (const auto& record : records) {
    labels.push_back(LabelledManeuver{
        record.start,
        record.burns.empty() ? std::nullopt : std::optional<double>(record.dv_total_mps()),
        fmt::format("{}:{}", name, record.line_number)});
  }
  return labels;
}

std::vector<LabelledManeuver> read_fengyun_maneuver_file(std::istream& in,
                                                         const std::string& name) {
  std::vector<LabelledManeuver> labels;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) {
      continue;
    }
    // TYPE DESIGNATOR "YYYY-MM-DDTHH:MM:SS CST" "..."
    const auto open = line.find('"');
    const auto close = open == std::string::npos ? open : line.find('"', open + 1);
    if (close == std::string::npos) {
      fail(name, line_number, "no quoted window start");
    }
    std::string start = line.substr(open + 1, close - open - 1);
    const auto zone = start.find(" CST");
    if (zone == std::string::npos) {
      fail(name, line_number, fmt::format("window start '{}' is not in CST", start));
    }
    start.resize(zone);
    labels.push_back(
        LabelledManeuver{parse_calendar(start, astro::TimeScale::UTC, name, line_number)
                             .plus_seconds(-kChinaStandardTimeOffsetS),
                         std::nullopt, fmt::format("{}:{}", name, line_number)});
  }
  return labels;
}

DetectionScore score_detections(std::vector<astro::Epoch> element_set_epochs,
                                const std::vector<LabelledManeuver>& labels,
                                const std::vector<ScoredDetection>& detections,
                                const ScoreSettings& settings) {
  std::sort(element_set_epochs.begin(), element_set_epochs.end());
  element_set_epochs.erase(std::unique(element_set_epochs.begin(), element_set_epochs.end()),
                           element_set_epochs.end());
  if (element_set_epochs.size() < 2) {
    throw std::invalid_argument("scoring needs at least two distinct element-set epochs");
  }
  const auto& epochs = element_set_epochs;
  DetectionScore score;
  score.label_matched.assign(labels.size(), false);
  score.detection_is_false_alarm.assign(detections.size(), false);
  score.labels_of_detection.assign(detections.size(), {});
  score.period_start = epochs.front();
  score.period_end = epochs.back();
  if (!labels.empty()) {
    const auto [first, last] = std::minmax_element(
        labels.begin(), labels.end(),
        [](const LabelledManeuver& a, const LabelledManeuver& b) { return a.start < b.start; });
    score.period_start = std::max(score.period_start, first->start);
    score.period_end = std::min(score.period_end, last->start);
  }
  if (score.period_end < score.period_start) {
    score.period_end = score.period_start;  // lists and sets do not overlap: nothing scored
  }
  score.satellite_years =
      score.period_end.seconds_since(score.period_start) / (kSecondsPerDay * kDaysPerYear);
  score.element_sets =
      static_cast<std::size_t>(std::upper_bound(epochs.begin(), epochs.end(), score.period_end) -
                               std::lower_bound(epochs.begin(), epochs.end(), score.period_start));

  auto in_period = [&](astro::Epoch t) { return t >= score.period_start && t <= score.period_end; };
  std::vector<std::ptrdiff_t> label_gap(labels.size());
  for (std::size_t l = 0; l < labels.size(); ++l) {
    label_gap[l] = gap_containing(epochs, labels[l].start);
  }
  std::vector<bool> detection_matched(detections.size(), false);
  for (std::size_t d = 0; d < detections.size(); ++d) {
    const ScoredDetection& detection = detections[d];
    // The gaps the detection's pair spans: from the one starting at `before` to the one ending
    // at `after` (one gap for consecutive sets; more when an outlier set was skipped).
    const std::ptrdiff_t first_gap = gap_containing(epochs, detection.before);
    const std::ptrdiff_t last_gap = std::max(first_gap, gap_ending_at(epochs, detection.after));
    for (std::size_t l = 0; l < labels.size(); ++l) {
      if (first_gap <= label_gap[l] + settings.gap_margin &&
          last_gap >= label_gap[l] - settings.gap_margin) {
        detection_matched[d] = true;
        score.label_matched[l] = true;
        score.labels_of_detection[d].push_back(l);
      }
    }
    // A detection is scored when its pair reaches into the period.
    if (detection.after >= score.period_start && detection.before <= score.period_end) {
      score.detections += 1;
      if (detection_matched[d]) {
        score.detections_matched += 1;
      } else {
        score.detection_is_false_alarm[d] = true;
        score.false_alarms += 1;
      }
    }
  }
  for (std::size_t l = 0; l < labels.size(); ++l) {
    if (!in_period(labels[l].start)) {
      score.label_matched[l] = false;
      continue;
    }
    score.labels_in_period += 1;
    const bool counted = !labels[l].dv_mps || *labels[l].dv_mps >= settings.min_dv_mps;
    if (counted) {
      score.labels_counted += 1;
      if (score.label_matched[l]) {
        score.labels_matched += 1;
      }
    }
  }
  score.recall = score.labels_counted == 0 ? 0.0
                                           : static_cast<double>(score.labels_matched) /
                                                 static_cast<double>(score.labels_counted);
  score.false_alarms_per_year =
      score.satellite_years > 0.0 ? static_cast<double>(score.false_alarms) / score.satellite_years
                                  : 0.0;
  return score;
}

}  // namespace argus::maneuver
