#include "argus/maneuver/solver_logging.hpp"

#include <fmt/format.h>
#include <glog/logging.h>

#include <mutex>
#include <string>
#include <utility>

namespace argus::maneuver {

namespace {

class ForwardingSink final : public google::LogSink {
 public:
  explicit ForwardingSink(SolverLogHandler handler) : handler_(std::move(handler)) {}
  using google::LogSink::send;  // the other overload stays visible (and unused)
  void send(google::LogSeverity severity, const char* /*full_filename*/, const char* base_filename,
            int line, const google::LogMessageTime& /*time*/, const char* message,
            size_t message_len) override {
    const SolverLogLevel level = severity >= google::GLOG_ERROR     ? SolverLogLevel::Error
                                 : severity >= google::GLOG_WARNING ? SolverLogLevel::Warning
                                                                    : SolverLogLevel::Info;
    handler_(level,
             fmt::format("{}:{}: {}", base_filename, line, std::string_view(message, message_len)));
  }

 private:
  SolverLogHandler handler_;
};

}  // namespace

void route_solver_logs(SolverLogHandler handler) {
  static std::once_flag once;
  std::call_once(once, [&] {
    if (!google::IsGoogleLoggingInitialized()) {
      google::InitGoogleLogging("argus");
    }
    // No log files (an empty base name disables a severity's file) and nothing on stderr below
    // FATAL (which aborts anyway): the sink gets everything.
    for (const google::LogSeverity severity :
         {google::GLOG_INFO, google::GLOG_WARNING, google::GLOG_ERROR, google::GLOG_FATAL}) {
      google::SetLogDestination(severity, "");
    }
    FLAGS_logtostderr = false;
    FLAGS_alsologtostderr = false;
    FLAGS_stderrthreshold = google::GLOG_FATAL;
    // Owned by glog for the life of the process (RemoveLogSink is never called).
    static ForwardingSink sink(std::move(handler));
    google::AddLogSink(&sink);
  });
}

}  // namespace argus::maneuver
