#pragma once
// Where Ceres's own log lines go. Ceres logs through glog, which by default writes to stderr: a
// refinement whose fit is rank deficient (an expected outcome, reported as "underdetermined" in
// the report's estimation block) printed "Covariance matrix is near rank deficient" among
// argusd's and argus's own log lines, in another format. route_solver_logs hands every glog
// message to `handler` instead, and nothing to stderr or to log files; the programs pass them
// to spdlog. Call it once, early (later calls are ignored). Thread-safe: glog serialises sinks.
#include <functional>
#include <string_view>

namespace argus::maneuver {

enum class SolverLogLevel { Info, Warning, Error };
using SolverLogHandler = std::function<void(SolverLogLevel level, std::string_view message)>;

void route_solver_logs(SolverLogHandler handler);

}  // namespace argus::maneuver
