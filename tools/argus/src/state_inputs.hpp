#pragma once
// Reading OD inputs for `argus detect` and `argus replay`: state JSON Lines files, merged in
// epoch order; TLE files for `argus detect`. (Issue 7 widens this to CCSDS archives, streamed.)
#include <functional>
#include <string>
#include <vector>

#include "argus/io/records.hpp"
#include "argus/io/tle.hpp"

namespace argus::cli {

struct InputState {
  io::StateRecord record;      // for a TLE: object_id (catalog number) and epoch only
  std::string origin;          // "file:line"
  std::optional<io::Tle> tle;  // set when the input was a TLE (read_od_inputs)
};

struct InputRejection {
  std::string origin;  // "file:line"
  std::string reason;
  std::string message;
};

// Every state of every file, ordered by epoch (stable: equal epochs keep file order). Bad lines
// are passed to `on_rejected` and skipped. Throws std::runtime_error when a file cannot be opened.
std::vector<InputState> read_state_files(
    const std::vector<std::string>& paths,
    const std::function<void(const InputRejection&)>& on_rejected);

// What `argus detect` reads: state JSON Lines files and TLE files (two- or three-line sets,
// history files), recognised from their content (the first line that is neither blank nor a
// '#' comment: '{' starts JSON Lines, anything else is read as TLE), merged in epoch order.
// Throws std::runtime_error when a file cannot be opened.
std::vector<InputState> read_od_inputs(
    const std::vector<std::string>& paths,
    const std::function<void(const InputRejection&)>& on_rejected);

}  // namespace argus::cli
