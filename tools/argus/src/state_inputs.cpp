#include "state_inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "argus/io/archive.hpp"

namespace argus::cli {
namespace {

// Stable: equal epochs keep file order.
void sort_by_epoch(std::vector<InputState>& states) {
  std::stable_sort(states.begin(), states.end(), [](const InputState& a, const InputState& b) {
    return a.record.state.epoch < b.record.state.epoch;
  });
}

// Every item of every file through libs/io's format-detecting archive reader (state JSON Lines,
// TLE, CCSDS OPM/OMM/OEM in KVN or XML). `accept_tle`: false for inputs that must be states
// (argus replay publishes OrbitState samples; a TLE is rejected with its origin).
std::vector<InputState> read_inputs(const std::vector<std::string>& paths, bool accept_tle,
                                    const std::function<void(const InputRejection&)>& on_rejected) {
  std::vector<InputState> states;
  for (const auto& path : paths) {
    std::unique_ptr<io::ArchiveReader> reader;
    try {
      reader = io::open_archive(path);
    } catch (const io::ParseError& e) {
      on_rejected({path, e.reason(), e.what()});
      continue;
    }
    while (auto item = reader->next()) {
      if (const auto* error = item->error()) {
        on_rejected({item->origin, error->reason(), error->what()});
      } else if (auto* record = std::get_if<io::StateRecord>(&item->value)) {
        states.push_back({std::move(*record), item->origin, std::nullopt});
      } else if (auto* tle = std::get_if<io::Tle>(&item->value)) {
        if (!accept_tle) {
          on_rejected({item->origin, "tle-not-a-state",
                       "a TLE (or SGP4 OMM) is mean elements, not an OD state; this command "
                       "takes states (JSON Lines, OPM, OEM)"});
          continue;
        }
        InputState input;
        input.origin = item->origin;
        input.record.object_id = std::to_string(tle->catalog_number);
        input.record.state.epoch = tle->epoch();
        input.record.source = "tle";
        input.tle = std::move(*tle);
        states.push_back(std::move(input));
      }
    }
  }
  sort_by_epoch(states);
  return states;
}

}  // namespace

std::vector<InputState> read_state_files(
    const std::vector<std::string>& paths,
    const std::function<void(const InputRejection&)>& on_rejected) {
  return read_inputs(paths, false, on_rejected);
}

std::vector<InputState> read_od_inputs(
    const std::vector<std::string>& paths,
    const std::function<void(const InputRejection&)>& on_rejected) {
  return read_inputs(paths, true, on_rejected);
}

}  // namespace argus::cli
