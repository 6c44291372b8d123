// libFuzzer target for the maneuver report and track event JSON Lines codecs
// (libs/io/report_jsonl.hpp). Properties: parsing any bytes never crashes and throws nothing but
// ParseError; a report that parses is written as a line that parses back to the same report
// (numbers bit for bit, epochs to the microsecond they were written with, extensions verbatim)
// and is written again identically; the same for track events.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "argus/io/report_jsonl.hpp"

namespace {

using argus::io::ManeuverReport;
using argus::io::ParseError;
using argus::io::TrackEvent;

[[noreturn]] void broken(const char* what, const std::string& line) {
  std::fprintf(stderr, "report round trip broken: %s\nline: %s\n", what, line.c_str());
  std::abort();
}

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

bool same(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return same(a.x(), b.x()) && same(a.y(), b.y()) && same(a.z(), b.z());
}

bool same(const std::optional<argus::astro::Matrix6d>& a,
          const std::optional<argus::astro::Matrix6d>& b) {
  if (a.has_value() != b.has_value()) {
    return false;
  }
  if (a) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (!same((*a)(i, j), (*b)(i, j))) {
          return false;
        }
      }
    }
  }
  return true;
}

// Epochs are written to the microsecond: the first read may have had more digits.
bool close(argus::astro::Epoch a, argus::astro::Epoch b) {
  const std::int64_t dt_ns = a.tai_ns() - b.tai_ns();
  return dt_ns > -1000 && dt_ns < 1000;
}

bool same_report(const ManeuverReport& a, const ManeuverReport& b) {
  if (a.report_id != b.report_id || a.object_id != b.object_id || a.model != b.model ||
      !close(a.detected_before, b.detected_before) || !close(a.detected_after, b.detected_after) ||
      a.burns.size() != b.burns.size() || a.alternatives.size() != b.alternatives.size() ||
      !same(a.dv_total_mps, b.dv_total_mps) || !same(a.fit.chi2_before, b.fit.chi2_before) ||
      !same(a.fit.chi2_after, b.fit.chi2_after) || a.fit.iterations != b.fit.iterations ||
      a.fit.method != b.fit.method || a.confirmed != b.confirmed) {
    return false;
  }
  for (std::size_t i = 0; i < a.burns.size(); ++i) {
    const auto& x = a.burns[i];
    const auto& y = b.burns[i];
    if (!close(x.start, y.start) || !same(x.duration_s, y.duration_s) ||
        !same(x.dv_rtn_mps, y.dv_rtn_mps) || !same(x.accel_mps2, y.accel_mps2) ||
        !same(x.sigma.start_s, y.sigma.start_s) || !same(x.sigma.duration_s, y.sigma.duration_s) ||
        !same(x.sigma.accel_mps2, y.sigma.accel_mps2) ||
        x.sigma.dv_rtn_mps.has_value() != y.sigma.dv_rtn_mps.has_value() ||
        (x.sigma.dv_rtn_mps && !same(*x.sigma.dv_rtn_mps, *y.sigma.dv_rtn_mps))) {
      return false;
    }
  }
  for (std::size_t i = 0; i < a.alternatives.size(); ++i) {
    const auto& x = a.alternatives[i];
    const auto& y = b.alternatives[i];
    if (x.model != y.model || !same(x.dv_total_mps, y.dv_total_mps) || !same(x.chi2, y.chi2)) {
      return false;
    }
  }
  const auto& p = a.post_state;
  const auto& q = b.post_state;
  return p.frame == q.frame && close(p.state.epoch, q.state.epoch) &&
         same(p.state.position_m, q.state.position_m) &&
         same(p.state.velocity_mps, q.state.velocity_mps) && same(p.covariance, q.covariance) &&
         a.extensions.dump() == b.extensions.dump();
}

void check_report(const std::string& text) {
  ManeuverReport first;
  try {
    first = argus::io::parse_report_line(text);
  } catch (const ParseError&) {
    return;
  }
  const std::string line = argus::io::format_report_line(first);
  ManeuverReport second;
  try {
    second = argus::io::parse_report_line(line);
  } catch (const ParseError& e) {
    broken(e.what(), line);
  }
  if (!same_report(first, second)) {
    broken("the report changed", line);
  }
  if (argus::io::format_report_line(second) != line) {
    broken("writing again gives another line", line);
  }
  // The DOM path: no crash; values at the edge of double range may overflow in the last place.
  try {
    (void)argus::io::report_from_json(argus::io::report_to_json(first));
  } catch (const ParseError& e) {
    if (e.reason() != "non-finite") {
      broken(e.what(), line);
    }
  }
}

void check_event(const std::string& text) {
  TrackEvent first;
  try {
    first = argus::io::parse_event_line(text);
  } catch (const ParseError&) {
    return;
  }
  const std::string line = argus::io::format_event_line(first);
  TrackEvent second;
  try {
    second = argus::io::parse_event_line(line);
  } catch (const ParseError& e) {
    broken(e.what(), line);
  }
  if (second.object_id != first.object_id || second.kind != first.kind ||
      second.reason != first.reason || second.detail != first.detail ||
      second.source != first.source || second.epoch.has_value() != first.epoch.has_value() ||
      (first.epoch && !close(*first.epoch, *second.epoch)) ||
      argus::io::format_event_line(second) != line) {
    broken("the event changed", line);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  check_report(text);
  check_event(text);
  return 0;
}
