#pragma once
// Reading OD inputs for `argus detect` and `argus replay`: state JSON Lines files, merged in
// epoch order. (Issue 7 widens this to TLE and CCSDS archives, streamed.)
#include <functional>
#include <string>
#include <vector>

#include "argus/io/records.hpp"

namespace argus::cli {

struct InputState {
  io::StateRecord record;
  std::string origin;  // "file:line"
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

}  // namespace argus::cli
