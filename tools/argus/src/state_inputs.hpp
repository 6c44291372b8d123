#pragma once
// Reading OD inputs for `argus detect` and `argus replay`: any archive libs/io recognises from
// the content (state JSON Lines, TLE, CCSDS OPM/OMM/OEM in KVN or XML), merged in epoch order
// and streamed (io::ArchiveMerger: one record per file in memory, so a 1 GB history replays in
// bounded memory). Each file must itself be in epoch order, as an OD log or a TLE history is;
// a record out of order is passed on where it comes (the pipeline checks it against the track's
// history).
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "argus/astro/time.hpp"
#include "argus/io/archive.hpp"
#include "argus/io/records.hpp"
#include "argus/io/tle.hpp"

namespace argus::cli {

struct InputState {
  io::StateRecord record;      // for a TLE: object_id (catalog number) and epoch only
  std::string origin;          // "file:line"
  std::optional<io::Tle> tle;  // set when the input was a TLE or an SGP4 OMM
};

struct InputRejection {
  std::string origin;  // "file:line"
  std::string reason;
  std::string message;
};

// Which records of the inputs are used.
struct InputSelection {
  // Records before this epoch are skipped: resumes an interrupted replay (`--from UTC`).
  std::optional<astro::Epoch> from;
  // Per object, the first record and then the first one at least this long after the last one
  // taken: OD-like sampling of a dense ephemeris (`--sample-every 8h`). 0: every record.
  double sample_every_s = 0.0;
  // False for inputs that must be states; a TLE is then rejected ("tle-not-a-state").
  bool accept_tle = true;
};

// The selection of `--from UTC` and `--sample-every DURATION` (either may be empty: not given).
// Throws std::invalid_argument naming the option.
InputSelection parse_input_selection(const std::string& from_utc, const std::string& sample_every);

// Seconds from "90", "90s", "30m", "8h" or "2d". Throws std::invalid_argument with the text.
double parse_duration_s(const std::string& text);

// The records of every file in epoch order (ties: the file given first, then file order), with
// the selection applied. Bad records and files of no known format go to `on_rejected` and are
// skipped; reading goes on.
class InputStream {
 public:
  // Throws std::runtime_error when a file cannot be opened.
  InputStream(const std::vector<std::string>& paths, InputSelection selection,
              std::function<void(const InputRejection&)> on_rejected);
  // The next selected record; nullopt at the end of every input.
  std::optional<InputState> next();

  // How far reading has come, as the fraction of the inputs' bytes consumed (for progress and
  // ETA); 1 at the end.
  double fraction_read() const;
  std::uint64_t records_read() const { return records_read_; }  // before the selection
  std::uint64_t skipped_before_from() const { return skipped_before_from_; }
  std::uint64_t skipped_by_sampling() const { return skipped_by_sampling_; }

 private:
  InputSelection selection_;
  std::function<void(const InputRejection&)> on_rejected_;
  std::vector<const io::ArchiveReader*> readers_;  // owned by merger_, for progress
  std::uint64_t total_bytes_ = 0;
  std::unique_ptr<io::ArchiveMerger> merger_;
  std::map<std::string, astro::Epoch, std::less<>> last_taken_;  // per object (sampling)
  std::uint64_t records_read_ = 0;
  std::uint64_t skipped_before_from_ = 0;
  std::uint64_t skipped_by_sampling_ = 0;
  bool finished_ = false;
};

}  // namespace argus::cli
