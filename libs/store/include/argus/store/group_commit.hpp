#pragma once
// Group commit: a thread of its own that commits what several producers hand it, merging every
// batch that waits while a transaction is in flight into the next one.
//
// Why (issue 6): argusd's pipeline workers used to commit their own batches. A commit is
// durable on return (SQLite: synchronous=FULL, an fsync per transaction), so each worker sat
// idle for the fsync, and behind the store's lock while the other worker's ran: on the 2-core
// e2e bench the workers were busy 71 % of the wall time with full queues. Handing the batch over
// lets the worker compute the next one meanwhile, and batches that arrive during a commit share
// the next fsync (the group commit of database logs).
//
// What does not change: each batch is committed whole (a merged transaction holds whole
// batches), batches are committed in the order they were submitted (so one producer's are in its
// order, and an upsert of the same key keeps the last), and nothing is reported durable before
// the transaction holding it has committed: `on_committed` and each batch's `on_durable` run after
// Store::commit returned. A batch whose transaction failed is never reported; the failure is
// kept, further submits rethrow it, and join() rethrows it, so that the caller stops instead of
// acknowledging what it could not store.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "argus/store/store.hpp"

namespace argus::store {

class GroupCommitter {
 public:
  // After each transaction, on the committer thread: the merged batch (every submitted batch it
  // held, in submission order) and how long Store::commit took.
  using Committed = std::function<void(const StoreBatch& merged, double commit_seconds)>;
  // Per submitted batch, after `on_committed` of its transaction, in submission order.
  using Durable = std::function<void()>;

  // `max_waiting` (>= 1): batches waiting for the next transaction beyond which submit() waits
  // (back-pressure, and a bound on memory and on a transaction's size). Starts the thread.
  GroupCommitter(Store& store, std::size_t max_waiting, Committed on_committed);
  // close() and join(), without rethrowing (call join() first to see a failure).
  ~GroupCommitter();
  GroupCommitter(const GroupCommitter&) = delete;
  GroupCommitter& operator=(const GroupCommitter&) = delete;

  // Queues `batch`, waiting while `max_waiting` batches already wait. Throws the committer's
  // failure, or std::logic_error after close().
  void submit(StoreBatch batch, Durable on_durable = {});
  // No more batches; the thread commits what it holds. join() waits for it and rethrows a
  // failure. Both may be called more than once.
  void close();
  void join();

  // The first error Store::commit or a callback threw; null while all is well.
  std::exception_ptr failure() const;
  // Totals (safe from any thread): transactions committed, batches they held.
  std::uint64_t transactions() const;
  std::uint64_t batches() const;

 private:
  struct Submitted {
    StoreBatch batch;
    Durable on_durable;
  };

  void run();

  Store& store_;
  const std::size_t max_waiting_;
  Committed on_committed_;
  mutable std::mutex mutex_;
  std::condition_variable not_full_;
  std::condition_variable not_empty_;
  std::deque<Submitted> waiting_;
  bool closed_ = false;
  std::exception_ptr failure_;
  std::uint64_t transactions_ = 0;
  std::uint64_t batches_ = 0;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace argus::store
