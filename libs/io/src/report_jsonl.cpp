// Maneuver report and track event JSON Lines (DESIGN.md, "File contract: maneuver report JSON
// Lines"; the event line mirrors argus::TrackEvent of proto/argus.idl).
#include "argus/io/report_jsonl.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include "json_detail.hpp"

namespace argus::io {

using detail::Decoder;
using detail::Field;
using nlohmann::json;

namespace {

// DDS bounds of argus::ManeuverReport (proto/argus.idl): sequence<Burn, 2>,
// sequence<ModelAlternative, 8>, string<64> report_id, string<32> model.
constexpr std::size_t kMaxBurns = 2;
constexpr std::size_t kMaxAlternatives = 8;
constexpr std::size_t kMaxReportIdLength = 64;

constexpr std::array<std::string_view, 4> kModels = {"impulsive-1", "impulsive-2", "lowthrust-1",
                                                     "lowthrust-2"};

// Top-level members this codec models; everything else is an extension.
constexpr std::array<std::string_view, 11> kReportMembers = {
    "report_id", "object_id", "detected_between", "model",      "burns",    "dv_total_mps",
    "sigma",     "fit",       "alternatives",     "post_state", "confirmed"};

bool is_report_member(std::string_view key) {
  return std::find(kReportMembers.begin(), kReportMembers.end(), key) != kReportMembers.end();
}

std::string model_from_json(const json& value, const Field& field) {
  std::string model = Decoder::string(value, field);
  if (std::find(kModels.begin(), kModels.end(), model) == kModels.end()) {
    detail::fail(reason::kBadValue, field,
                 "\"" + model.substr(0, 32) +
                     "\" is not one of impulsive-1, impulsive-2, lowthrust-1, lowthrust-2");
  }
  return model;
}

Eigen::Vector3d non_negative_vector3(const Decoder& decoder, const json& value,
                                     const Field& field) {
  const Eigen::Vector3d v = decoder.vector3(value, field);
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (v[i] < 0.0) {
      const auto index = static_cast<std::size_t>(i);
      detail::fail(reason::kBadValue, field.at(index),
                   "a 1-sigma value must not be negative, got " +
                       decoder.describe(value[index], field.at(index)));
    }
  }
  return v;
}

BurnSigma decode_sigma(const Decoder& decoder, const json& j, const Field& field) {
  Decoder::expect_object(j, field);
  BurnSigma sigma;
  if (const json* v = Decoder::optional_member(j, "start_s")) {
    sigma.start_s = decoder.non_negative(*v, field.child("start_s"));
  }
  if (const json* v = Decoder::optional_member(j, "duration_s")) {
    sigma.duration_s = decoder.non_negative(*v, field.child("duration_s"));
  }
  if (const json* v = Decoder::optional_member(j, "dv_rtn_mps")) {
    sigma.dv_rtn_mps = non_negative_vector3(decoder, *v, field.child("dv_rtn_mps"));
  }
  if (const json* v = Decoder::optional_member(j, "dv_mps")) {
    sigma.dv_mps = decoder.non_negative(*v, field.child("dv_mps"));
  }
  if (const json* v = Decoder::optional_member(j, "accel_mps2")) {
    sigma.accel_mps2 = decoder.non_negative(*v, field.child("accel_mps2"));
  }
  return sigma;
}

ReportSigma decode_report_sigma(const Decoder& decoder, const json& j, const Field& field) {
  Decoder::expect_object(j, field);
  ReportSigma sigma;
  if (const json* v = Decoder::optional_member(j, "dv_total_mps")) {
    sigma.dv_total_mps = decoder.non_negative(*v, field.child("dv_total_mps"));
  }
  return sigma;
}

Burn decode_burn(const Decoder& decoder, const json& j, const Field& field) {
  Decoder::expect_object(j, field);
  Burn burn;
  burn.start = Decoder::epoch(Decoder::required_member(j, field, "start"), field.child("start"));
  burn.duration_s = decoder.non_negative(Decoder::required_member(j, field, "duration_s"),
                                         field.child("duration_s"));
  burn.dv_rtn_mps =
      decoder.vector3(Decoder::required_member(j, field, "dv_rtn_mps"), field.child("dv_rtn_mps"));
  if (const json* accel = Decoder::optional_member(j, "accel_mps2")) {
    burn.accel_mps2 = decoder.non_negative(*accel, field.child("accel_mps2"));
  }
  if (const json* sigma = Decoder::optional_member(j, "sigma")) {
    burn.sigma = decode_sigma(decoder, *sigma, field.child("sigma"));
  }
  return burn;
}

FitStatistics decode_fit(const Decoder& decoder, const json& j, const Field& field) {
  Decoder::expect_object(j, field);
  FitStatistics fit;
  fit.chi2_before = decoder.non_negative(Decoder::required_member(j, field, "chi2_before"),
                                         field.child("chi2_before"));
  fit.chi2_after = decoder.non_negative(Decoder::required_member(j, field, "chi2_after"),
                                        field.child("chi2_after"));
  const Field iterations_field = field.child("iterations");
  const std::uint64_t iterations =
      Decoder::unsigned_integer(Decoder::required_member(j, field, "iterations"), iterations_field);
  if (iterations > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
    detail::fail(reason::kBadValue, iterations_field,
                 std::to_string(iterations) + " is out of range");
  }
  fit.iterations = static_cast<int>(iterations);
  if (const json* method = Decoder::optional_member(j, "method")) {
    fit.method = Decoder::string(*method, field.child("method"));
  }
  return fit;
}

ModelAlternative decode_alternative(const Decoder& decoder, const json& j, const Field& field) {
  Decoder::expect_object(j, field);
  ModelAlternative alternative;
  alternative.model =
      model_from_json(Decoder::required_member(j, field, "model"), field.child("model"));
  alternative.dv_total_mps = decoder.non_negative(
      Decoder::required_member(j, field, "dv_total_mps"), field.child("dv_total_mps"));
  alternative.chi2 =
      decoder.non_negative(Decoder::required_member(j, field, "chi2"), field.child("chi2"));
  return alternative;
}

ManeuverReport decode_report(const json& j, const detail::RawNumbers* raw_numbers) {
  const Field root;
  if (!j.is_object()) {
    detail::fail(reason::kWrongType, root,
                 std::string("a report line must be a JSON object, got ") + j.type_name());
  }
  const Decoder decoder(raw_numbers);
  ManeuverReport report;

  const Field id_field = root.child("report_id");
  report.report_id = Decoder::string(Decoder::required_member(j, root, "report_id"), id_field);
  if (report.report_id.empty() || report.report_id.size() > kMaxReportIdLength) {
    detail::fail(reason::kBadValue, id_field,
                 "must be 1 to " + std::to_string(kMaxReportIdLength) + " bytes, got " +
                     std::to_string(report.report_id.size()));
  }
  report.object_id =
      Decoder::object_id(Decoder::required_member(j, root, "object_id"), root.child("object_id"));

  const Field between_field = root.child("detected_between");
  const auto& between =
      Decoder::expect_array(Decoder::required_member(j, root, "detected_between"), between_field);
  if (between.size() != 2) {
    detail::fail(reason::kBadValue, between_field,
                 "expected [epoch before, epoch after], got " + std::to_string(between.size()) +
                     " elements");
  }
  report.detected_before = Decoder::epoch(between[0], between_field.at(0));
  report.detected_after = Decoder::epoch(between[1], between_field.at(1));
  if (report.detected_after < report.detected_before) {
    detail::fail(reason::kBadValue, between_field,
                 "the OD after (" + between[1].get<std::string>() + ") precedes the OD before (" +
                     between[0].get<std::string>() + ")");
  }

  report.model = model_from_json(Decoder::required_member(j, root, "model"), root.child("model"));

  const Field burns_field = root.child("burns");
  const auto& burns =
      Decoder::expect_array(Decoder::required_member(j, root, "burns"), burns_field);
  if (burns.empty() || burns.size() > kMaxBurns) {
    detail::fail(reason::kBadValue, burns_field,
                 "expected 1 or 2 burns, got " + std::to_string(burns.size()));
  }
  for (std::size_t i = 0; i < burns.size(); ++i) {
    report.burns.push_back(decode_burn(decoder, burns[i], burns_field.at(i)));
  }

  report.dv_total_mps = decoder.non_negative(Decoder::required_member(j, root, "dv_total_mps"),
                                             root.child("dv_total_mps"));
  if (const json* sigma = Decoder::optional_member(j, "sigma")) {
    report.sigma = decode_report_sigma(decoder, *sigma, root.child("sigma"));
  }
  report.fit = decode_fit(decoder, Decoder::required_member(j, root, "fit"), root.child("fit"));

  const Field alternatives_field = root.child("alternatives");
  const auto& alternatives =
      Decoder::expect_array(Decoder::required_member(j, root, "alternatives"), alternatives_field);
  if (alternatives.size() > kMaxAlternatives) {
    detail::fail(reason::kBadValue, alternatives_field,
                 "at most " + std::to_string(kMaxAlternatives) + " alternatives, got " +
                     std::to_string(alternatives.size()));
  }
  for (std::size_t i = 0; i < alternatives.size(); ++i) {
    report.alternatives.push_back(
        decode_alternative(decoder, alternatives[i], alternatives_field.at(i)));
  }

  const Field post_field = root.child("post_state");
  const json& post = Decoder::required_member(j, root, "post_state");
  Decoder::expect_object(post, post_field);
  auto kinematics = detail::decode_kinematics(decoder, post, post_field);
  report.post_state.frame = kinematics.frame;
  report.post_state.state = kinematics.state;
  report.post_state.covariance = std::move(kinematics.covariance);

  if (const json* confirmed = Decoder::optional_member(j, "confirmed")) {
    report.confirmed = Decoder::boolean(*confirmed, root.child("confirmed"));
  }

  for (const auto& [key, value] : j.items()) {
    if (!is_report_member(key)) {
      report.extensions[key] = value;
    }
  }
  return report;
}

detail::Kinematics kinematics_of(const PostState& post) {
  return {post.frame, post.state, post.covariance};
}

void write_optional_number(JsonWriter& w, std::string_view key,
                           const std::optional<double>& value) {
  if (value) {
    w.key(key);
    w.number(*value);
  }
}

json optional_to_json(const std::optional<double>& value) {
  return value ? json(*value) : json(nullptr);
}

json vector_to_json(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

}  // namespace

ManeuverReport report_from_json(const json& j) {
  return decode_report(j, nullptr);
}

ManeuverReport parse_report_line(std::string_view line) {
  const detail::ParsedJson parsed = detail::parse_json_text(line);
  return decode_report(parsed.value, &parsed.raw_numbers);
}

std::string format_report_line(const ManeuverReport& report) {
  if (!report.extensions.is_object()) {
    throw std::invalid_argument("ManeuverReport::extensions must be a JSON object");
  }
  JsonWriter w;
  w.begin_object();
  w.key("report_id");
  w.string(report.report_id);
  w.key("object_id");
  w.string(report.object_id);
  w.key("detected_between");
  w.begin_array();
  w.epoch(report.detected_before);
  w.epoch(report.detected_after);
  w.end_array();
  w.key("model");
  w.string(report.model);
  w.key("burns");
  w.begin_array();
  for (const Burn& burn : report.burns) {
    w.begin_object();
    w.key("start");
    w.epoch(burn.start);
    w.key("duration_s");
    w.number(burn.duration_s);
    w.key("dv_rtn_mps");
    w.vector3(burn.dv_rtn_mps);
    w.key("accel_mps2");
    if (burn.accel_mps2) {
      w.number(*burn.accel_mps2);
    } else {
      w.null();  // DESIGN.md: null for an impulse
    }
    w.key("sigma");
    w.begin_object();
    write_optional_number(w, "start_s", burn.sigma.start_s);
    write_optional_number(w, "duration_s", burn.sigma.duration_s);
    if (burn.sigma.dv_rtn_mps) {
      w.key("dv_rtn_mps");
      w.vector3(*burn.sigma.dv_rtn_mps);
    }
    write_optional_number(w, "dv_mps", burn.sigma.dv_mps);
    write_optional_number(w, "accel_mps2", burn.sigma.accel_mps2);
    w.end_object();
    w.end_object();
  }
  w.end_array();
  w.key("dv_total_mps");
  w.number(report.dv_total_mps);
  if (report.sigma.dv_total_mps) {  // only when estimated: a report without one stays as it was
    w.key("sigma");
    w.begin_object();
    write_optional_number(w, "dv_total_mps", report.sigma.dv_total_mps);
    w.end_object();
  }
  w.key("fit");
  w.begin_object();
  w.key("chi2_before");
  w.number(report.fit.chi2_before);
  w.key("chi2_after");
  w.number(report.fit.chi2_after);
  w.key("iterations");
  w.value(json(report.fit.iterations));
  w.key("method");
  w.string(report.fit.method);
  w.end_object();
  w.key("alternatives");
  w.begin_array();
  for (const ModelAlternative& alternative : report.alternatives) {
    w.begin_object();
    w.key("model");
    w.string(alternative.model);
    w.key("dv_total_mps");
    w.number(alternative.dv_total_mps);
    w.key("chi2");
    w.number(alternative.chi2);
    w.end_object();
  }
  w.end_array();
  w.key("post_state");
  w.begin_object();
  detail::write_kinematics(w, kinematics_of(report.post_state));
  w.end_object();
  w.key("confirmed");
  w.boolean(report.confirmed);
  // Extensions last, in nlohmann's (sorted) order; a member named like a modelled one would
  // make a duplicate key, so the modelled value wins.
  for (const auto& [key, value] : report.extensions.items()) {
    if (!is_report_member(key)) {
      w.key(key);
      w.value(value);
    }
  }
  w.end_object();
  return w.take();
}

json report_to_json(const ManeuverReport& report) {
  if (!report.extensions.is_object()) {
    throw std::invalid_argument("ManeuverReport::extensions must be a JSON object");
  }
  json j = json::object();
  for (const auto& [key, value] : report.extensions.items()) {
    if (!is_report_member(key)) {
      j[key] = value;
    }
  }
  j["report_id"] = report.report_id;
  j["object_id"] = report.object_id;
  j["detected_between"] =
      json::array({report.detected_before.to_utc_iso(6), report.detected_after.to_utc_iso(6)});
  j["model"] = report.model;
  json burns = json::array();
  for (const Burn& burn : report.burns) {
    json sigma = json::object();
    if (burn.sigma.start_s) {
      sigma["start_s"] = *burn.sigma.start_s;
    }
    if (burn.sigma.duration_s) {
      sigma["duration_s"] = *burn.sigma.duration_s;
    }
    if (burn.sigma.dv_rtn_mps) {
      sigma["dv_rtn_mps"] = vector_to_json(*burn.sigma.dv_rtn_mps);
    }
    if (burn.sigma.dv_mps) {
      sigma["dv_mps"] = *burn.sigma.dv_mps;
    }
    if (burn.sigma.accel_mps2) {
      sigma["accel_mps2"] = *burn.sigma.accel_mps2;
    }
    burns.push_back({{"start", burn.start.to_utc_iso(6)},
                     {"duration_s", burn.duration_s},
                     {"dv_rtn_mps", vector_to_json(burn.dv_rtn_mps)},
                     {"accel_mps2", optional_to_json(burn.accel_mps2)},
                     {"sigma", std::move(sigma)}});
  }
  j["burns"] = std::move(burns);
  j["dv_total_mps"] = report.dv_total_mps;
  if (report.sigma.dv_total_mps) {
    j["sigma"] = {{"dv_total_mps", *report.sigma.dv_total_mps}};
  }
  j["fit"] = {{"chi2_before", report.fit.chi2_before},
              {"chi2_after", report.fit.chi2_after},
              {"iterations", report.fit.iterations},
              {"method", report.fit.method}};
  json alternatives = json::array();
  for (const ModelAlternative& alternative : report.alternatives) {
    alternatives.push_back({{"model", alternative.model},
                            {"dv_total_mps", alternative.dv_total_mps},
                            {"chi2", alternative.chi2}});
  }
  j["alternatives"] = std::move(alternatives);
  json post = json::object();
  detail::kinematics_to_json(kinematics_of(report.post_state), post);
  j["post_state"] = std::move(post);
  j["confirmed"] = report.confirmed;
  return j;
}

// ---------------------------------------------------------------------------------------------
// Track events

namespace {

TrackEvent decode_event(const json& j) {
  const Field root;
  if (!j.is_object()) {
    detail::fail(reason::kWrongType, root,
                 std::string("an event line must be a JSON object, got ") + j.type_name());
  }
  TrackEvent event;
  // An event may concern input that named no object (a line that was not JSON at all).
  event.object_id = Decoder::object_id(Decoder::required_member(j, root, "object_id"),
                                       root.child("object_id"), /*allow_empty=*/true);
  if (const json* epoch = Decoder::optional_member(j, "epoch")) {
    event.epoch = Decoder::epoch(*epoch, root.child("epoch"));
  }
  event.kind = Decoder::string(Decoder::required_member(j, root, "kind"), root.child("kind"));
  if (event.kind.empty()) {
    detail::fail(reason::kBadValue, root.child("kind"), "must not be empty");
  }
  if (const json* v = Decoder::optional_member(j, "reason")) {
    event.reason = Decoder::string(*v, root.child("reason"));
  }
  if (const json* v = Decoder::optional_member(j, "detail")) {
    event.detail = Decoder::string(*v, root.child("detail"));
  }
  if (const json* v = Decoder::optional_member(j, "source")) {
    event.source = Decoder::string(*v, root.child("source"));
  }
  return event;
}

}  // namespace

json event_to_json(const TrackEvent& event) {
  json j = json::object();
  j["object_id"] = event.object_id;
  if (event.epoch) {
    j["epoch"] = event.epoch->to_utc_iso(6);
  }
  j["kind"] = event.kind;
  j["reason"] = event.reason;
  j["detail"] = event.detail;
  j["source"] = event.source;
  return j;
}

TrackEvent event_from_json(const json& j) {
  return decode_event(j);
}

TrackEvent parse_event_line(std::string_view line) {
  return decode_event(detail::parse_json_text(line).value);
}

std::string format_event_line(const TrackEvent& event) {
  JsonWriter w;
  w.begin_object();
  w.key("object_id");
  w.string(event.object_id);
  if (event.epoch) {
    w.key("epoch");
    w.epoch(*event.epoch);
  }
  w.key("kind");
  w.string(event.kind);
  w.key("reason");
  w.string(event.reason);
  w.key("detail");
  w.string(event.detail);
  w.key("source");
  w.string(event.source);
  w.end_object();
  return w.take();
}

}  // namespace argus::io
