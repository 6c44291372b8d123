// Scale-out (issue 6): two real argusd instances, `--shard 0/2` and `--shard 1/2`, on one
// PostgreSQL store, fed by one `argus replay` over DDS on loopback. Each OD is taken by the one
// instance its object hashes to (bus::shard_of), none by both, none lost, and the shared store
// ends with every object's track and the one report, exactly as one instance would leave it.
#include "argus/bus/shard.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "../unit/store/postgres_test_database.hpp"
#include "argus/io/state_jsonl.hpp"
#include "argus/store/store.hpp"
#include "child_process.hpp"
#include "dds_env.hpp"
#include "test_env.hpp"

namespace argus::testing {
namespace {

using namespace std::chrono_literals;

// This suite's fourth domain (security: +0, service notify: +2).
const std::string kDomain = std::to_string(ARGUS_TEST_DOMAIN + 3);

// "argusd stopped: N states in ..." -> N.
long states_in(const std::string& log) {
  std::smatch match;
  if (!std::regex_search(log, match, std::regex(R"(argusd stopped: ([0-9]+) states in)"))) {
    return -1;
  }
  return std::stol(match[1]);
}

TEST(TwoShards, EachObjectIsHandledByExactlyOneInstanceOnOneStore) {
  ARGUS_POSTGRES_OR_SKIP();
  const store::testing_postgres::TestSchema schema(store::testing_postgres::server_url());
  TempDir dir{"argus-shards"};
  const std::string sim = (dir.path() / "sim.jsonl").string();
  ASSERT_EQ(run_command({argus_binary(), "simulate", "--out", sim, "--quiet-objects", "11"},
                        dir.path(), "simulate", 60s),
            0);
  // What each shard should take, from the documented hash.
  std::array<long, 2> expected{};
  std::ifstream in(sim);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) ++expected[bus::shard_of(io::parse_state_line(line).object_id, 2)];
  }
  ASSERT_GT(expected[0], 0);
  ASSERT_GT(expected[1], 0);

  std::vector<std::unique_ptr<ChildProcess>> daemons;
  for (const char* shard : {"0/2", "1/2"}) {
    const std::string name = std::string("argusd-") + shard[0];
    daemons.push_back(std::make_unique<ChildProcess>(
        with_loopback_dds({argusd_binary(), "--domain", kDomain, "--store", schema.url(), "--http",
                           "off", "--shard", shard}),
        dir.path() / (name + ".out"), dir.path() / (name + ".err")));
    ASSERT_TRUE(daemons.back()->wait_for_log("argusd ready", 30s)) << daemons.back()->stderr_text();
    EXPECT_NE(daemons.back()->stderr_text().find(std::string("shard ") + shard[0] + " of 2"),
              std::string::npos);
  }
  std::string replay_err;
  ASSERT_EQ(run_command(with_loopback_dds({argus_binary(), "replay", sim, "--domain", kDomain,
                                           "--wait-for-readers", "2"}),
                        dir.path(), "replay", 120s, nullptr, &replay_err),
            0)
      << replay_err;
  // The replay returned once both readers acknowledged every OD; SIGTERM drains and stores.
  for (std::size_t k = 0; k < daemons.size(); ++k) {
    daemons[k]->signal(SIGTERM);
    ASSERT_EQ(daemons[k]->wait(60s).value_or(-1), 0) << daemons[k]->stderr_text();
    EXPECT_EQ(states_in(daemons[k]->stderr_text()), expected[k]) << daemons[k]->stderr_text();
  }

  const auto store = store::open_store(schema.url());
  EXPECT_EQ(store->tracks().size(), 12u);
  const auto reports = store->query_reports({});
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports.front().object_id, "90001");
}

TEST(TwoShards, AShardOutsideItsCountIsRefused) {
  TempDir dir{"argus-shards"};
  std::string err;
  EXPECT_EQ(run_command({argusd_binary(), "--shard", "2/2", "--store",
                         "sqlite://" + (dir.path() / "a.db").string()},
                        dir.path(), "argusd", 30s, nullptr, &err),
            2);
  EXPECT_NE(err.find("index 2 of count 2"), std::string::npos) << err;
  // The same in the config file, and a half-given shard.
  const auto config = dir.path() / "argusd.yaml";
  std::ofstream(config) << "shard: {index: 1}\n";
  EXPECT_EQ(run_command({argusd_binary(), "--config", config.string()}, dir.path(), "argusd-config",
                        30s, nullptr, &err),
            2);
  EXPECT_NE(err.find("shard: needs both index and count"), std::string::npos) << err;
}

}  // namespace
}  // namespace argus::testing
