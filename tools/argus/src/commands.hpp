#pragma once
// Each `argus` subcommand: add_<name>_command registers its options on `root` and sets the
// subcommand's callback, which stores the command's exit code in `exit_code` (DESIGN.md: 0
// success, 1 runtime failure, 2 bad usage or bad input file).
#include <CLI/CLI.hpp>

namespace argus::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeFailure = 1;
inline constexpr int kExitBadInput = 2;

void add_propagate_command(CLI::App& root, int& exit_code);
void add_detect_command(CLI::App& root, int& exit_code);
void add_replay_command(CLI::App& root, int& exit_code);
void add_query_command(CLI::App& root, int& exit_code);
void add_plot_command(CLI::App& root, int& exit_code);
void add_simulate_command(CLI::App& root, int& exit_code);
void add_entry_command(CLI::App& root, int& exit_code);
void add_subscribe_command(CLI::App& root, int& exit_code);

}  // namespace argus::cli
