#pragma once
// argusd's settings: a YAML file (deploy/argusd.example.yaml lists every key) overridden by
// command-line flags.
#include <cstdint>
#include <optional>
#include <string>

#include "argus/bus/shard.hpp"
#include "argus/pipeline/config.hpp"

namespace argus::argusd {

struct HttpEndpoint {
  bool enabled = false;
  std::string host = "127.0.0.1";
  int port = 0;  // 0: take a free port and log which
};

struct DaemonConfig {
  std::uint32_t domain_id = 0;
  std::string store_url = "sqlite://argus.db";
  HttpEndpoint http;  // default off; `http: 127.0.0.1:8089` in the file or --http to serve
  std::string log_level = "info";
  // Inputs per pipeline batch; one store transaction covers a worker's whole batch.
  std::size_t max_batch = 256;
  // Pipeline worker threads (pipeline_workers.hpp: objects split by id hash, each object's ODs
  // in order); 0 = one per CPU core. The DDS reader thread is light beside them.
  std::size_t workers = 0;
  // Inputs waiting per worker before the DDS reader thread stops taking (back-pressure).
  std::size_t queue_capacity = 4096;
  // Scale-out: this instance takes only the objects of one shard (bus/shard.hpp), through a
  // content filter on its OD readers, and resumes only their tracks; N instances, one per
  // index, share one PostgreSQL store. Empty: every object.
  std::optional<bus::Shard> shard;
  pipeline::PipelineConfig pipeline;
};

// Reads the file (throws std::invalid_argument naming the key at fault).
DaemonConfig load_daemon_config(const std::string& path);
// "HOST:PORT", "HOST:0" or "off". Throws std::invalid_argument.
HttpEndpoint parse_http_endpoint(const std::string& text);
// "K/N" (instance K of N). Throws std::invalid_argument.
bus::Shard parse_shard(const std::string& text);

}  // namespace argus::argusd
