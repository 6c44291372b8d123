#pragma once
// RAII over Cyclone DDS entities: each class owns one dds_entity_t, is move-only, and
// dds_delete()s it in its destructor.
//
// Lifetime: Cyclone deletes an entity's children with it (deleting a Participant deletes its
// topics, readers, writers, waitsets). Destroying children first is the normal order; destroying
// the Participant first is also safe (the children's own dds_delete then fails harmlessly and is
// ignored), but their handles are dead from then on.
//
// Threads: Cyclone's C API is thread-safe; one Reader should still be taken from one thread
// (the daemon's waitset thread), since a reader lends out one buffer at a time.
//
// Status masks: wait_for_readers() / wait_for_writers() wait on the entity's own status
// condition and set its status mask to the matched status; an application that attaches a
// Reader or Writer itself (not its read condition) to a WaitSet sets the mask it needs again.
#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "argus/bus/error.hpp"
#include "argus/bus/qos.hpp"

namespace argus::bus {

class Entity {
 public:
  Entity() = default;
  // Takes ownership of `handle`, which must be a valid entity (use check() on creation).
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity();
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept;
  Entity& operator=(Entity&& other) noexcept;

  dds_entity_t handle() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }

 private:
  dds_entity_t handle_ = 0;
};

// A domain participant. The domain id comes from the caller; everything else (interfaces,
// discovery, security) from the Cyclone XML named by the environment variable CYCLONEDDS_URI
// (deploy/cyclonedds-*.xml).
class Participant : public Entity {
 public:
  explicit Participant(dds_domainid_t domain_id);
};

class Topic : public Entity {
 public:
  // `descriptor` is idlc's argus_X_desc. Creating the same topic (name and type) again in one
  // participant is allowed and yields another handle to it.
  Topic(const Participant& participant, const dds_topic_descriptor_t& descriptor,
        const std::string& name);
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// Untyped writer: the typed endpoints (endpoints.hpp) write idlc samples through it.
class Writer : public Entity {
 public:
  Writer(const Participant& participant, const Topic& topic, const Qos& qos);

  // dds_write of one idlc sample; throws DdsError (TIMEOUT when reliable readers lag longer
  // than the QoS's max blocking time).
  void write(const void* sample) const;
  // Sends at once what write batching (set_write_batching) still holds for this writer; a
  // no-op without batching.
  void flush() const;

  std::uint32_t matched_readers() const;
  // Blocks until at least `count` readers match, or `timeout` passes. True when they did.
  bool wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const;
  // Blocks until every matched reliable reader acknowledged everything written so far
  // (flush, then dds_wait_for_acks). True when they did, false on timeout.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) const;
};

// Cyclone's write batching, for the whole process and the writers created after the call
// (Cyclone 0.10 reads the setting when it creates a writer): writes are packed into shared
// datagrams, sent when one is full or on Writer::flush, instead of one datagram per write.
// Worth it for bulk producers (argus replay: measured in tools/bench/dds_layer_bench, one
// datagram per write costs a system call and a loopback delivery each, ~20 us on a 2-core VM);
// not for argusd, whose reports should leave at once.
void set_write_batching(bool enabled);
// How many writes a batching producer lets accumulate at most before it flushes (argus replay,
// tools/bench/dds_layer_bench): a full datagram goes out anyway, so this only bounds how long
// the tail of a burst waits.
inline constexpr std::size_t kWritesPerFlush = 256;

// Triggers while its reader holds samples (any sample, view and instance state): attach it to a
// WaitSet and take until the reader is empty.
class ReadCondition : public Entity {
 public:
  ReadCondition() = default;
  explicit ReadCondition(dds_entity_t reader);
};

// Counters of a reader, cumulative since its creation (DESIGN.md: count anything dropped).
struct ReaderStatus {
  std::uint32_t matched_writers = 0;
  std::uint32_t alive_writers = 0;      // writers whose liveliness lease holds
  std::uint32_t not_alive_writers = 0;  // matched, lease expired: a dead or hung producer
  std::uint32_t samples_lost = 0;       // never received (e.g. best-effort gaps)
  std::uint32_t samples_rejected = 0;   // received, refused by resource limits
  std::uint32_t incompatible_qos = 0;   // writers that did not match because of their QoS
};

// Untyped reader: the typed endpoints take idlc samples through take_each().
class Reader : public Entity {
 public:
  Reader(const Participant& participant, const Topic& topic, const Qos& qos);

  const ReadCondition& read_condition() const { return read_condition_; }
  ReaderStatus status() const;
  // Blocks until at least `count` writers match, or `timeout` passes. True when they did.
  bool wait_for_writers(std::uint32_t count, std::chrono::nanoseconds timeout) const;

  // Takes up to `max_samples` samples (all states), lent by Cyclone in chunks (dds_take with a
  // null buffer), calls on_sample(const void* sample, const dds_sample_info_t& info) for each,
  // and returns every loan even if on_sample throws. The sample is valid only during the call;
  // invalid samples (info.valid_data false: lifecycle notifications) are passed too.
  // Returns the number of samples taken.
  template <class OnSample>
  std::size_t take_each(std::size_t max_samples, OnSample&& on_sample) const;

 private:
  static constexpr std::size_t kChunk = 64;
  class Loan;

  ReadCondition read_condition_;  // destroyed before the reader (members before the base)
};

// RAII of one dds_take loan: returned on destruction.
class Reader::Loan {
 public:
  Loan(dds_entity_t reader, std::size_t max_samples);
  ~Loan();
  Loan(const Loan&) = delete;
  Loan& operator=(const Loan&) = delete;
  std::size_t size() const { return count_; }
  const void* sample(std::size_t i) const { return samples_[i]; }
  const dds_sample_info_t& info(std::size_t i) const { return infos_[i]; }

 private:
  dds_entity_t reader_;
  void* samples_[kChunk] = {};
  dds_sample_info_t infos_[kChunk] = {};
  std::size_t count_ = 0;
};

template <class OnSample>
std::size_t Reader::take_each(std::size_t max_samples, OnSample&& on_sample) const {
  std::size_t taken = 0;
  while (taken < max_samples) {
    const std::size_t want = std::min(kChunk, max_samples - taken);
    Loan loan(handle(), want);
    for (std::size_t i = 0; i < loan.size(); ++i) {
      on_sample(loan.sample(i), loan.info(i));
    }
    taken += loan.size();
    if (loan.size() < want) {
      break;  // the reader is empty
    }
  }
  return taken;
}

}  // namespace argus::bus
