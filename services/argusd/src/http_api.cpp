#include "http_api.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include "argus/io/report_jsonl.hpp"
#include "argus/io/state_jsonl.hpp"
#include "dashboard.hpp"
// Last: httplib.h pulls in <resolv.h>, whose `_res` macro breaks Eigen headers included after it.
#include <httplib.h>

namespace argus::argusd {
namespace {

// A bad query parameter: answered 400 with the reason.
class BadRequest : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A non-negative decimal integer, all of `text` (std::stoul would take "12abc" and wrap "-1").
std::size_t parse_count(const std::string& text, const std::string& name) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) {
    throw BadRequest(fmt::format("{} must be a non-negative integer, got '{}'", name, text));
  }
  return value;
}

double parse_number(const std::string& text, const std::string& name) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size() ||
      !std::isfinite(value)) {
    throw BadRequest(fmt::format("{} must be a finite number, got '{}'", name, text));
  }
  return value;
}

std::optional<astro::Epoch> epoch_param(const httplib::Request& request, const std::string& name) {
  if (!request.has_param(name)) {
    return std::nullopt;
  }
  try {
    return astro::Epoch::from_utc_iso(request.get_param_value(name));
  } catch (const astro::TimeError& e) {
    throw BadRequest(name + ": " + e.what());
  }
}

std::size_t limit_param(const httplib::Request& request) {
  return request.has_param("limit") ? parse_count(request.get_param_value("limit"), "limit") : 0;
}

// Reads /v1/reports's query parameters into a store query. Throws BadRequest.
store::ReportQuery parse_report_query(const httplib::Request& request) {
  store::ReportQuery query;
  if (request.has_param("object")) {
    query.object_id = request.get_param_value("object");
  }
  if (request.has_param("model")) {
    query.model = request.get_param_value("model");
  }
  query.since = epoch_param(request, "since");
  query.until = epoch_param(request, "until");
  if (request.has_param("min_dv")) {
    query.min_dv_mps = parse_number(request.get_param_value("min_dv"), "min_dv");
  }
  query.limit = limit_param(request);
  return query;
}

void reply_json(httplib::Response& response, int status, const nlohmann::json& body) {
  response.status = status;
  // Replace rather than throw on invalid UTF-8 (an object id from a hostile input).
  response.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                       "application/json");
}

// Reports go out as the report line codec writes them, not through the JSON DOM: the codec
// writes each number so that it reads back bit for bit (libs/io report_jsonl.hpp), which the
// DOM's km <-> m conversions do not (`argus query --api` must print what `--db` prints).
void reply_json_text(httplib::Response& response, int status, std::string body) {
  response.status = status;
  response.set_content(std::move(body), "application/json");
}

// Runs `answer` for one request: a BadRequest becomes 400, any other failure (the store) 500,
// so that no exception reaches httplib's thread.
template <typename Answer>
void answer_json(httplib::Response& response, Answer&& answer) {
  try {
    answer();
  } catch (const BadRequest& e) {
    reply_json(response, 400, {{"error", e.what()}});
  } catch (const std::exception& e) {
    reply_json(response, 500, {{"error", e.what()}});
  }
}

nlohmann::json track_to_json(const store::TrackRecord& track) {
  // The store keeps the state as text; text that is not JSON (never written by Argus) shows as
  // null.
  nlohmann::json state = nlohmann::json::parse(track.pipeline_state_json, nullptr, false);
  if (state.is_discarded()) {
    state = nullptr;
  }
  return {{"object_id", track.object_id},
          {"accepted_count", track.accepted_count},
          {"last_od", io::state_to_json(track.last_od)},
          {"pipeline_state", std::move(state)}};
}

// A number, or null when it is not finite (JSON has no infinity).
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json residual_to_json(const store::ResidualRecord& r) {
  return {{"epoch", r.epoch.to_utc_iso()},
          {"previous_epoch", r.previous_epoch.to_utc_iso()},
          {"comparison", r.comparison},
          {"test", r.test},
          {"distance_sigma", finite_or_null(r.distance_sigma)},
          {"threshold_sigma", finite_or_null(r.threshold_sigma)},
          {"position_residual_m", finite_or_null(r.position_residual_m)},
          {"velocity_residual_mps", finite_or_null(r.velocity_residual_mps)},
          {"verdict", r.verdict}};
}

// The catalog view: every track (or the first `limit`), joined with the per-object report
// summary, both in one query each (not one per object).
nlohmann::json objects_to_json(store::Store& store, std::size_t limit) {
  std::map<std::string, store::ObjectReportSummary, std::less<>> summaries;
  for (auto& summary : store.report_summaries()) {
    summaries.emplace(summary.object_id, summary);
  }
  nlohmann::json body = nlohmann::json::array();
  for (const auto& track : store.tracks()) {
    if (limit > 0 && body.size() >= limit) {
      break;
    }
    nlohmann::json entry = {{"object_id", track.object_id},
                            {"accepted_count", track.accepted_count},
                            {"last_epoch", track.last_od.state.epoch.to_utc_iso()},
                            {"pending", track.pending_epoch.has_value()},
                            {"report_count", 0},
                            {"last_report_epoch", nullptr}};
    if (const auto found = summaries.find(track.object_id); found != summaries.end()) {
      entry["report_count"] = found->second.report_count;
      entry["last_report_epoch"] = found->second.last_detected_after.to_utc_iso();
    }
    body.push_back(std::move(entry));
  }
  return body;
}

}  // namespace

HttpApi::HttpApi(store::Store& store, std::function<bool()> is_ready)
    : store_(store), is_ready_(std::move(is_ready)), server_(std::make_unique<httplib::Server>()) {
  server_->Get("/healthz", [](const httplib::Request&, httplib::Response& response) {
    reply_json(response, 200, {{"status", "ok"}});
  });
  server_->Get("/readyz", [this](const httplib::Request&, httplib::Response& response) {
    const bool ready = is_ready_();
    reply_json(response, ready ? 200 : 503, {{"ready", ready}});
  });
  server_->Get("/v1/reports", [this](const httplib::Request& request, httplib::Response& response) {
    answer_json(response, [&] {
      const store::ReportQuery query = parse_report_query(request);
      std::string body = "[";
      for (const auto& report : store_.query_reports(query)) {
        body += (body.size() > 1 ? "," : "") + io::format_report_line(report);
      }
      body += "]";
      reply_json_text(response, 200, std::move(body));
    });
  });
  // Ids are one path segment (no '/'); anything else falls through to 404.
  server_->Get(R"(/v1/reports/([^/]+))",
               [this](const httplib::Request& request, httplib::Response& response) {
                 answer_json(response, [&] {
                   const std::string report_id = request.matches[1];
                   const auto report = store_.report(report_id);
                   if (!report) {
                     reply_json(response, 404, {{"error", "no report '" + report_id + "'"}});
                     return;
                   }
                   reply_json_text(response, 200, io::format_report_line(*report));
                 });
               });
  server_->Get("/v1/objects", [this](const httplib::Request& request, httplib::Response& response) {
    answer_json(response,
                [&] { reply_json(response, 200, objects_to_json(store_, limit_param(request))); });
  });
  server_->Get(R"(/v1/objects/([^/]+)/residuals)", [this](const httplib::Request& request,
                                                          httplib::Response& response) {
    answer_json(response, [&] {
      const std::string object_id = request.matches[1];
      const auto since = epoch_param(request, "since");
      const auto until = epoch_param(request, "until");
      const std::size_t limit = limit_param(request);
      if (!store_.track(object_id)) {
        reply_json(response, 404, {{"error", "no track for object '" + object_id + "'"}});
        return;
      }
      nlohmann::json residuals = nlohmann::json::array();
      for (const auto& r : store_.residuals(object_id, since, until, limit)) {
        residuals.push_back(residual_to_json(r));
      }
      reply_json(response, 200, {{"object_id", object_id}, {"residuals", std::move(residuals)}});
    });
  });
  server_->Get(R"(/v1/objects/([^/]+)/track)", [this](const httplib::Request& request,
                                                      httplib::Response& response) {
    answer_json(response, [&] {
      const std::string object_id = request.matches[1];
      const auto track = store_.track(object_id);
      if (!track) {
        reply_json(response, 404, {{"error", "no track for object '" + object_id + "'"}});
        return;
      }
      reply_json(response, 200, track_to_json(*track));
    });
  });
  mount_dashboard(*server_);
}

void HttpApi::serve_metrics(std::function<std::string()> prometheus_text) {
  server_->Get("/metrics", [text = std::move(prometheus_text)](const httplib::Request&,
                                                               httplib::Response& response) {
    response.status = 200;
    response.set_content(text(), "text/plain; version=0.0.4; charset=utf-8");
  });
}

HttpApi::~HttpApi() {
  stop();
}

int HttpApi::start(const HttpEndpoint& endpoint) {
  int port = endpoint.port;
  if (port == 0) {
    port = server_->bind_to_any_port(endpoint.host);
  } else if (!server_->bind_to_port(endpoint.host, port)) {
    port = -1;
  }
  if (port < 0) {
    throw std::runtime_error(fmt::format("http: cannot bind {}:{}", endpoint.host, endpoint.port));
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  return port;
}

void HttpApi::stop() {
  if (thread_.joinable()) {
    server_->stop();
    thread_.join();
  }
}

}  // namespace argus::argusd
