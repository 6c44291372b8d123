// argus: the command-line tool of Argus (DESIGN.md, "CLI contract").
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "argus/maneuver/solver_logging.hpp"
#include "commands.hpp"

namespace {

int run_argus(int argc, char** argv) {
  // Diagnostics go to stderr; stdout carries only the command's output (CSV, JSON, tables).
  spdlog::set_default_logger(spdlog::stderr_color_mt("argus"));
  spdlog::set_pattern("argus: %^%l%$: %v");
  // Ceres's glog lines (a rank-deficient fit's covariance, which the report already flags as
  // underdetermined) as debug lines of ours, not as stderr lines in glog's format.
  argus::maneuver::route_solver_logs([](argus::maneuver::SolverLogLevel, std::string_view line) {
    spdlog::debug("ceres: {}", line);
  });

  CLI::App app{
      "argus: the command-line tool of the Argus space-catalog maintenance service.\n"
      "Feeds argusd over DDS, runs its pipeline offline, queries maneuver reports."};
  app.require_subcommand(1);
  int exit_code = argus::cli::kExitOk;
  argus::cli::add_propagate_command(app, exit_code);
  argus::cli::add_detect_command(app, exit_code);
  argus::cli::add_replay_command(app, exit_code);
  argus::cli::add_query_command(app, exit_code);
  argus::cli::add_plot_command(app, exit_code);
  argus::cli::add_simulate_command(app, exit_code);
  argus::cli::add_entry_command(app, exit_code);
  argus::cli::add_subscribe_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : argus::cli::kExitBadInput;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return argus::cli::kExitRuntimeFailure;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  // Nothing may escape main: report it and exit with the runtime-failure code.
  try {
    return run_argus(argc, argv);
  } catch (...) {
    std::fputs("argus: fatal: unexpected exception\n", stderr);
    return argus::cli::kExitRuntimeFailure;
  }
}
