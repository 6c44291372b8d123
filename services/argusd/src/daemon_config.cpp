#include "daemon_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <set>
#include <stdexcept>

namespace argus::argusd {

HttpEndpoint parse_http_endpoint(const std::string& text) {
  HttpEndpoint endpoint;
  if (text == "off") {
    return endpoint;
  }
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    throw std::invalid_argument(fmt::format("http: '{}' is not HOST:PORT or off", text));
  }
  int port = -1;
  const char* first = text.data() + colon + 1;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, port);
  if (ec != std::errc() || ptr != last || port < 0 || port > 65535) {
    throw std::invalid_argument(fmt::format("http: '{}' has no valid port (0..65535)", text));
  }
  endpoint.enabled = true;
  endpoint.host = text.substr(0, colon);
  endpoint.port = port;
  return endpoint;
}

bus::Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  bus::Shard shard;
  try {
    std::size_t used = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const std::string index = text.substr(0, slash);
    const std::string count = text.substr(slash + 1);
    shard.index = static_cast<std::uint32_t>(std::stoul(index, &used));
    if (used != index.size()) throw std::invalid_argument("index");
    shard.count = static_cast<std::uint32_t>(std::stoul(count, &used));
    if (used != count.size()) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw std::invalid_argument(fmt::format("shard: '{}' is not K/N (e.g. 0/2)", text));
  }
  bus::validate(shard);
  return shard;
}

DaemonConfig load_daemon_config(const std::string& path) {
  DaemonConfig config;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(fmt::format("config '{}': {}", path, e.what()));
  }
  if (!root.IsMap()) {
    throw std::invalid_argument(fmt::format("config '{}': must be a YAML mapping", path));
  }
  static const std::set<std::string> known = {"domain",         "store",     "http",
                                              "log_level",      "max_batch", "workers",
                                              "queue_capacity", "pipeline",  "shard"};
  try {
    for (const auto& entry : root) {
      const auto key = entry.first.as<std::string>();
      if (!known.contains(key)) {
        throw std::invalid_argument(fmt::format("{}: unknown setting", key));
      }
    }
    if (root["domain"]) {
      config.domain_id = root["domain"].as<std::uint32_t>();
    }
    if (root["store"]) {
      config.store_url = root["store"].as<std::string>();
    }
    if (root["http"]) {
      config.http = parse_http_endpoint(root["http"].as<std::string>());
    }
    if (root["log_level"]) {
      config.log_level = root["log_level"].as<std::string>();
    }
    if (root["max_batch"]) {
      config.max_batch = root["max_batch"].as<std::size_t>();
    }
    if (root["workers"]) {
      config.workers = root["workers"].as<std::size_t>();
    }
    if (root["queue_capacity"]) {
      config.queue_capacity = root["queue_capacity"].as<std::size_t>();
    }
    if (const auto shard = root["shard"]) {
      if (!shard.IsMap()) {
        throw std::invalid_argument("shard: must be a mapping {index: K, count: N}");
      }
      for (const auto& entry : shard) {
        const auto key = entry.first.as<std::string>();
        if (key != "index" && key != "count") {
          throw std::invalid_argument(fmt::format("shard.{}: unknown setting", key));
        }
      }
      if (!shard["index"] || !shard["count"]) {
        throw std::invalid_argument("shard: needs both index and count");
      }
      config.shard =
          bus::Shard{shard["index"].as<std::uint32_t>(), shard["count"].as<std::uint32_t>()};
      bus::validate(*config.shard);
    }
    config.pipeline = pipeline::parse_pipeline_config(root["pipeline"]);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(fmt::format("config '{}': {}", path, e.what()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("config '{}': {}", path, e.what()));
  }
  if (config.max_batch == 0) {
    throw std::invalid_argument(fmt::format("config '{}': max_batch must be >= 1", path));
  }
  if (config.queue_capacity == 0) {
    throw std::invalid_argument(fmt::format("config '{}': queue_capacity must be >= 1", path));
  }
  return config;
}

}  // namespace argus::argusd
