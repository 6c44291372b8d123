#include "http_api.hpp"

#include <fmt/format.h>
#include <httplib.h>

#include "argus/io/report_jsonl.hpp"
#include "argus/io/state_jsonl.hpp"

namespace argus::argusd {
namespace {

// Reads /v1/reports's query parameters into a store query. Throws std::invalid_argument.
store::ReportQuery parse_report_query(const httplib::Request& request) {
  store::ReportQuery query;
  if (request.has_param("object")) {
    query.object_id = request.get_param_value("object");
  }
  if (request.has_param("model")) {
    query.model = request.get_param_value("model");
  }
  try {
    if (request.has_param("since")) {
      query.since = astro::Epoch::from_utc_iso(request.get_param_value("since"));
    }
    if (request.has_param("until")) {
      query.until = astro::Epoch::from_utc_iso(request.get_param_value("until"));
    }
  } catch (const astro::TimeError& e) {
    throw std::invalid_argument(e.what());
  }
  try {
    if (request.has_param("min_dv")) {
      query.min_dv_mps = std::stod(request.get_param_value("min_dv"));
    }
    if (request.has_param("limit")) {
      query.limit = std::stoul(request.get_param_value("limit"));
    }
  } catch (const std::logic_error&) {
    throw std::invalid_argument("min_dv and limit must be numbers");
  }
  return query;
}

void reply_json(httplib::Response& response, int status, const nlohmann::json& body) {
  response.status = status;
  response.set_content(body.dump(), "application/json");
}

nlohmann::json track_to_json(const store::TrackRecord& track) {
  return {{"object_id", track.object_id},
          {"accepted_count", track.accepted_count},
          {"last_od", io::state_to_json(track.last_od)},
          {"pipeline_state", track.pipeline_state}};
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
    store::ReportQuery query;
    try {
      query = parse_report_query(request);
    } catch (const std::invalid_argument& e) {
      reply_json(response, 400, {{"error", e.what()}});
      return;
    }
    try {
      nlohmann::json body = nlohmann::json::array();
      for (const auto& report : store_.query_reports(query)) {
        body.push_back(io::report_to_json(report));
      }
      reply_json(response, 200, body);
    } catch (const std::exception& e) {
      reply_json(response, 500, {{"error", e.what()}});
    }
  });
  // The id is one path segment (no '/'); anything else falls through to 404.
  server_->Get(R"(/v1/objects/([^/]+)/track)", [this](const httplib::Request& request,
                                                      httplib::Response& response) {
    const std::string object_id = request.matches[1];
    try {
      const auto track = store_.track(object_id);
      if (!track) {
        reply_json(response, 404, {{"error", "no track for object '" + object_id + "'"}});
        return;
      }
      reply_json(response, 200, track_to_json(*track));
    } catch (const std::exception& e) {
      reply_json(response, 500, {{"error", e.what()}});
    }
  });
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
