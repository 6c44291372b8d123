#pragma once
// The bench programs' input: every state record of some JSON Lines files (argus simulate's), in
// file order. Lines that do not parse are skipped: the benches measure, they do not validate.
#include <fstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "argus/io/state_jsonl.hpp"

namespace argus::bench {

inline std::vector<io::StateRecord> read_state_files(const std::vector<std::string>& paths) {
  std::vector<io::StateRecord> records;
  for (const auto& path : paths) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    io::StateJsonlReader reader(in);
    while (auto item = reader.next()) {
      if (auto* record = std::get_if<io::StateRecord>(&item->value)) {
        records.push_back(std::move(*record));
      }
    }
  }
  return records;
}

}  // namespace argus::bench
