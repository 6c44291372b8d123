// State JSON Lines codec (DESIGN.md, "File contract: state JSON Lines").
#include "argus/io/state_jsonl.hpp"

#include <array>
#include <cctype>

#include "json_detail.hpp"

namespace argus::io {

using nlohmann::json;

namespace {

constexpr std::array<astro::TimeScale, 4> kTimeScales = {
    astro::TimeScale::UTC, astro::TimeScale::TAI, astro::TimeScale::TT, astro::TimeScale::GPS};

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(a[i])) !=
        std::toupper(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

astro::TimeScale time_scale_from_json(const json& value, const detail::Field& field) {
  const std::string text = detail::Decoder::string(value, field);
  for (const auto scale : kTimeScales) {
    if (equals_ignoring_case(text, astro::to_string(scale))) {
      return scale;
    }
  }
  detail::fail(reason::kBadValue, field,
               "\"" + text.substr(0, 32) + "\" is not one of UTC, TAI, TT, GPS");
}

StateRecord decode_state(const json& j, const detail::RawNumbers* raw_numbers) {
  const detail::Field root;
  if (!j.is_object()) {
    detail::fail(reason::kWrongType, root,
                 std::string("a state line must be a JSON object, got ") + j.type_name());
  }
  const detail::Decoder decoder(raw_numbers);
  StateRecord record;
  record.object_id = detail::Decoder::object_id(
      detail::Decoder::required_member(j, root, "object_id"), root.child("object_id"));
  auto kinematics = detail::decode_kinematics(decoder, j, root);
  record.frame = kinematics.frame;
  record.state = kinematics.state;
  record.covariance = std::move(kinematics.covariance);
  if (const json* drag = detail::Decoder::optional_member(j, "drag_m2kg")) {
    record.drag_m2kg = decoder.non_negative(*drag, root.child("drag_m2kg"));
  }
  if (const json* srp = detail::Decoder::optional_member(j, "srp_m2kg")) {
    record.srp_m2kg = decoder.non_negative(*srp, root.child("srp_m2kg"));
  }
  if (const json* source = detail::Decoder::optional_member(j, "source")) {
    record.source = detail::Decoder::string(*source, root.child("source"));
  }
  if (const json* sequence = detail::Decoder::optional_member(j, "od_sequence")) {
    record.od_sequence = detail::Decoder::unsigned_integer(*sequence, root.child("od_sequence"));
  }
  if (const json* scale = detail::Decoder::optional_member(j, "time_scale")) {
    record.epoch_scale = time_scale_from_json(*scale, root.child("time_scale"));
  }
  return record;
}

detail::Kinematics kinematics_of(const StateRecord& record) {
  return {record.frame, record.state, record.covariance};
}

}  // namespace

StateRecord state_from_json(const json& j) {
  return decode_state(j, nullptr);
}

StateRecord parse_state_line(std::string_view line) {
  const detail::ParsedJson parsed = detail::parse_json_text(line);
  return decode_state(parsed.value, &parsed.raw_numbers);
}

std::string format_state_line(const StateRecord& record) {
  JsonWriter w;
  w.begin_object();
  w.key("object_id");
  w.string(record.object_id);
  detail::write_kinematics(w, kinematics_of(record));
  if (record.drag_m2kg) {
    w.key("drag_m2kg");
    w.number(*record.drag_m2kg);
  }
  if (record.srp_m2kg) {
    w.key("srp_m2kg");
    w.number(*record.srp_m2kg);
  }
  if (!record.source.empty()) {
    w.key("source");
    w.string(record.source);
  }
  if (record.od_sequence != 0) {
    w.key("od_sequence");
    w.unsigned_integer(record.od_sequence);
  }
  if (record.epoch_scale != astro::TimeScale::UTC) {
    w.key("time_scale");
    w.string(astro::to_string(record.epoch_scale));
  }
  w.end_object();
  return w.take();
}

json state_to_json(const StateRecord& record) {
  json j = json::object();
  j["object_id"] = record.object_id;
  detail::kinematics_to_json(kinematics_of(record), j);
  if (record.drag_m2kg) {
    j["drag_m2kg"] = *record.drag_m2kg;
  }
  if (record.srp_m2kg) {
    j["srp_m2kg"] = *record.srp_m2kg;
  }
  if (!record.source.empty()) {
    j["source"] = record.source;
  }
  if (record.od_sequence != 0) {
    j["od_sequence"] = record.od_sequence;
  }
  if (record.epoch_scale != astro::TimeScale::UTC) {
    j["time_scale"] = std::string(astro::to_string(record.epoch_scale));
  }
  return j;
}

std::optional<StateJsonlReader::Item> StateJsonlReader::next() {
  while (std::getline(in_, line_)) {
    ++line_number_;
    const auto first = line_.find_first_not_of(" \t\r\f\v");
    if (first == std::string::npos || line_[first] == '#') {
      continue;  // blank line or comment
    }
    try {
      return Item{line_number_, parse_state_line(line_)};
    } catch (const ParseError& error) {
      return Item{line_number_, Rejected{line_number_, error}};
    }
  }
  return std::nullopt;
}

}  // namespace argus::io
