// Archives replayed over real DDS on loopback into the real argusd, against `argus detect` on
// the same files: a real TLE history (CryoSat-2, summer 2020, from the benchmark dataset of
// D. Shorten et al., arXiv 2212.08662, repository dpshorten/TLE_observation_benchmark_dataset)
// travels on the ElementSet topic and gives the same reports as offline; `--from` resumes a
// replay; `--sample-every` thins the ISS OEM (NASA JSC, CCSDS OEM XML) to OD-like sampling.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "argus/io/report_jsonl.hpp"
#include "argus/store/store.hpp"
#include "child_process.hpp"
#include "test_env.hpp"

namespace argus::testing {
namespace {

using namespace std::chrono_literals;

const std::filesystem::path kDemo = std::filesystem::path(ARGUS_TEST_DATA_DIR) / "demo";
const std::filesystem::path kIssSlice = std::filesystem::path(ARGUS_TEST_DATA_DIR) / "iss-oem" /
                                        "ISS.OEM_J2K_EPH-12-17-21.first300.xml";

// Each test its own domain, from ARGUS_TEST_DOMAIN up (ctest runs tests in parallel).
std::uint32_t test_domain() {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  if (name.rfind("RealTle", 0) == 0) return ARGUS_TEST_DOMAIN;
  if (name.rfind("From", 0) == 0) return ARGUS_TEST_DOMAIN + 1;
  return ARGUS_TEST_DOMAIN + 2;
}

// What must agree between the daemon and the offline run: everything but the origins, which
// name the file line offline and the producer's source over DDS (the same "file:line" here).
nlohmann::json comparable(const io::ManeuverReport& report) {
  return io::report_to_json(report);
}

std::map<std::string, nlohmann::json> read_reports(const std::filesystem::path& path) {
  std::map<std::string, nlohmann::json> reports;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto report = io::parse_report_line(line);
    reports.emplace(report.report_id, comparable(report));
  }
  return reports;
}

class ArchiveReplay : public ::testing::Test {
 protected:
  void SetUp() override { store_url = "sqlite://" + (dir.path() / "argus.db").string(); }

  std::unique_ptr<ChildProcess> start_daemon() {
    auto daemon = std::make_unique<ChildProcess>(
        std::vector<std::string>{argusd_binary(), "--domain", std::to_string(test_domain()),
                                 "--store", store_url, "--http", "off"},
        dir.path() / "argusd.out", dir.path() / "argusd.err");
    EXPECT_TRUE(daemon->wait_for_log("argusd ready", 30s)) << daemon->stderr_text();
    return daemon;
  }

  void replay(std::vector<std::string> args, const std::string& name) {
    std::vector<std::string> argv{argus_binary(), "replay"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--domain", std::to_string(test_domain())});
    std::string err;
    ASSERT_EQ(run_command(argv, dir.path(), name, 120s, nullptr, &err), 0) << err;
  }

  // Waits until the daemon's store has taken `count` ODs of `object_id` (or the timeout).
  std::uint64_t wait_for_accepted(const std::string& object_id, std::uint64_t count) {
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    std::uint64_t accepted = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto store = store::open_store(store_url);
      if (const auto track = store->track(object_id)) accepted = track->accepted_count;
      if (accepted >= count) break;
      std::this_thread::sleep_for(200ms);
    }
    return accepted;
  }

  void stop_daemon(ChildProcess& daemon) {
    daemon.signal(SIGTERM);
    const auto code = daemon.wait(30s);
    ASSERT_TRUE(code.has_value()) << "argusd did not exit after SIGTERM";
    EXPECT_EQ(*code, 0) << daemon.stderr_text();
  }

  TempDir dir{"argus-archive-it"};
  std::string store_url;
};

TEST_F(ArchiveReplay, RealTleHistoryGivesTheSameReportsOverDdsAsOffline) {
  const auto tle = (kDemo / "cryosat-2-2020-summer.tle").string();
  const auto offline = dir.path() / "offline.jsonl";
  std::string err;
  ASSERT_EQ(run_command({argus_binary(), "detect", tle, "--out", offline.string()}, dir.path(),
                        "detect", 120s, nullptr, &err),
            0)
      << err;
  const auto expected = read_reports(offline);
  // The slice holds the July 2020 orbit-raising series (operator's list, cs2man.txt): the
  // offline pipeline must find some of it, or this comparison would prove nothing.
  ASSERT_GE(expected.size(), 2U) << err;

  auto daemon = start_daemon();
  replay({tle}, "replay");
  // 92 element sets; every one is accepted into the track (jumps included).
  EXPECT_EQ(wait_for_accepted("36508", 92), 92U) << daemon->stderr_text();
  stop_daemon(*daemon);

  const auto store = store::open_store(store_url);
  std::map<std::string, nlohmann::json> stored;
  for (const auto& report : store->query_reports({})) {
    stored.emplace(report.report_id, comparable(report));
  }
  // Offline, the end of the input reports what is still pending; the daemon keeps waiting for
  // the next element set. So: every daemon report is the offline one, and every offline report
  // the daemon lacks is one that offline reported unconfirmed at the end.
  for (const auto& [id, report] : stored) {
    ASSERT_TRUE(expected.contains(id)) << "daemon only: " << report.dump();
    EXPECT_EQ(report, expected.at(id));
  }
  for (const auto& [id, report] : expected) {
    if (!stored.contains(id)) {
      EXPECT_FALSE(report.value("confirmed", true)) << "missing over DDS: " << report.dump();
    }
  }
  EXPECT_GE(stored.size(), expected.size() - 1);
}

TEST_F(ArchiveReplay, FromResumesAnInterruptedReplayWithoutDuplicates) {
  const auto tle = (kDemo / "cryosat-2-2020-summer.tle").string();
  auto daemon = start_daemon();
  // A whole replay, then one resumed from 2020-07-01 as after an interruption: the sets from
  // the resume epoch on arrive twice and must be taken once.
  replay({tle}, "replay-first");
  EXPECT_EQ(wait_for_accepted("36508", 92), 92U) << daemon->stderr_text();
  replay({tle, "--from", "2020-07-01T00:00:00Z"}, "replay-resumed");
  std::this_thread::sleep_for(2s);
  stop_daemon(*daemon);
  const auto store = store::open_store(store_url);
  const auto track = store->track("36508");
  ASSERT_TRUE(track.has_value());
  EXPECT_EQ(track->accepted_count, 92U);
  // Each re-sent set is refused with its reason: a duplicate while the track's history still
  // holds its epoch, "older-than-track" before that; none is taken twice.
  const auto events = store->events(std::string("36508"), 0);
  std::size_t duplicates = 0;
  std::size_t older = 0;
  for (const auto& event : events) {
    duplicates += event.kind == "duplicate" ? 1 : 0;
    older += event.reason == "older-than-track" ? 1 : 0;
  }
  // Every set from July 1 on was sent a second time.
  std::ifstream in(tle);
  std::string line1, line2;
  std::size_t from_july = 0;
  while (std::getline(in, line1) && std::getline(in, line2)) {
    from_july += std::stod(line1.substr(18, 14)) >= 20183.0 ? 1 : 0;  // 2020 day 183 = July 1
  }
  EXPECT_GT(from_july, 30U);
  EXPECT_GE(duplicates, 1U);
  EXPECT_EQ(duplicates + older, from_july);
}

TEST_F(ArchiveReplay, SampleEveryThinsAnOemToOdLikeSampling) {
  // 300 states at 4-minute steps (with 2-second steps across a burn) over ~20 h: one every 8 h.
  const auto offline = dir.path() / "offline.jsonl";
  std::string err;
  ASSERT_EQ(run_command({argus_binary(), "detect", kIssSlice.string(), "--sample-every", "8h",
                         "--out", offline.string()},
                        dir.path(), "detect", 60s, nullptr, &err),
            0)
      << err;
  EXPECT_NE(err.find("300 records read, 3 used"), std::string::npos) << err;
  auto daemon = start_daemon();
  replay({kIssSlice.string(), "--sample-every", "8h"}, "replay");
  EXPECT_EQ(wait_for_accepted("1998-067-A", 3), 3U) << daemon->stderr_text();
  stop_daemon(*daemon);
  // A bad duration is a usage error, exit 2, naming the option.
  EXPECT_EQ(run_command({argus_binary(), "detect", kIssSlice.string(), "--sample-every", "8 hours",
                         "--out", offline.string()},
                        dir.path(), "detect-bad", 30s, nullptr, &err),
            2);
  EXPECT_NE(err.find("--sample-every"), std::string::npos) << err;
}

}  // namespace
}  // namespace argus::testing
