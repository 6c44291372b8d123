// The argus CLI offline (no DDS): simulate -> detect, rejection of bad lines, exit codes.
#include <gtest/gtest.h>

#include <fstream>

#include "argus/io/report_jsonl.hpp"
#include "child_process.hpp"
#include "test_env.hpp"

namespace argus::testing {
namespace {

using namespace std::chrono_literals;

class ArgusCli : public ::testing::Test {
 protected:
  int argus(std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
    args.insert(args.begin(), argus_binary());
    return run_command(args, dir.path(), "argus-" + std::to_string(++calls), 120s, out, err);
  }
  std::vector<nlohmann::json> read_jsonl(const std::filesystem::path& path) {
    std::vector<nlohmann::json> lines;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
      lines.push_back(nlohmann::json::parse(line));
    }
    return lines;
  }
  TempDir dir{"argus-cli"};
  int calls = 0;
};

TEST_F(ArgusCli, DetectFindsTheSimulatedBurnAndNothingElse) {
  const auto sim = dir.path() / "sim.jsonl";
  const auto truth = dir.path() / "truth.jsonl";
  const auto reports = dir.path() / "reports.jsonl";
  ASSERT_EQ(argus({"simulate", "--out", sim.string(), "--truth", truth.string(), "--quiet-objects",
                   "3", "--burn-dv-rtn-mps", "0,0.5,0", "--seed", "7"}),
            0);
  std::string explain;
  ASSERT_EQ(
      argus({"detect", sim.string(), "--out", reports.string(), "--explain", "90001"}, &explain),
      0);
  const auto lines = read_jsonl(reports);
  ASSERT_EQ(lines.size(), 1u);
  const auto report = io::report_from_json(lines.front());
  const auto injected = read_jsonl(truth).front();
  EXPECT_EQ(report.object_id, "90001");
  const auto burn_epoch = astro::Epoch::from_utc_iso(injected["epoch"].get<std::string>());
  EXPECT_LE(report.detected_before, burn_epoch);
  EXPECT_GE(report.detected_after, burn_epoch);
  EXPECT_NEAR(report.dv_total_mps, 0.5, 0.1);
  // --explain prints one line per OD pair of the object: 12 pairs over 3 days at 6 h.
  EXPECT_EQ(std::count(explain.begin(), explain.end(), '\n'), 12);
  EXPECT_NE(explain.find(": jump"), std::string::npos);
}

TEST_F(ArgusCli, DetectRejectsBadLinesWithLineNumbersAndGoesOn) {
  const auto input = dir.path() / "bad.jsonl";
  {
    std::ofstream out(input);
    out << R"({"object_id":"1","epoch":"2026-03-01T06:00:00Z","frame":"GCRF","position_km":[7000,0,0],"velocity_kms":[0,7.546,0]})"
        << "\n"
        << "this is not json\n"
        << R"({"object_id":"1","epoch":"2026-03-01T07:00:00Z","frame":"ECEF-ish","position_km":[7000,0,0],"velocity_kms":[0,7.546,0]})"
        << "\n";
  }
  const auto events = dir.path() / "events.jsonl";
  std::string err;
  ASSERT_EQ(argus({"detect", input.string(), "--out", (dir.path() / "r.jsonl").string(), "--events",
                   events.string()},
                  nullptr, &err),
            0);
  const auto lines = read_jsonl(events);
  ASSERT_EQ(lines.size(), 2u) << err;
  EXPECT_EQ(lines[0]["reason"], "bad-json");
  EXPECT_NE(lines[0]["source"].get<std::string>().find("bad.jsonl:2"), std::string::npos);
  EXPECT_EQ(lines[1]["reason"], "unknown-frame");
  EXPECT_NE(lines[1]["detail"].get<std::string>().find("ECEF-ish"), std::string::npos);
}

TEST_F(ArgusCli, ExitCodesFollowTheContract) {
  EXPECT_EQ(argus({"detect", (dir.path() / "missing.jsonl").string(), "--out", "x.jsonl"}), 2);
  EXPECT_EQ(argus({"no-such-command"}), 2);
  const auto config = dir.path() / "bad.yaml";
  std::ofstream(config) << "pipeline:\n  position_treshold_m: 10\n";
  const auto sim = dir.path() / "s.jsonl";
  ASSERT_EQ(argus({"simulate", "--out", sim.string()}), 0);
  std::string err;
  EXPECT_EQ(argus({"detect", sim.string(), "--out", (dir.path() / "r.jsonl").string(), "--config",
                   config.string()},
                  nullptr, &err),
            2);
  EXPECT_NE(err.find("position_treshold_m"), std::string::npos) << err;
  std::string help;
  EXPECT_EQ(argus({"--help"}, &help), 0);
  for (const char* command : {"propagate", "detect", "replay", "query", "simulate"}) {
    EXPECT_NE(help.find(command), std::string::npos) << command;
  }
}

TEST_F(ArgusCli, ArgusdHelpListsEverySettingAndBadConfigExitsTwo) {
  const auto argusd = argusd_binary();
  std::string help;
  ASSERT_EQ(run_command({argusd, "--help"}, dir.path(), "argusd-help", 30s, &help), 0);
  for (const char* key :
       {"domain", "store", "http", "log_level", "max_batch", "force_model", "position_threshold_m",
        "velocity_threshold_mps", "max_prediction_gap_days"}) {
    EXPECT_NE(help.find(key), std::string::npos) << key;
  }
  const auto config = dir.path() / "argusd.yaml";
  std::ofstream(config) << "domain: 3\nstroe: sqlite://x.db\n";
  std::string err;
  EXPECT_EQ(run_command({argusd, "--config", config.string()}, dir.path(), "argusd-bad", 30s,
                        nullptr, &err),
            2);
  EXPECT_NE(err.find("stroe"), std::string::npos) << err;
}

}  // namespace
}  // namespace argus::testing
