#include "state_inputs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace argus::cli {

double parse_duration_s(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::logic_error&) {
    throw std::invalid_argument(
        fmt::format("'{}' is not a duration (e.g. 90s, 30m, 8h, 2d)", text));
  }
  const std::string unit = text.substr(used);
  double scale = 0.0;
  if (unit.empty() || unit == "s") {
    scale = 1.0;
  } else if (unit == "m" || unit == "min") {
    scale = 60.0;
  } else if (unit == "h") {
    scale = 3600.0;
  } else if (unit == "d") {
    scale = 86400.0;
  }
  if (scale == 0.0 || !std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(
        fmt::format("'{}' is not a duration (a number >= 0 with s, m, h or d)", text));
  }
  return value * scale;
}

InputSelection parse_input_selection(const std::string& from_utc, const std::string& sample_every) {
  InputSelection selection;
  if (!from_utc.empty()) {
    try {
      selection.from = astro::Epoch::from_utc_iso(from_utc);
    } catch (const astro::TimeError& e) {
      throw std::invalid_argument(fmt::format("--from: {}", e.what()));
    }
  }
  if (!sample_every.empty()) {
    try {
      selection.sample_every_s = parse_duration_s(sample_every);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("--sample-every: {}", e.what()));
    }
  }
  return selection;
}

InputStream::InputStream(const std::vector<std::string>& paths, InputSelection selection,
                         std::function<void(const InputRejection&)> on_rejected)
    : selection_(selection), on_rejected_(std::move(on_rejected)) {
  std::vector<std::unique_ptr<io::ArchiveReader>> readers;
  for (const auto& path : paths) {
    try {
      readers.push_back(io::open_archive(path));
    } catch (const io::ParseError& e) {
      on_rejected_({path, e.reason(), e.what()});
      continue;
    }
    readers_.push_back(readers.back().get());
    std::error_code error;
    const auto size = std::filesystem::file_size(path, error);
    total_bytes_ += error ? 0 : size;
  }
  merger_ = std::make_unique<io::ArchiveMerger>(std::move(readers));
}

double InputStream::fraction_read() const {
  if (finished_ || total_bytes_ == 0) return finished_ ? 1.0 : 0.0;
  std::uint64_t consumed = 0;
  for (const auto* reader : readers_) consumed += reader->bytes_consumed();
  return std::min(1.0, static_cast<double>(consumed) / static_cast<double>(total_bytes_));
}

std::optional<InputState> InputStream::next() {
  while (auto item = merger_->next()) {
    ++records_read_;
    if (const auto* error = item->error()) {
      on_rejected_({item->origin, error->reason(), error->what()});
      continue;
    }
    InputState input;
    input.origin = std::move(item->origin);
    if (auto* record = std::get_if<io::StateRecord>(&item->value)) {
      input.record = std::move(*record);
    } else {
      auto& tle = std::get<io::Tle>(item->value);
      if (!selection_.accept_tle) {
        on_rejected_({input.origin, "tle-not-a-state",
                      "a TLE (or SGP4 OMM) is mean elements, not an OD state; this input must "
                      "be states (JSON Lines, OPM, OEM)"});
        continue;
      }
      input.record.object_id = std::to_string(tle.catalog_number);
      input.record.state.epoch = item->epoch;
      input.record.source = "tle";
      input.tle = std::move(tle);
    }
    const astro::Epoch epoch = input.record.state.epoch;
    if (selection_.from && epoch < *selection_.from) {
      ++skipped_before_from_;
      continue;
    }
    if (selection_.sample_every_s > 0.0) {
      const auto last = last_taken_.find(input.record.object_id);
      if (last != last_taken_.end()) {
        if (epoch.seconds_since(last->second) < selection_.sample_every_s) {
          ++skipped_by_sampling_;
          continue;
        }
        last->second = epoch;
      } else {
        last_taken_.emplace(input.record.object_id, epoch);
      }
    }
    return input;
  }
  finished_ = true;
  return std::nullopt;
}

}  // namespace argus::cli
