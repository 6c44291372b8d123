// libFuzzer target for the state JSON Lines codec (libs/io/state_jsonl.hpp). Properties:
// parsing any bytes, one line or a whole file through StateJsonlReader, never crashes and throws
// nothing but ParseError; whatever parses is written as a line that parses back to the same record
// (numbers bit for bit, the epoch to the microsecond it was written with) and is written again
// identically; the DOM functions accept what the line functions produce.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <variant>

#include "argus/io/state_jsonl.hpp"

namespace {

using argus::io::ParseError;
using argus::io::StateRecord;

[[noreturn]] void broken(const char* what, const std::string& line) {
  std::fprintf(stderr, "state round trip broken: %s\nline: %s\n", what, line.c_str());
  std::abort();
}

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

bool same_numbers(const StateRecord& a, const StateRecord& b) {
  for (int i = 0; i < 3; ++i) {
    if (!same(a.state.position_m[i], b.state.position_m[i]) ||
        !same(a.state.velocity_mps[i], b.state.velocity_mps[i])) {
      return false;
    }
  }
  if (a.covariance.has_value() != b.covariance.has_value()) {
    return false;
  }
  if (a.covariance) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (!same((*a.covariance)(i, j), (*b.covariance)(i, j))) {
          return false;
        }
      }
    }
  }
  return same(a.drag_m2kg, b.drag_m2kg) && same(a.srp_m2kg, b.srp_m2kg);
}

void check_round_trip(const StateRecord& first) {
  const std::string line = argus::io::format_state_line(first);
  StateRecord second;
  try {
    second = argus::io::parse_state_line(line);
  } catch (const ParseError& e) {
    broken(e.what(), line);
  }
  if (second.object_id != first.object_id || second.frame != first.frame ||
      second.source != first.source || second.od_sequence != first.od_sequence ||
      second.epoch_scale != first.epoch_scale) {
    broken("a member changed", line);
  }
  if (!same_numbers(first, second)) {
    broken("a number changed", line);
  }
  const std::int64_t dt_ns = second.state.epoch.tai_ns() - first.state.epoch.tai_ns();
  if (dt_ns <= -1000 || dt_ns >= 1000) {
    broken("the epoch moved by 1 us or more", line);
  }
  if (argus::io::format_state_line(second) != line) {
    broken("writing again gives another line", line);
  }
  // The DOM path: no crash, and no rejection of what the line path accepted, except where a
  // value at the edge of double range overflows by its last-place rounding.
  try {
    (void)argus::io::state_from_json(argus::io::state_to_json(first));
  } catch (const ParseError& e) {
    if (e.reason() != "non-finite") {
      broken(e.what(), line);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);

  // As a file: line numbers strictly increase, every good line round-trips.
  std::istringstream in(text);
  argus::io::StateJsonlReader reader(in);
  std::size_t previous_line = 0;
  while (const auto item = reader.next()) {
    if (item->line_number <= previous_line) {
      broken("line numbers do not increase", text);
    }
    previous_line = item->line_number;
    if (const auto* record = std::get_if<StateRecord>(&item->value)) {
      check_round_trip(*record);
    }
  }

  // As one line (a JSON text may span lines).
  StateRecord record;
  try {
    record = argus::io::parse_state_line(text);
  } catch (const ParseError&) {
    return 0;
  }
  check_round_trip(record);
  return 0;
}
