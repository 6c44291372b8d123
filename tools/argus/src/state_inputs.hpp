#pragma once
// Reading OD inputs for `argus detect` and `argus replay`: any archive libs/io recognises from
// the content (state JSON Lines, TLE, CCSDS OPM/OMM/OEM in KVN or XML), merged in epoch order.
// (The inputs are still gathered whole and sorted; streaming them through io::ArchiveMerger for
// bounded memory on 1 GB histories is the next step of issue 7.)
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

// Every state of every file (JSON Lines, OPM, OEM), ordered by epoch (stable: equal epochs keep
// file order). Bad records, TLEs and files of no known format are passed to `on_rejected` and
// skipped. Throws std::runtime_error when a file cannot be opened.
std::vector<InputState> read_state_files(
    const std::vector<std::string>& paths,
    const std::function<void(const InputRejection&)>& on_rejected);

// What `argus detect` reads: the states above and TLEs (two- or three-line sets, history files,
// SGP4 OMMs), merged in epoch order. Throws std::runtime_error when a file cannot be opened.
std::vector<InputState> read_od_inputs(
    const std::vector<std::string>& paths,
    const std::function<void(const InputRejection&)>& on_rejected);

}  // namespace argus::cli
