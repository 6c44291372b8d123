#include "api_client.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string_view>

#include "argus/io/report_jsonl.hpp"
// Last: httplib.h pulls in <resolv.h>, whose `_res` macro breaks Eigen headers included after it.
#include <httplib.h>

namespace argus::cli {

namespace {

// The texts of the elements of the JSON array `text` (a well-formed array, as the server sent
// it): split at the top-level commas, outside strings. The reports are then read from their own
// text by the line codec, which reads each number bit for bit from its decimal (a JSON DOM's
// double in km may be one unit in the last place off the SI value: report_jsonl.hpp).
std::vector<std::string_view> array_elements(std::string_view text) {
  std::vector<std::string_view> elements;
  const std::size_t open = text.find('[');
  if (open == std::string_view::npos) {
    return elements;
  }
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  std::size_t start = open + 1;
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if ((c == '}' || c == ']') && depth > 0) {
      --depth;
    } else if ((c == ',' && depth == 0) || c == ']') {
      const std::string_view element = text.substr(start, i - start);
      if (element.find_first_not_of(" \t\r\n") != std::string_view::npos) {
        elements.push_back(element);
      }
      start = i + 1;
      if (c == ']') {
        break;
      }
    }
  }
  return elements;
}

// GET base_url + path: the body, when the answer is 200 and JSON.
std::string api_get_text(const std::string& base_url, const std::string& path,
                         const QueryParams& params, nlohmann::json* parsed) {
  const std::string url =
      base_url.find("://") == std::string::npos ? "http://" + base_url : base_url;
  httplib::Client client(url);
  if (!client.is_valid()) {
    throw ApiError(0, "--api '" + base_url + "': not an http://HOST:PORT address");
  }
  client.set_connection_timeout(std::chrono::seconds(10));
  client.set_read_timeout(std::chrono::seconds(60));
  httplib::Params query;
  for (const auto& [key, value] : params) {
    query.emplace(key, value);
  }
  const auto result = client.Get(path, query, httplib::Headers{});
  if (!result) {
    throw ApiError(0, fmt::format("GET {}{}: no answer (httplib error: {}); is argusd serving its "
                                  "HTTP API there (its `http` setting)?",
                                  url, path, httplib::to_string(result.error())));
  }
  nlohmann::json body;
  try {
    body = nlohmann::json::parse(result->body);
  } catch (const nlohmann::json::exception& e) {
    throw ApiError(result->status == 200 ? 0 : result->status,
                   fmt::format("GET {}{}: HTTP {}, body is not JSON: {}", url, path, result->status,
                               e.what()));
  }
  if (result->status != 200) {
    const std::string reason =
        body.is_object() && body.contains("error") && body["error"].is_string()
            ? body["error"].get<std::string>()
            : result->body;
    throw ApiError(result->status,
                   fmt::format("GET {}{}: HTTP {}: {}", url, path, result->status, reason));
  }
  if (parsed != nullptr) {
    *parsed = std::move(body);
  }
  return result->body;
}

}  // namespace

nlohmann::json api_get_json(const std::string& base_url, const std::string& path,
                            const QueryParams& params) {
  nlohmann::json body;
  api_get_text(base_url, path, params, &body);
  return body;
}

std::vector<io::ManeuverReport> api_query_reports(const std::string& base_url,
                                                  const store::ReportQuery& query) {
  QueryParams params;
  if (query.object_id) {
    params.emplace_back("object", *query.object_id);
  }
  // Nanosecond epochs: the API reads ISO with up to 9 decimals, so the bound is exact.
  if (query.since) {
    params.emplace_back("since", query.since->to_utc_iso(9));
  }
  if (query.until) {
    params.emplace_back("until", query.until->to_utc_iso(9));
  }
  if (query.model) {
    params.emplace_back("model", *query.model);
  }
  if (query.min_dv_mps) {
    params.emplace_back("min_dv", fmt::format("{}", *query.min_dv_mps));  // shortest exact
  }
  if (query.limit > 0) {
    params.emplace_back("limit", std::to_string(query.limit));
  }
  nlohmann::json body;
  const std::string text = api_get_text(base_url, "/v1/reports", params, &body);
  if (!body.is_array()) {
    throw ApiError(0, "GET /v1/reports: expected a JSON array");
  }
  const auto elements = array_elements(text);
  if (elements.size() != body.size()) {
    throw ApiError(0, "GET /v1/reports: could not split the array into its reports");
  }
  std::vector<io::ManeuverReport> reports;
  reports.reserve(elements.size());
  for (const auto element : elements) {
    try {
      reports.push_back(io::parse_report_line(element));
    } catch (const std::exception& e) {
      throw ApiError(0, std::string("GET /v1/reports: unreadable report: ") + e.what());
    }
  }
  return reports;
}

std::vector<store::ResidualRecord> api_residuals(const std::string& base_url,
                                                 const std::string& object_id,
                                                 std::optional<astro::Epoch> since,
                                                 std::optional<astro::Epoch> until) {
  QueryParams params;
  if (since) {
    params.emplace_back("since", since->to_utc_iso(9));
  }
  if (until) {
    params.emplace_back("until", until->to_utc_iso(9));
  }
  const std::string path =
      "/v1/objects/" + httplib::detail::encode_query_param(object_id) + "/residuals";
  const nlohmann::json body = api_get_json(base_url, path, params);
  std::vector<store::ResidualRecord> residuals;
  try {
    for (const auto& item : body.at("residuals")) {
      store::ResidualRecord r;
      r.object_id = object_id;
      r.epoch = astro::Epoch::from_utc_iso(item.at("epoch").get<std::string>());
      r.previous_epoch = astro::Epoch::from_utc_iso(item.at("previous_epoch").get<std::string>());
      r.comparison = item.at("comparison").get<std::string>();
      r.test = item.at("test").get<std::string>();
      // null: infinite (the API's contract; JSON has no infinity).
      const auto number = [&](const char* key) {
        const auto& value = item.at(key);
        return value.is_null() ? std::numeric_limits<double>::infinity() : value.get<double>();
      };
      r.distance_sigma = number("distance_sigma");
      r.threshold_sigma = number("threshold_sigma");
      r.position_residual_m = number("position_residual_m");
      r.velocity_residual_mps = number("velocity_residual_mps");
      r.verdict = item.at("verdict").get<std::string>();
      residuals.push_back(std::move(r));
    }
  } catch (const std::exception& e) {
    throw ApiError(0, "GET " + path + ": unreadable residuals: " + e.what());
  }
  return residuals;
}

}  // namespace argus::cli
