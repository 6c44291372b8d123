// `argus detect --store`, then `argus query --format opm` and `argus plot` on that store, offline:
// the README demo's bundled sample (one injected burn) committed as argusd commits, its report
// read back as a CCSDS OPM whose maneuver block is the report's burn, and its residual history
// drawn as an SVG with the threshold and the burn.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "argus/io/ccsds.hpp"
#include "argus/io/report_jsonl.hpp"
#include "argus/store/store.hpp"
#include "child_process.hpp"
#include "test_env.hpp"

namespace argus::testing {
namespace {

using namespace std::chrono_literals;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The OPM documents of a concatenation: each starts at its CCSDS_OPM_VERS line.
std::vector<std::string> split_opm_documents(const std::string& text) {
  std::vector<std::string> documents;
  std::size_t start = text.find("CCSDS_OPM_VERS");
  while (start != std::string::npos) {
    const std::size_t next = text.find("CCSDS_OPM_VERS", start + 1);
    documents.push_back(text.substr(start, next == std::string::npos ? next : next - start));
    start = next;
  }
  return documents;
}

// Checks that `svg` is well-formed XML as far as elements go: every start tag closed, in order,
// one root element <svg>, nothing after it. Returns "" or what is wrong.
std::string xml_structure_problem(const std::string& svg) {
  std::vector<std::string> open;
  std::size_t at = 0;
  bool root_seen = false;
  while ((at = svg.find('<', at)) != std::string::npos) {
    const std::size_t end = svg.find('>', at);
    if (end == std::string::npos) {
      return "unterminated tag at " + std::to_string(at);
    }
    const std::string tag = svg.substr(at + 1, end - at - 1);
    at = end + 1;
    if (tag.starts_with("?")) {
      continue;  // the XML declaration
    }
    if (tag.starts_with("/")) {
      if (open.empty() || open.back() != tag.substr(1)) {
        return "unexpected </" + tag.substr(1) + ">";
      }
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
    if (open.empty()) {
      if (root_seen || name != "svg") {
        return "element <" + name + "> outside the <svg> root";
      }
      root_seen = true;
    }
    if (!tag.ends_with("/")) {
      open.push_back(name);
    }
  }
  if (!open.empty()) {
    return "<" + open.back() + "> never closed";
  }
  return root_seen ? "" : "no <svg> root";
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + 1)) {
    ++n;
  }
  return n;
}

class QueryAndPlot : public ::testing::Test {
 protected:
  void SetUp() override {
    store_url = "sqlite://" + (dir.path() / "demo.db").string();
    reports_path = dir.path() / "reports.jsonl";
    ASSERT_EQ(detect(), 0);
    std::ifstream in(reports_path);
    for (std::string line; std::getline(in, line);) {
      reports.push_back(io::parse_report_line(line));
    }
    ASSERT_EQ(reports.size(), 1u);  // the sample's one injected burn
  }

  int detect() {
    std::string err;
    const int code = argus(
        {"detect",
         (std::filesystem::path(ARGUS_TEST_DATA_DIR) / "demo" / "sample-states.jsonl").string(),
         "--store", store_url, "--out", reports_path.string()},
        nullptr, &err);
    EXPECT_EQ(code, 0) << err;
    return code;
  }

  int argus(std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
    args.insert(args.begin(), argus_binary());
    return run_command(args, dir.path(), "argus-" + std::to_string(++calls), 120s, out, err);
  }

  TempDir dir{"argus-query-plot"};
  int calls = 0;
  std::string store_url;
  std::filesystem::path reports_path;
  std::vector<io::ManeuverReport> reports;
};

TEST_F(QueryAndPlot, DetectStoreHoldsWhatDetectWroteAndAReplayDuplicatesNothing) {
  const auto& report = reports.front();
  std::size_t residual_count = 0;
  {
    const auto store = store::open_store(store_url);
    const auto stored = store->query_reports({});
    ASSERT_EQ(stored.size(), 1u);
    EXPECT_EQ(io::report_to_json(stored.front()), io::report_to_json(report));
    ASSERT_TRUE(store->track(report.object_id).has_value());
    const auto residuals = store->residuals(report.object_id, std::nullopt, std::nullopt, 0);
    residual_count = residuals.size();
    // The jump was tested at the report's later OD from its earlier one and held pending, then
    // the next OD confirmed it; every other pair of the track was consistent, within threshold.
    int pending = 0;
    int confirmed = 0;
    for (const auto& r : residuals) {
      EXPECT_EQ(r.test, "mahalanobis");
      EXPECT_GT(r.threshold_sigma, 0.0);
      if (r.verdict == "jump-pending") {
        ++pending;
        EXPECT_EQ(r.epoch, report.detected_after);
        EXPECT_EQ(r.previous_epoch, report.detected_before);
        EXPECT_GT(r.distance_sigma, r.threshold_sigma);
      } else if (r.verdict == "maneuver-confirmed") {
        ++confirmed;
        EXPECT_EQ(r.comparison, "post-jump");
        EXPECT_LE(r.distance_sigma, r.threshold_sigma);
      } else if (r.verdict == "consistent") {
        EXPECT_LE(r.distance_sigma, r.threshold_sigma);
      }
    }
    EXPECT_EQ(pending, 1);
    EXPECT_EQ(confirmed, 1);
    EXPECT_GT(residual_count, 5u);
  }
  // The same input again into the same store: reports and residuals upsert by key.
  ASSERT_EQ(detect(), 0);
  const auto store = store::open_store(store_url);
  EXPECT_EQ(store->query_reports({}).size(), 1u);
  EXPECT_EQ(store->residuals(report.object_id, std::nullopt, std::nullopt, 0).size(),
            residual_count);
}

TEST_F(QueryAndPlot, QueryAsOpmGivesTheReportsPostStateAndBurn) {
  std::string out;
  std::string err;
  ASSERT_EQ(argus({"query", "--db", store_url, "--format", "opm"}, &out, &err), 0) << err;
  const auto documents = split_opm_documents(out);
  ASSERT_EQ(documents.size(), reports.size()) << out;
  const auto& report = reports.front();
  const io::OpmMessage opm = io::parse_opm(documents.front());
  EXPECT_EQ(opm.metadata.object_id, report.object_id);
  EXPECT_EQ(opm.state.epoch, report.post_state.state.epoch);
  EXPECT_LT((opm.state.position_m - report.post_state.state.position_m).norm(), 1e-6);
  EXPECT_LT((opm.state.velocity_mps - report.post_state.state.velocity_mps).norm(), 1e-9);
  ASSERT_EQ(opm.maneuvers.size(), report.burns.size());
  const auto& maneuver = opm.maneuvers.front();
  const auto& burn = report.burns.front();
  EXPECT_EQ(maneuver.ref_frame, "RTN");
  EXPECT_EQ(maneuver.epoch_ignition, burn.start);
  EXPECT_EQ(maneuver.duration_s, burn.duration_s);
  EXPECT_LT((maneuver.dv_mps - burn.dv_rtn_mps).norm(), 1e-12);
  EXPECT_NEAR(maneuver.dv_mps.norm(), report.dv_total_mps, 1e-9);

  // Two reports (a second one written straight into the store): two documents, each parseable.
  auto second = report;
  second.report_id += "-copy";
  store::open_store(store_url)->commit({{second}, {}, {}});
  ASSERT_EQ(argus({"query", "--db", store_url, "--format", "opm"}, &out, &err), 0) << err;
  const auto both = split_opm_documents(out);
  ASSERT_EQ(both.size(), 2u);
  for (const auto& document : both) {
    EXPECT_EQ(io::parse_opm(document).maneuvers.size(), 1u);
  }
}

TEST_F(QueryAndPlot, PlotDrawsTheResidualHistoryWithThresholdAndBurn) {
  const auto& report = reports.front();
  const auto svg_path = dir.path() / "plot.svg";
  std::string err;
  ASSERT_EQ(argus({"plot", report.object_id, "--db", store_url, "--out", svg_path.string()},
                  nullptr, &err),
            0)
      << err;
  const std::string svg = read_text(svg_path);
  EXPECT_EQ(xml_structure_problem(svg), "") << svg;
  EXPECT_NE(svg.find("Object " + report.object_id), std::string::npos);
  EXPECT_EQ(count_of(svg, "class=\"threshold\""), 1u);
  EXPECT_EQ(count_of(svg, "class=\"burn\""), report.burns.size());
  // One point per residual, the jump in the jump colour.
  const auto residuals =
      store::open_store(store_url)->residuals(report.object_id, std::nullopt, std::nullopt, 0);
  EXPECT_EQ(count_of(svg, "class=\"point\""), residuals.size());
  EXPECT_EQ(count_of(svg, "data-verdict=\"jump-pending\""), 1u);
  // The burn's label carries its dv, as the report has it.
  char label[64];
  std::snprintf(label, sizeof label, "dv %.3g m/s", report.burns.front().dv_rtn_mps.norm());
  EXPECT_NE(svg.find(label), std::string::npos) << label;
  // The UTC axis: the sample spans a few days, so ticks fall on UTC midnights, labelled by date.
  std::smatch date;
  EXPECT_TRUE(std::regex_search(svg, date, std::regex(R"(>20[0-9]{2}-[0-9]{2}-[0-9]{2}</text>)")));

  // A time window before the burn: no burn line, fewer points.
  ASSERT_EQ(argus({"plot", report.object_id, "--db", store_url, "--out", svg_path.string(),
                   "--until", report.detected_before.to_utc_iso()},
                  nullptr, &err),
            0)
      << err;
  const std::string before = read_text(svg_path);
  EXPECT_EQ(xml_structure_problem(before), "");
  EXPECT_EQ(count_of(before, "class=\"burn\""), 0u);
  EXPECT_LT(count_of(before, "class=\"point\""), residuals.size());
}

TEST_F(QueryAndPlot, PlotOfAnUnknownObjectFailsWithExitTwo) {
  std::string err;
  EXPECT_EQ(argus({"plot", "no-such-object", "--db", store_url, "--out",
                   (dir.path() / "none.svg").string()},
                  nullptr, &err),
            2);
  EXPECT_NE(err.find("no-such-object"), std::string::npos) << err;
  EXPECT_NE(err.find("no track"), std::string::npos) << err;
}

}  // namespace
}  // namespace argus::testing
