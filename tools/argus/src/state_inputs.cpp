#include "state_inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "argus/io/state_jsonl.hpp"

namespace argus::cli {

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
        states.push_back({std::move(*record), origin});
      } else {
        const auto& rejected = std::get<io::StateJsonlReader::Rejected>(item->value);
        on_rejected({origin, rejected.error.reason(), rejected.error.what()});
      }
    }
  }
  std::stable_sort(states.begin(), states.end(), [](const InputState& a, const InputState& b) {
    return a.record.state.epoch < b.record.state.epoch;
  });
  return states;
}

}  // namespace argus::cli
