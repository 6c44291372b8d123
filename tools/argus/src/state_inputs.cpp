#include "state_inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "argus/io/state_jsonl.hpp"

namespace argus::cli {
namespace {

// Stable: equal epochs keep file order.
void sort_by_epoch(std::vector<InputState>& states) {
  std::stable_sort(states.begin(), states.end(), [](const InputState& a, const InputState& b) {
    return a.record.state.epoch < b.record.state.epoch;
  });
}

}  // namespace

std::vector<InputState> read_state_files(
    const std::vector<std::string>& paths,
    const std::function<void(const InputRejection&)>& on_rejected) {
  std::vector<InputState> states;
  for (const auto& path : paths) {
    std::ifstream in(path);
    if (!in) {
      throw std::runtime_error(fmt::format("cannot open input '{}'", path));
    }
    io::StateJsonlReader reader(in);
    while (auto item = reader.next()) {
      const std::string origin = fmt::format("{}:{}", path, item->line_number);
      if (auto* record = std::get_if<io::StateRecord>(&item->value)) {
        states.push_back({std::move(*record), origin, std::nullopt});
      } else {
        const auto& rejected = std::get<io::StateJsonlReader::Rejected>(item->value);
        on_rejected({origin, rejected.error.reason(), rejected.error.what()});
      }
    }
  }
  sort_by_epoch(states);
  return states;
}

namespace {

bool looks_like_json_lines(const std::string& path) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') {
      continue;
    }
    return line[first] == '{';
  }
  return true;  // an empty file: nothing to read either way
}

void read_tle_input(const std::string& path, std::vector<InputState>& states,
                    const std::function<void(const InputRejection&)>& on_rejected) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(fmt::format("cannot open input '{}'", path));
  }
  io::TleReader reader(in);
  while (auto item = reader.next()) {
    if (auto* tle = std::get_if<io::Tle>(&*item)) {
      InputState input;
      input.origin = fmt::format("{}:{}", path, tle->line_number);
      input.record.object_id = std::to_string(tle->catalog_number);
      input.record.state.epoch = tle->epoch();
      input.record.source = "tle";
      input.tle = std::move(*tle);
      states.push_back(std::move(input));
    } else {
      const auto& rejected = std::get<io::TleReader::Rejected>(*item);
      on_rejected({fmt::format("{}:{}", path, rejected.line_number), rejected.error.reason(),
                   rejected.error.what()});
    }
  }
}

}  // namespace

std::vector<InputState> read_od_inputs(
    const std::vector<std::string>& paths,
    const std::function<void(const InputRejection&)>& on_rejected) {
  std::vector<InputState> states;
  for (const auto& path : paths) {
    if (looks_like_json_lines(path)) {
      auto from_file = read_state_files({path}, on_rejected);
      std::move(from_file.begin(), from_file.end(), std::back_inserter(states));
    } else {
      read_tle_input(path, states, on_rejected);
    }
  }
  sort_by_epoch(states);
  return states;
}

}  // namespace argus::cli
