// Group commit (see group_commit.hpp).
#include "argus/store/group_commit.hpp"

#include <chrono>
#include <iterator>
#include <stdexcept>
#include <utility>
#include <vector>

namespace argus::store {
namespace {

template <class T>
void append(std::vector<T>& into, std::vector<T>&& from) {
  if (into.empty()) {
    into = std::move(from);
    return;
  }
  into.insert(into.end(), std::make_move_iterator(from.begin()),
              std::make_move_iterator(from.end()));
}

}  // namespace

GroupCommitter::GroupCommitter(Store& store, std::size_t max_waiting, Committed on_committed)
    : store_(store), max_waiting_(max_waiting), on_committed_(std::move(on_committed)) {
  if (max_waiting_ == 0) {
    throw std::invalid_argument("GroupCommitter: max_waiting must be >= 1");
  }
  thread_ = std::thread([this] { run(); });
}

GroupCommitter::~GroupCommitter() {
  close();
  if (thread_.joinable()) {
    thread_.join();
  }
}

void GroupCommitter::submit(StoreBatch batch, Durable on_durable) {
  std::unique_lock lock(mutex_);
  not_full_.wait(lock, [this] { return waiting_.size() < max_waiting_ || closed_ || failure_; });
  if (failure_) {
    std::rethrow_exception(failure_);
  }
  if (closed_) {
    throw std::logic_error("GroupCommitter::submit after close()");
  }
  waiting_.push_back({std::move(batch), std::move(on_durable)});
  not_empty_.notify_one();
}

void GroupCommitter::close() {
  const std::lock_guard lock(mutex_);
  closed_ = true;
  not_empty_.notify_all();
  not_full_.notify_all();
}

void GroupCommitter::join() {
  close();
  if (thread_.joinable()) {
    thread_.join();
  }
  const std::lock_guard lock(mutex_);
  if (failure_) {
    std::rethrow_exception(failure_);
  }
}

std::exception_ptr GroupCommitter::failure() const {
  const std::lock_guard lock(mutex_);
  return failure_;
}

std::uint64_t GroupCommitter::transactions() const {
  const std::lock_guard lock(mutex_);
  return transactions_;
}

std::uint64_t GroupCommitter::batches() const {
  const std::lock_guard lock(mutex_);
  return batches_;
}

void GroupCommitter::run() {
  std::vector<Durable> durable;
  for (;;) {
    StoreBatch merged;
    durable.clear();
    {
      std::unique_lock lock(mutex_);
      not_empty_.wait(lock, [this] { return !waiting_.empty() || closed_; });
      if (waiting_.empty()) {
        return;  // closed, and everything submitted is committed
      }
      // Everything that waits goes into this transaction, in submission order.
      for (Submitted& item : waiting_) {
        append(merged.reports, std::move(item.batch.reports));
        append(merged.tracks, std::move(item.batch.tracks));
        append(merged.events, std::move(item.batch.events));
        append(merged.residuals, std::move(item.batch.residuals));
        durable.push_back(std::move(item.on_durable));
      }
      waiting_.clear();
      not_full_.notify_all();
    }
    try {
      const auto start = std::chrono::steady_clock::now();
      if (!merged.empty()) {
        store_.commit(merged);
      }
      const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
      if (on_committed_) {
        on_committed_(merged, took.count());
      }
      for (const Durable& on_durable : durable) {
        if (on_durable) {
          on_durable();
        }
      }
    } catch (...) {
      const std::lock_guard lock(mutex_);
      failure_ = std::current_exception();
      closed_ = true;
      waiting_.clear();  // never committed, never reported
      not_full_.notify_all();
      return;
    }
    const std::lock_guard lock(mutex_);
    ++transactions_;
    batches_ += durable.size();
  }
}

}  // namespace argus::store
