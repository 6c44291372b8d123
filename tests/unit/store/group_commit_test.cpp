// store::GroupCommitter on a real SQLite file: every batch committed once and in submission
// order, several batches per transaction when they wait, nothing reported durable before its
// transaction, and a refused batch stopping the committer instead of being acknowledged.
#include "argus/store/group_commit.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "argus/testing/temp_dir.hpp"
#include "store_test_records.hpp"

namespace argus::store {
namespace {

using argus::testing::TempDir;
using testing_records::make_report;

io::TrackEvent make_event(const std::string& object_id, int sequence) {
  io::TrackEvent event;
  event.object_id = object_id;
  event.kind = "duplicate";
  event.reason = "same-epoch";
  event.detail = std::to_string(sequence);
  event.source = "group-commit-test";
  return event;
}

std::unique_ptr<Store> open_in(const TempDir& dir) {
  return open_store("sqlite://" + (dir.path() / "argus.db").string());
}

// Two producers, each with its own objects as argusd's workers have: every batch lands, each
// producer's events in its order, and every batch is reported durable exactly once.
TEST(GroupCommit, EveryBatchOfTwoProducersIsCommittedOnceInProducerOrder) {
  TempDir dir;
  auto store = open_in(dir);
  std::atomic<int> durable{0};
  std::atomic<std::size_t> events_committed{0};
  GroupCommitter committer(*store, 4, [&](const StoreBatch& merged, double seconds) {
    EXPECT_GE(seconds, 0.0);
    events_committed += merged.events.size();
  });
  constexpr int kBatches = 200;
  auto produce = [&](const std::string& object_id) {
    for (int i = 0; i < kBatches; ++i) {
      StoreBatch batch;
      batch.events.push_back(make_event(object_id, i));
      committer.submit(std::move(batch), [&] { ++durable; });
    }
  };
  std::thread first(produce, "90001");
  std::thread second(produce, "90002");
  first.join();
  second.join();
  committer.join();
  EXPECT_EQ(durable.load(), 2 * kBatches);
  EXPECT_EQ(events_committed.load(), 2U * kBatches);
  EXPECT_EQ(committer.batches(), 2U * kBatches);
  EXPECT_LE(committer.transactions(), committer.batches());
  for (const std::string object_id : {"90001", "90002"}) {
    const std::vector<io::TrackEvent> events = store->events(object_id, 0);
    ASSERT_EQ(events.size(), static_cast<std::size_t>(kBatches)) << object_id;
    for (int i = 0; i < kBatches; ++i) {
      EXPECT_EQ(events[static_cast<std::size_t>(i)].detail, std::to_string(i)) << object_id;
    }
  }
}

// Batches submitted while a transaction is in flight go into the next one together, and a
// batch is reported durable only after the transaction holding it is in the store.
TEST(GroupCommit, BatchesThatWaitShareTheNextTransaction) {
  TempDir dir;
  auto store = open_in(dir);
  std::mutex mutex;
  std::condition_variable released;
  std::condition_variable committed;
  bool release = false;
  std::vector<std::size_t> reports_per_transaction;
  GroupCommitter committer(*store, 8, [&](const StoreBatch& merged, double) {
    std::unique_lock lock(mutex);
    reports_per_transaction.push_back(merged.reports.size());
    committed.notify_all();
    // Hold the first transaction's callback until the test has queued three more batches.
    released.wait(lock, [&] { return release; });
  });
  std::vector<std::string> seen_when_durable;
  auto submit_report = [&](const std::string& id) {
    StoreBatch batch;
    batch.reports.push_back(make_report(id, "90001", 2.0, "impulsive-1", 0.5));
    committer.submit(std::move(batch), [&, id] {
      // Durable means readable from the store.
      if (store->report(id)) {
        seen_when_durable.push_back(id);
      }
    });
  };
  submit_report("r0");
  // Wait until the first transaction is committed (its callback is holding the thread).
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(committed.wait_for(lock, std::chrono::seconds(60),
                                   [&] { return !reports_per_transaction.empty(); }));
  }
  submit_report("r1");
  submit_report("r2");
  submit_report("r3");
  {
    const std::lock_guard lock(mutex);
    release = true;
  }
  released.notify_all();
  committer.join();
  EXPECT_EQ(reports_per_transaction, (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(committer.transactions(), 2U);
  EXPECT_EQ(seen_when_durable, (std::vector<std::string>{"r0", "r1", "r2", "r3"}));
}

// A batch the store refuses (a report without an id): its transaction is never reported, the
// committer stops, later submits and join() rethrow the store's error, and what was committed
// before stays.
TEST(GroupCommit, ARefusedBatchStopsTheCommitterAndIsNeverReportedDurable) {
  TempDir dir;
  auto store = open_in(dir);
  std::vector<std::string> durable;
  GroupCommitter committer(*store, 1, {});
  StoreBatch good;
  good.reports.push_back(make_report("good", "90001", 2.0, "impulsive-1", 0.5));
  committer.submit(std::move(good), [&] { durable.push_back("good"); });
  // Let it commit alone, so that the refusal below is its own transaction.
  for (int i = 0; i < 30000 && committer.transactions() == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  StoreBatch refused;
  refused.reports.push_back(make_report("", "90001", 3.0, "impulsive-1", 0.5));
  committer.submit(std::move(refused), [&] { durable.push_back("refused"); });
  for (int i = 0; i < 30000 && !committer.failure(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(committer.failure());
  EXPECT_THROW(committer.submit(StoreBatch{}, [&] { durable.push_back("after"); }), StoreError);
  EXPECT_THROW(committer.join(), StoreError);
  EXPECT_EQ(durable, (std::vector<std::string>{"good"}));
  EXPECT_TRUE(store->report("good"));
  EXPECT_EQ(store->query_reports({}).size(), 1U);
}

TEST(GroupCommit, SubmitAfterCloseAndAZeroBoundAreRefused) {
  TempDir dir;
  auto store = open_in(dir);
  EXPECT_THROW(GroupCommitter(*store, 0, {}), std::invalid_argument);
  GroupCommitter committer(*store, 2, {});
  committer.close();
  EXPECT_THROW(committer.submit(StoreBatch{}), std::logic_error);
  committer.join();
  EXPECT_EQ(committer.transactions(), 0U);
}

}  // namespace
}  // namespace argus::store
