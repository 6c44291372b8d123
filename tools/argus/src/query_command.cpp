// `argus query [--db URL | --api http://HOST:PORT] [--object ID] [--since UTC] [--until UTC]
//  [--model M] [--min-dv MPS] [--limit N] [--format table|json|csv|opm]`: maneuver reports from
// the store, or from a running argusd through its HTTP API (the same filters, the same output).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>
#include <iostream>

#include "api_client.hpp"
#include "argus/io/ccsds.hpp"
#include "argus/io/report_jsonl.hpp"
#include "argus/store/store.hpp"
#include "commands.hpp"

namespace argus::cli {
namespace {

struct QueryOptions {
  std::string db_url = "sqlite://argus.db";
  std::string api_url;  // non-empty: read through argusd's HTTP API instead of db_url
  std::string object_id;
  std::string since_utc;
  std::string until_utc;
  std::string model;
  double min_dv_mps = -1.0;
  std::size_t limit = 0;
  std::string format = "table";
};

std::string burn_epochs(const io::ManeuverReport& r) {
  std::string text;
  for (const auto& burn : r.burns) {
    text += (text.empty() ? "" : " ") + burn.start.to_utc_iso(0);
  }
  return text;
}

void print_table(const std::vector<io::ManeuverReport>& reports) {
  const std::string header =
      fmt::format("{:<28} {:<10} {:<20} {:<20} {:<12} {:>10} {:>9}  {}", "report_id", "object",
                  "after_od", "burn_start", "model", "dv_mps", "confirmed", "method");
  std::cout << header << '\n' << std::string(header.size(), '-') << '\n';
  for (const auto& r : reports) {
    std::cout << fmt::format("{:<28} {:<10} {:<20} {:<20} {:<12} {:>10.4f} {:>9}  {}\n",
                             r.report_id, r.object_id, r.detected_after.to_utc_iso(0),
                             burn_epochs(r), r.model, r.dv_total_mps, r.confirmed ? "yes" : "no",
                             r.fit.method);
  }
  std::cout << fmt::format("({} report{})\n", reports.size(), reports.size() == 1 ? "" : "s");
}

void print_csv(const std::vector<io::ManeuverReport>& reports) {
  std::cout << "report_id,object_id,detected_before,detected_after,model,burn_start,"
               "dv_r_mps,dv_t_mps,dv_n_mps,dv_total_mps,confirmed\n";
  for (const auto& r : reports) {
    const Eigen::Vector3d dv =
        r.burns.empty() ? Eigen::Vector3d::Zero() : r.burns.front().dv_rtn_mps;
    std::cout << fmt::format("{},{},{},{},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{}\n", r.report_id,
                             r.object_id, r.detected_before.to_utc_iso(),
                             r.detected_after.to_utc_iso(), r.model,
                             r.burns.empty() ? "" : r.burns.front().start.to_utc_iso(), dv.x(),
                             dv.y(), dv.z(), r.dv_total_mps, r.confirmed);
  }
}

// The wall clock as an Epoch, for the OPMs' CREATION_DATE (whole seconds: the header writes no
// more).
astro::Epoch now_utc() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  return astro::Epoch::from_calendar(utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour,
                                     utc.tm_min, utc.tm_sec);
}

// One complete OPM document per report (libs/io ccsds.hpp opm_from_report: the post-maneuver
// state, its covariance, one maneuver block per burn), one after the other. Returns false when a
// report cannot be written as an OPM (a non-finite number): nothing of it is printed.
bool print_opms(const std::vector<io::ManeuverReport>& reports) {
  io::OpmFromReportOptions options;
  options.creation_date = now_utc();
  bool all_written = true;
  for (const auto& r : reports) {
    try {
      std::cout << io::format_opm_report(r, options);
    } catch (const std::exception& e) {
      spdlog::error("report {}: cannot write an OPM: {}", r.report_id, e.what());
      all_written = false;
    }
  }
  return all_written;
}

int run_query(const QueryOptions& o) {
  store::ReportQuery query;
  try {
    if (!o.object_id.empty()) {
      query.object_id = o.object_id;
    }
    if (!o.since_utc.empty()) {
      query.since = astro::Epoch::from_utc_iso(o.since_utc);
    }
    if (!o.until_utc.empty()) {
      query.until = astro::Epoch::from_utc_iso(o.until_utc);
    }
  } catch (const astro::TimeError& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  if (!o.model.empty()) {
    query.model = o.model;
  }
  if (o.min_dv_mps >= 0.0) {
    query.min_dv_mps = o.min_dv_mps;
  }
  query.limit = o.limit;

  std::vector<io::ManeuverReport> reports;
  try {
    reports = o.api_url.empty() ? store::open_store(o.db_url)->query_reports(query)
                                : api_query_reports(o.api_url, query);
  } catch (const ApiError& e) {
    spdlog::error("{}", e.what());
    // A refused filter (400) is the caller's input; anything else is a failure to get an answer.
    return e.status() == 400 ? kExitBadInput : kExitRuntimeFailure;
  } catch (const store::StoreError& e) {
    spdlog::error("{}", e.what());
    return kExitRuntimeFailure;
  }
  if (o.format == "opm") {
    return print_opms(reports) ? kExitOk : kExitRuntimeFailure;
  }
  if (o.format == "json") {
    for (const auto& r : reports) {
      std::cout << io::format_report_line(r) << '\n';
    }
  } else if (o.format == "csv") {
    print_csv(reports);
  } else {
    print_table(reports);
  }
  return kExitOk;
}

}  // namespace

void add_query_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<QueryOptions>();
  auto* cmd = root.add_subcommand(
      "query", "Print maneuver reports from the store, or from argusd through its HTTP API");
  auto* db = cmd->add_option("--db", o->db_url,
                             "Store URL: sqlite:///abs/path.db, sqlite://rel/path.db, a path, or "
                             "postgresql://...")
                 ->capture_default_str();
  cmd->add_option("--api", o->api_url,
                  "Read the reports from a running argusd's HTTP API instead "
                  "(http://HOST:PORT, its `http` setting): same filters, same output")
      ->excludes(db);
  cmd->add_option("--object", o->object_id, "Only this object id");
  cmd->add_option("--since", o->since_utc, "Only reports whose later OD is at or after this UTC");
  cmd->add_option("--until", o->until_utc, "Only reports whose later OD is at or before this UTC");
  cmd->add_option("--model", o->model, "Only this model (impulsive-1, impulsive-2, ...)");
  cmd->add_option("--min-dv", o->min_dv_mps, "Only reports with dv_total_mps at least this")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--limit", o->limit, "At most this many reports (0: all)");
  cmd->add_option("--format", o->format,
                  "table (aligned), json (report JSON Lines), csv, or opm: for each report a "
                  "complete CCSDS OPM 3.0 KVN document (its post-maneuver state and covariance, "
                  "one maneuver block per burn, dv in RTN), documents concatenated one after "
                  "the other, each starting with its own CCSDS_OPM_VERS line")
      ->check(CLI::IsMember({"table", "json", "csv", "opm"}))
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_query(*o); });
}

}  // namespace argus::cli
