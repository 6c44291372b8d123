// argusd: the Argus daemon (DESIGN.md). Subscribes to OrbitState over DDS, detects maneuvers,
// stores and publishes ManeuverReports.
#include <pthread.h>
#include <signal.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <stop_token>
#include <thread>

#include "argus/maneuver/solver_logging.hpp"
#include "daemon.hpp"
#include "http_api.hpp"

namespace {

constexpr const char* kSettingsHelp = R"(Settings (YAML file given by --config; flags override it):
  domain: 0                       DDS domain id (--domain). The DDS transport profile comes
                                  from CYCLONEDDS_URI (see deploy/cyclonedds-loopback.xml).
  store: sqlite://argus.db        report/track store URL (--store): sqlite:///abs/path.db,
                                  sqlite://relative.db or a path
  http: off                       HOST:PORT, HOST:0 (free port, logged) or off (--http)
  log_level: info                 trace, debug, info, warn, error (--log-level)
  max_batch: 256                  inputs per pipeline batch / store transaction
  workers: 0                      pipeline worker threads, objects split by id hash;
                                  0 = one per CPU core (--workers)
  queue_capacity: 4096            inputs waiting per worker before DDS is held back
  shard: {index: 0, count: 1}     take only the objects whose id hashes (FNV-1a 64 mod count)
                                  to index (--shard K/N); N instances share one PostgreSQL
  pipeline:
    force_model: auto             auto (the orbit regime's: leo for LEO, geo for MEO/GEO/HEO),
                                  twobody, j2, leo, geo: dynamics of the prediction
    false_alarm_probability: 1e-4 per OD pair; sets the chi-square (6 dof) threshold
    confirm: true                 hold a jump until the next OD confirms it (maneuver) or
                                  refutes it (outlier); false reports at once, unconfirmed
    pending_timeout_days: 3       a jump pending this long (OD time) is reported unconfirmed
    history_length: 8             ODs kept per track to check out-of-order ODs
    refine_estimates: true        seed 001 first guesses refined by Ceres, model by BIC;
                                  false: the orbit-intersection impulse alone
    max_burn_revolutions: 1       the longest finite burn fitted, in revolutions
    radial_thrust_prior_odds: 0.01
                                  prior odds that a long burn thrusts radially: 0.01 for
                                  operated satellites (along T and N), 1: any direction
    revise_with_next_od: true     a maneuver with an OD inside, reported at once, is refitted
                                  with the next OD and published again (same report_id)
    regimes: {leo|meo|geo|heo: {od_position_sigma_rtn_m: [R,T,N], od_velocity_sigma_rtn_mps:
              [R,T,N], unmodelled_accel_sigma_rtn_mps2: [R,T,N]}}  OD sigmas for ODs
                                  without covariance; process noise of the prediction
    tle: {false_alarm_probability: 1e-3, near_earth: {...}, deep_space: {...}}  the TLE test
    max_prediction_gap_days: 10   farther apart ODs restart the track ("lost" event)
    relative_tolerance: 1e-10     integrator tolerances
    absolute_tolerance: 1e-6
See deploy/argusd.example.yaml. SIGTERM or SIGINT: drain what DDS delivered, store it, exit 0.)";

int run_argusd(int argc, char** argv) {
  // Block the stop signals in every thread (DDS and HTTP threads inherit the mask); a dedicated
  // thread receives them with sigtimedwait, so nothing runs inside a signal handler.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  spdlog::set_default_logger(spdlog::stderr_color_mt("argusd"));
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ argusd: %v");
  // Ceres's glog lines (a rank-deficient fit's covariance, which the report already flags as
  // underdetermined) as debug lines of ours, not as stderr lines in glog's format.
  argus::maneuver::route_solver_logs([](argus::maneuver::SolverLogLevel, std::string_view line) {
    spdlog::debug("ceres: {}", line);
  });

  CLI::App app{
      "argusd: the Argus daemon. Subscribes to orbit-determination states over DDS, "
      "flags the jumps the dynamics cannot explain, and stores and publishes maneuver "
      "reports."};
  app.footer(kSettingsHelp);
  std::string config_path;
  std::optional<std::uint32_t> domain;
  std::string store_url;
  std::string http;
  std::string log_level;
  std::string shard;
  std::optional<std::size_t> workers;
  app.add_option("--config", config_path, "YAML config file")->check(CLI::ExistingFile);
  app.add_option("--domain", domain, "DDS domain id (overrides `domain`)");
  app.add_option("--store", store_url, "Store URL (overrides `store`)");
  app.add_option("--http", http, "HOST:PORT, HOST:0 or off (overrides `http`)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error");
  app.add_option("--shard", shard, "K/N: instance K of N, by object-id hash (overrides `shard`)");
  app.add_option("--workers", workers,
                 "Pipeline worker threads; 0 = one per CPU core (overrides `workers`)");
  CLI11_PARSE(app, argc, argv);

  argus::argusd::DaemonConfig config;
  try {
    if (!config_path.empty()) {
      config = argus::argusd::load_daemon_config(config_path);
    }
    if (domain) {
      config.domain_id = *domain;
    }
    if (!store_url.empty()) {
      config.store_url = store_url;
    }
    if (!http.empty()) {
      config.http = argus::argusd::parse_http_endpoint(http);
    }
    if (!log_level.empty()) {
      config.log_level = log_level;
    }
    if (!shard.empty()) {
      config.shard = argus::argusd::parse_shard(shard);
    }
    if (workers) {
      config.workers = *workers;
    }
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  const auto level = spdlog::level::from_str(config.log_level);
  if (level == spdlog::level::off && config.log_level != "off") {
    spdlog::error("log_level: '{}' is not trace, debug, info, warn, error or off",
                  config.log_level);
    return 2;
  }
  spdlog::set_level(level);

  try {
    auto store = argus::store::open_store(config.store_url);
    argus::store::Store& store_ref = *store;
    argus::argusd::Daemon daemon(config, std::move(store));

    std::optional<argus::argusd::HttpApi> http_api;
    if (config.http.enabled) {
      http_api.emplace(store_ref, [&daemon] { return daemon.ready(); });
      http_api->serve_metrics([&daemon] { return daemon.metrics().prometheus_text(); });
      const int port = http_api->start(config.http);
      spdlog::info("http: serving on {}:{}", config.http.host, port);
    }

    // std::jthread: stopped and joined on every exit path, including exceptions.
    std::jthread signal_thread([&](const std::stop_token& stop) {
      const timespec poll{0, 200'000'000};
      while (!stop.stop_requested()) {
        const int signo = sigtimedwait(&stop_signals, nullptr, &poll);
        if (signo == SIGTERM || signo == SIGINT) {
          spdlog::info("{} received: draining", signo == SIGTERM ? "SIGTERM" : "SIGINT");
          daemon.request_stop();
          return;
        }
      }
    });
    daemon.run();
    if (http_api) {
      http_api->stop();
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Nothing may escape main: report it and exit with the runtime-failure code.
  try {
    return run_argusd(argc, argv);
  } catch (...) {
    std::fputs("argusd: fatal: unexpected exception\n", stderr);
    return 1;
  }
}
