#pragma once
// Typed endpoints of the four Argus topics (DESIGN.md, "DDS contract"): writers take records,
// readers return records or ConversionErrors. QoS comes from qos.hpp, conversion from
// convert.hpp.
//
//   bus::Participant participant(domain_id);
//   bus::OrbitStateReader states(participant);
//   bus::GuardCondition stop(participant);
//   bus::WaitSet waitset(participant);
//   waitset.attach(states.read_condition());
//   waitset.attach(stop);
//   for (;;) {
//     const bus::Triggered triggered = waitset.wait(std::chrono::seconds(1));
//     if (triggered.contains(stop)) break;
//     for (auto& result : states.take()) { ... std::get_if<io::StateRecord>(&result) ... }
//   }
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "argus.h"
#include "argus/bus/convert.hpp"
#include "argus/bus/entity.hpp"
#include "argus/bus/qos.hpp"
#include "argus/bus/shard.hpp"

namespace argus::bus {

// Topic names of the contract. Valid C identifiers, so that every DDS vendor accepts them
// (Cyclone refuses '.' and ':' in topic names).
inline constexpr const char* kOrbitStateTopic = "argus_OrbitState";
inline constexpr const char* kManeuverReportTopic = "argus_ManeuverReport";
inline constexpr const char* kTrackEventTopic = "argus_TrackEvent";
inline constexpr const char* kElementSetTopic = "argus_ElementSet";

struct EndpointOptions {
  std::string topic_name;               // empty: the contract's topic name
  std::vector<std::string> partitions;  // empty: the default partition
  // Writers only: how many records per instance the transient-local history keeps for readers
  // that join late or restart (the durability service's keep-last depth); 0 = the topic's QoS
  // (qos.hpp). Each kept record costs memory for as long as the writer lives (about 4 kB in
  // Cyclone 0.10, whose serializer allocates in 4 kB blocks), so a producer of a whole catalog's
  // history trades late-joiner depth for memory.
  std::int32_t durable_depth = 0;
  // Readers of the OD topics (OrbitState, ElementSet) only: take only the objects of this
  // shard (shard.hpp), through a content filter on the reader's own topic entity, so the other
  // shards' samples never reach the reader's history. Empty: every object.
  std::optional<Shard> shard;
  // Readers of the OD topics only: the KEEP_ALL history's bound in samples; 0 = the topic's
  // (qos::kOrbitStateReaderMaxSamples). At the bound the reader refuses samples, and reliable
  // writers hold them back until it takes (tests use a small bound to see that happen).
  std::int32_t max_samples = 0;
};

// What a typed reader saw besides records, cumulative since its creation.
struct TakeCounters {
  std::uint64_t records = 0;            // valid samples converted to records
  std::uint64_t conversion_errors = 0;  // valid samples that became ConversionErrors
  // Instances seen NOT_ALIVE_DISPOSED / NOT_ALIVE_NO_WRITERS, once per instance per take()
  // (DDS-NOTES.md: a dispose arrives as an invalid sample or only as the instance state).
  std::uint64_t disposed_instances = 0;
  std::uint64_t writerless_instances = 0;
};

namespace detail {

struct OrbitStateTopic {
  using Record = io::StateRecord;
  using Wire = argus_OrbitState;
  using Sample = OrbitStateSample;
  static const dds_topic_descriptor_t& descriptor() { return argus_OrbitState_desc; }
  static constexpr const char* kName = kOrbitStateTopic;
  static Qos writer_qos() { return qos::orbit_states_writer(); }
  static Qos reader_qos() { return qos::orbit_states_reader(); }
  static const char* shard_key(const Wire& sample) { return sample.object_id; }
};

struct ManeuverReportTopic {
  using Record = io::ManeuverReport;
  using Wire = argus_ManeuverReport;
  using Sample = ManeuverReportSample;
  static const dds_topic_descriptor_t& descriptor() { return argus_ManeuverReport_desc; }
  static constexpr const char* kName = kManeuverReportTopic;
  static Qos writer_qos() { return qos::maneuver_reports_writer(); }
  static Qos reader_qos() { return qos::maneuver_reports_reader(); }
};

struct TrackEventTopic {
  using Record = io::TrackEvent;
  using Wire = argus_TrackEvent;
  using Sample = TrackEventSample;
  static const dds_topic_descriptor_t& descriptor() { return argus_TrackEvent_desc; }
  static constexpr const char* kName = kTrackEventTopic;
  static Qos writer_qos() { return qos::track_events_writer(); }
  static Qos reader_qos() { return qos::track_events_reader(); }
};

// Element sets are ODs too (mean elements instead of a state): the same QoS as OrbitState.
struct ElementSetTopic {
  using Record = ElementSetRecord;
  using Wire = argus_ElementSet;
  using Sample = ElementSetSample;
  static const dds_topic_descriptor_t& descriptor() { return argus_ElementSet_desc; }
  static constexpr const char* kName = kElementSetTopic;
  static Qos writer_qos() { return qos::orbit_states_writer(); }
  static Qos reader_qos() { return qos::orbit_states_reader(); }
  static const char* shard_key(const Wire& sample) { return sample.object_id; }
};

}  // namespace detail

template <class TopicTraits>
class TypedWriter {
 public:
  using Record = typename TopicTraits::Record;

  explicit TypedWriter(const Participant& participant, const EndpointOptions& options = {});

  // Throws EncodeError (the record does not fit the IDL) or DdsError (e.g. TIMEOUT when
  // reliable readers lag beyond qos::kMaxBlocking).
  void write(const Record& record) const;
  // write(), again while readers hold the writer back: a KEEP_ALL writer (the OD producers,
  // qos.hpp) blocks while its readers lag and fails with TIMEOUT after qos::kMaxBlocking, which
  // is back-pressure, not a loss. Tries for up to `patience` in all, then throws that TIMEOUT.
  // Returns how many writes timed out before this one went.
  std::uint32_t write_with_back_pressure(const Record& record,
                                         std::chrono::nanoseconds patience) const;
  // See Writer: matched readers, and acknowledgment of everything written so far.
  bool wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return writer_.wait_for_readers(count, timeout);
  }
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
    return writer_.wait_for_acknowledgments(timeout);
  }
  std::uint32_t matched_readers() const { return writer_.matched_readers(); }
  // See Writer::flush (write batching).
  void flush() const { writer_.flush(); }
  const Writer& writer() const { return writer_; }

 private:
  Topic topic_;
  Writer writer_;
};

template <class TopicTraits>
class TypedReader {
 public:
  using Record = typename TopicTraits::Record;
  using Result = Converted<Record>;

  explicit TypedReader(const Participant& participant, const EndpointOptions& options = {});

  // Takes up to `max_samples` samples. Each valid sample becomes a record or a
  // ConversionError; lifecycle-only samples (valid_data false) yield nothing but are counted.
  std::vector<Result> take(std::size_t max_samples = 4096);
  // The same into `results` (cleared first), whose capacity a loop that takes again and again
  // keeps: a fresh vector per take grew by reallocation, and past glibc's mmap threshold (a
  // few hundred records) each growth mapped and faulted in new pages, the largest cost of a
  // DDS reader in tools/bench/dds_layer_bench. Returns results.size().
  std::size_t take(std::size_t max_samples, std::vector<Result>& results);

  // Attach this to a WaitSet; it triggers while samples wait.
  const ReadCondition& read_condition() const { return reader_.read_condition(); }
  bool wait_for_writers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return reader_.wait_for_writers(count, timeout);
  }
  ReaderStatus status() const { return reader_.status(); }
  const TakeCounters& counters() const { return counters_; }
  const Reader& reader() const { return reader_; }

 private:
  // On the heap: the content filter keeps a pointer to it, which must survive a move.
  std::unique_ptr<const Shard> shard_;
  Topic topic_;
  Reader reader_;
  TakeCounters counters_;
};

using OrbitStateWriter = TypedWriter<detail::OrbitStateTopic>;
using OrbitStateReader = TypedReader<detail::OrbitStateTopic>;
using ManeuverReportWriter = TypedWriter<detail::ManeuverReportTopic>;
using ManeuverReportReader = TypedReader<detail::ManeuverReportTopic>;
using TrackEventWriter = TypedWriter<detail::TrackEventTopic>;
using TrackEventReader = TypedReader<detail::TrackEventTopic>;
using ElementSetWriter = TypedWriter<detail::ElementSetTopic>;
using ElementSetReader = TypedReader<detail::ElementSetTopic>;

// What OrbitStateReader::take() returns per sample.
using TakeResult = OrbitStateReader::Result;

// Defined in endpoints.cpp for the three topics.
extern template class TypedWriter<detail::OrbitStateTopic>;
extern template class TypedReader<detail::OrbitStateTopic>;
extern template class TypedWriter<detail::ManeuverReportTopic>;
extern template class TypedReader<detail::ManeuverReportTopic>;
extern template class TypedWriter<detail::TrackEventTopic>;
extern template class TypedReader<detail::TrackEventTopic>;
extern template class TypedWriter<detail::ElementSetTopic>;
extern template class TypedReader<detail::ElementSetTopic>;

}  // namespace argus::bus
