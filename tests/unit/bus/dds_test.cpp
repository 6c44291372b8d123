// The RAII layer and typed endpoints over real Cyclone DDS on loopback (CYCLONEDDS_URI and
// ARGUS_TEST_DOMAIN come from tests/unit/bus/CMakeLists.txt). Waits have generous timeouts that
// only guard against hangs; nothing asserts on how long anything took.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "argus/bus/endpoints.hpp"
#include "argus/bus/waitset.hpp"
#include "bus_test_records.hpp"
#include "bus_test_support.hpp"

namespace argus::bus {
namespace {

using testing::make_event;
using testing::make_report;
using testing::make_state;
using testing::test_domain;
using testing::unique_topic;

constexpr std::chrono::seconds kPatience{60};

EndpointOptions on_topic(const std::string& name) {
  EndpointOptions options;
  options.topic_name = unique_topic(name);
  return options;
}

// Takes from `reader` (through a waitset on its read condition) until `wanted` results arrived
// or a wait of kPatience brings nothing new.
template <class Reader>
std::vector<typename Reader::Result> take_until(const Participant& participant, Reader& reader,
                                                std::size_t wanted) {
  WaitSet waitset(participant);
  waitset.attach(reader.read_condition());
  std::vector<typename Reader::Result> results;
  while (results.size() < wanted) {
    if (waitset.wait(kPatience).empty()) {
      break;
    }
    for (auto& result : reader.take()) {
      results.push_back(std::move(result));
    }
  }
  return results;
}

TEST(BusDdsError, CarriesTheReturnCodeAndTheCall) {
  try {
    check(DDS_RETCODE_TIMEOUT, "dds_wait_for_acks");
    FAIL() << "check() accepted an error code";
  } catch (const DdsError& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_TIMEOUT);
    EXPECT_EQ(e.call(), "dds_wait_for_acks");
    EXPECT_EQ(std::string(e.what()),
              "dds_wait_for_acks: Timeout (" + std::to_string(DDS_RETCODE_TIMEOUT) + ")");
  }
  EXPECT_EQ(check(42, "a handle"), 42);
}

TEST(BusDdsError, FromAnImpossibleDomain) {
  // Domain 500000 maps to UDP ports beyond 65535 (RTPS port mapping PB + DG * domain): Cyclone
  // refuses to create the participant.
  try {
    const Participant participant(500000);
    FAIL() << "a participant on domain 500000 was created";
  } catch (const DdsError& e) {
    EXPECT_LT(e.code(), 0);
    EXPECT_EQ(e.call(), "dds_create_participant");
  }
}

TEST(BusDdsError, FromAnInvalidTopicName) {
  const Participant participant(test_domain());
  try {
    const Topic topic(participant, argus_OrbitState_desc, "argus::OrbitState");
    FAIL() << "Cyclone accepted ':' in a topic name";
  } catch (const DdsError& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_BAD_PARAMETER);
    EXPECT_NE(e.call().find("dds_create_topic"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("Bad Parameter"), std::string::npos);
  }
}

TEST(BusDdsError, FromWritingAnEnumOutOfRange) {
  // Cyclone's serializer refuses what the IDL cannot carry: the untyped Writer reports it.
#if defined(__SANITIZE_ADDRESS__)
  // Found by trying: Cyclone 0.10.2 leaks its serialization buffer (256 bytes) on a refused
  // write, which LeakSanitizer reports at exit.
  GTEST_SKIP() << "Cyclone 0.10.2 leaks on a refused dds_write";
#endif
  const Participant participant(test_domain());
  const Topic topic(participant, argus_OrbitState_desc, unique_topic("bad_enum"));
  const Writer writer(participant, topic, qos::orbit_states_writer());
  const OrbitStateSample sample(make_state(0, 0));
  argus_OrbitState wire = sample.get();
  const std::int32_t bad_frame = 17;
  std::memcpy(&wire.frame, &bad_frame, sizeof bad_frame);
  try {
    writer.write(&wire);
    FAIL() << "an out-of-range enum was written";
  } catch (const DdsError& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_BAD_PARAMETER);
    EXPECT_EQ(e.call(), "dds_write");
  }
}

TEST(BusEntities, AreMoveOnlyOwners) {
  Participant participant(test_domain());
  const dds_entity_t handle = participant.handle();
  EXPECT_GT(handle, 0);
  Participant moved(std::move(participant));
  EXPECT_EQ(moved.handle(), handle);
  EXPECT_FALSE(participant);  // NOLINT(bugprone-use-after-move): checking the moved-from state
  {
    GuardCondition guard(moved);
    const dds_entity_t guard_handle = guard.handle();
    EXPECT_GE(dds_get_parent(guard_handle), 0);
    GuardCondition other(std::move(guard));
    EXPECT_EQ(other.handle(), guard_handle);
  }
  // The destructor deleted the guard condition; the participant lives on.
  EXPECT_GE(dds_get_parent(moved.handle()), 0);
}

TEST(BusWaitSet, WakesOnAGuardConditionFromAnotherThread) {
  const Participant participant(test_domain());
  const GuardCondition stop(participant);
  const OrbitStateReader reader(participant, on_topic("guard"));
  WaitSet waitset(participant);
  waitset.attach(stop);
  waitset.attach(reader.read_condition());
  EXPECT_TRUE(waitset.wait(std::chrono::nanoseconds(0)).empty());  // nothing pending

  std::thread signaller([&] { stop.trigger(); });
  const Triggered triggered = waitset.wait(kPatience);
  signaller.join();
  EXPECT_TRUE(triggered.contains(stop));
  EXPECT_FALSE(triggered.contains(reader.read_condition()));
  EXPECT_TRUE(stop.take());   // was triggered, now reset
  EXPECT_FALSE(stop.take());  // stays reset
  EXPECT_TRUE(waitset.wait(std::chrono::nanoseconds(0)).empty());
}

TEST(BusWaitSet, WakesOnData) {
  const Participant participant(test_domain());
  const EndpointOptions options = on_topic("wake");
  OrbitStateReader reader(participant, options);
  const OrbitStateWriter writer(participant, options);
  const GuardCondition stop(participant);
  WaitSet waitset(participant);
  waitset.attach(reader.read_condition());
  waitset.attach(stop);
  ASSERT_TRUE(writer.wait_for_readers(1, kPatience));

  const io::StateRecord sent = make_state(4, 2);
  writer.write(sent);
  const Triggered triggered = waitset.wait(kPatience);
  EXPECT_TRUE(triggered.contains(reader.read_condition()));
  EXPECT_FALSE(triggered.contains(stop));
  const std::vector<TakeResult> results = reader.take();
  ASSERT_EQ(results.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<io::StateRecord>(results[0]));
  testing::expect_same_state(sent, std::get<io::StateRecord>(results[0]));
  // Taken: the read condition no longer triggers.
  EXPECT_TRUE(waitset.wait(std::chrono::nanoseconds(0)).empty());
}

TEST(BusOrbitStates, ThousandCrossLoopbackWithNothingLost) {
  // 50 objects x 20 ODs from another process: every OD arrives once, bit for bit. The peer
  // writes them all before we take any (it only waits for acknowledgments), so this also shows
  // that a writer running ahead of its reader loses nothing (KEEP_ALL, qos.hpp).
  constexpr int kObjects = 50;
  constexpr int kPerObject = 20;
  constexpr std::size_t kTotal = std::size_t{kObjects} * kPerObject;
  const Participant participant(test_domain());
  const std::string topic = unique_topic("thousand");
  EndpointOptions options;
  options.topic_name = topic;
  OrbitStateReader reader(participant, options);
  testing::PeerProcess peer(
      {"states", topic, std::to_string(kObjects), std::to_string(kPerObject)});

  const auto results = take_until(participant, reader, kTotal);
  EXPECT_EQ(peer.read_line(), "done");
  EXPECT_EQ(peer.wait(), 0);

  std::map<std::string, std::set<std::uint64_t>> seen;
  for (const TakeResult& result : results) {
    ASSERT_TRUE(std::holds_alternative<io::StateRecord>(result))
        << std::get<ConversionError>(result).reason;
    const auto& record = std::get<io::StateRecord>(result);
    EXPECT_TRUE(seen[record.object_id].insert(record.od_sequence).second)
        << "duplicate " << record.object_id << " #" << record.od_sequence;
    const int object = std::stoi(record.object_id.substr(1)) - 10000;
    const int sequence = static_cast<int>(record.od_sequence) - 1;
    testing::expect_same_state(make_state(object, sequence), record);
  }
  EXPECT_EQ(results.size(), kTotal);
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kObjects));
  for (const auto& [object_id, sequences] : seen) {
    EXPECT_EQ(sequences.size(), static_cast<std::size_t>(kPerObject)) << object_id;
  }
  EXPECT_EQ(reader.counters().records, std::uint64_t{kTotal});
  EXPECT_EQ(reader.counters().conversion_errors, 0u);
  const ReaderStatus status = reader.status();
  EXPECT_EQ(status.samples_lost, 0u);
  EXPECT_EQ(status.samples_rejected, 0u);
  EXPECT_EQ(status.incompatible_qos, 0u);
}

TEST(BusOrbitStates, LateReaderGetsTheProducersHistory) {
  // The daemon-restart case: the producer wrote 3 objects x 20 ODs before any reader existed.
  // With Cyclone's default durability-service depth (1) only the last OD of each object would
  // arrive (DDS-NOTES.md); qos::orbit_states_writer() keeps kOrbitStateDepth.
  constexpr int kObjects = 3;
  constexpr int kPerObject = 20;
  constexpr std::size_t kTotal = std::size_t{kObjects} * kPerObject;
  const std::string topic = unique_topic("late_states");
  testing::PeerProcess peer(
      {"late-states", topic, std::to_string(kObjects), std::to_string(kPerObject)});
  ASSERT_EQ(peer.read_line(), "ready");

  const Participant participant(test_domain());
  EndpointOptions options;
  options.topic_name = topic;
  OrbitStateReader reader(participant, options);
  const auto results = take_until(participant, reader, kTotal);
  peer.close_stdin();
  EXPECT_EQ(peer.wait(), 0);

  ASSERT_EQ(results.size(), kTotal);
  std::map<std::string, std::uint64_t> last_sequence;
  for (const TakeResult& result : results) {
    ASSERT_TRUE(std::holds_alternative<io::StateRecord>(result));
    const auto& record = std::get<io::StateRecord>(result);
    // Per object, in the order written.
    EXPECT_GT(record.od_sequence, last_sequence[record.object_id]);
    last_sequence[record.object_id] = record.od_sequence;
    const int object = std::stoi(record.object_id.substr(1)) - 10000;
    testing::expect_same_state(make_state(object, static_cast<int>(record.od_sequence) - 1),
                               record);
  }
}

TEST(BusOrbitStates, ADurableDepthBoundsWhatALateReaderGets) {
  // EndpointOptions::durable_depth (argus replay --durable-depth): the producer keeps only the
  // last 5 of each object's 20 ODs for late joiners, which is what bounds a catalog replay's
  // memory. The late reader gets exactly those, in order, and nothing older.
  constexpr int kObjects = 3;
  constexpr int kPerObject = 20;
  constexpr int kDurableDepth = 5;
  const std::string topic = unique_topic("durable_depth");
  testing::PeerProcess peer({"late-states", topic, std::to_string(kObjects),
                             std::to_string(kPerObject), std::to_string(kDurableDepth)});
  ASSERT_EQ(peer.read_line(), "ready");

  const Participant participant(test_domain());
  EndpointOptions options;
  options.topic_name = topic;
  OrbitStateReader reader(participant, options);
  auto results = take_until(participant, reader, std::size_t{kObjects} * kDurableDepth);
  // Anything beyond the depth would have come in the same burst; give it a moment anyway.
  WaitSet waitset(participant);
  waitset.attach(reader.read_condition());
  if (!waitset.wait(std::chrono::milliseconds(500)).empty()) {
    for (auto& result : reader.take()) results.push_back(std::move(result));
  }
  peer.close_stdin();
  EXPECT_EQ(peer.wait(), 0);

  ASSERT_EQ(results.size(), std::size_t{kObjects} * kDurableDepth);
  std::map<std::string, std::vector<std::uint64_t>> sequences;
  for (const TakeResult& result : results) {
    ASSERT_TRUE(std::holds_alternative<io::StateRecord>(result));
    const auto& record = std::get<io::StateRecord>(result);
    sequences[record.object_id].push_back(record.od_sequence);
  }
  ASSERT_EQ(sequences.size(), std::size_t{kObjects});
  const std::vector<std::uint64_t> last_five{16, 17, 18, 19, 20};
  for (const auto& [object_id, received] : sequences) {
    EXPECT_EQ(received, last_five) << object_id;
  }
}

TEST(BusEndpoints, ANegativeDurableDepthIsRefused) {
  const Participant participant(test_domain());
  EndpointOptions options;
  options.topic_name = unique_topic("negative_depth");
  options.durable_depth = -1;
  EXPECT_THROW(OrbitStateWriter(participant, options), std::invalid_argument);
}

TEST(BusOrbitStates, ACrashedProducerLosesItsLiveliness) {
  // qos::kLivelinessLease: a producer killed with SIGKILL (no goodbye on the wire) stops
  // asserting its AUTOMATIC liveliness; the reader's alive count drops once the lease expires
  // (or the writer is unmatched when its participant's lease expires, whichever comes first).
  const std::string topic = unique_topic("liveliness");
  const Participant participant(test_domain());
  EndpointOptions options;
  options.topic_name = topic;
  OrbitStateReader reader(participant, options);
  testing::PeerProcess peer({"one-state", topic});
  ASSERT_EQ(take_until(participant, reader, 1).size(), 1u);
  ASSERT_EQ(peer.read_line(), "written");
  EXPECT_EQ(reader.status().alive_writers, 1u);

  peer.kill_hard();
  EXPECT_EQ(peer.wait(), -1);
  // Wake on the reader's liveliness-changed status (reading the status resets its trigger).
  ASSERT_GE(dds_set_status_mask(reader.reader().handle(), DDS_LIVELINESS_CHANGED_STATUS), 0);
  WaitSet waitset(participant);
  waitset.attach(reader.reader());
  ReaderStatus status = reader.status();
  while (status.alive_writers > 0 && !waitset.wait(kPatience).empty()) {
    status = reader.status();
  }
  EXPECT_EQ(status.alive_writers, 0u);
}

TEST(BusManeuverReports, LateSubscriberGetsTheReportsWrittenBeforeIt) {
  constexpr int kReports = 6;
  const std::string topic = unique_topic("late_reports");
  testing::PeerProcess peer({"late-reports", topic, std::to_string(kReports)});
  ASSERT_EQ(peer.read_line(), "ready");

  const Participant participant(test_domain());
  EndpointOptions options;
  options.topic_name = topic;
  ManeuverReportReader reader(participant, options);
  const auto results = take_until(participant, reader, kReports);
  peer.close_stdin();
  EXPECT_EQ(peer.wait(), 0);

  ASSERT_EQ(results.size(), static_cast<std::size_t>(kReports));
  std::map<std::string, io::ManeuverReport> by_id;
  for (const auto& result : results) {
    ASSERT_TRUE(std::holds_alternative<io::ManeuverReport>(result))
        << std::get<ConversionError>(result).reason;
    const auto& report = std::get<io::ManeuverReport>(result);
    by_id.emplace(report.report_id, report);
  }
  for (int i = 0; i < kReports; ++i) {
    const io::ManeuverReport expected = make_report(i);
    ASSERT_EQ(by_id.count(expected.report_id), 1u) << expected.report_id;
    testing::expect_same_report(expected, by_id.at(expected.report_id));
  }
}

TEST(BusManeuverReports, ReissuedReportReplacesTheEarlierVersion) {
  // Keep-last 1 per report_id: a late joiner sees the newest version only.
  const Participant participant(test_domain());
  const EndpointOptions options = on_topic("reissue");
  const ManeuverReportWriter writer(participant, options);
  io::ManeuverReport report = make_report(3);
  ASSERT_FALSE(report.confirmed);
  writer.write(report);
  report.confirmed = true;
  writer.write(report);
  writer.write(make_report(4));

  ManeuverReportReader reader(participant, options);
  const auto results = take_until(participant, reader, 2);
  ASSERT_EQ(results.size(), 2u);
  std::map<std::string, bool> confirmed;
  for (const auto& result : results) {
    ASSERT_TRUE(std::holds_alternative<io::ManeuverReport>(result));
    const auto& r = std::get<io::ManeuverReport>(result);
    confirmed[r.report_id] = r.confirmed;
  }
  EXPECT_TRUE(confirmed.at(report.report_id));
}

TEST(BusTrackEvents, ExchangeExactly) {
  const Participant participant(test_domain());
  const EndpointOptions options = on_topic("events");
  TrackEventReader reader(participant, options);
  const TrackEventWriter writer(participant, options);
  ASSERT_TRUE(writer.wait_for_readers(1, kPatience));
  constexpr int kEvents = 30;
  for (int i = 0; i < kEvents; ++i) {
    writer.write(make_event(i));
  }
  ASSERT_TRUE(writer.wait_for_acknowledgments(kPatience));
  const auto results = take_until(participant, reader, kEvents);
  ASSERT_EQ(results.size(), static_cast<std::size_t>(kEvents));
  const ReaderStatus status = reader.status();
  EXPECT_EQ(status.matched_writers, 1u);
  EXPECT_EQ(status.alive_writers, 1u);
  EXPECT_EQ(status.not_alive_writers, 0u);
  // One instance per object id; within an instance, in the order written.
  std::map<std::string, std::vector<io::TrackEvent>> by_object;
  for (const auto& result : results) {
    ASSERT_TRUE(std::holds_alternative<io::TrackEvent>(result));
    const auto& event = std::get<io::TrackEvent>(result);
    by_object[event.object_id].push_back(event);
  }
  std::map<std::string, std::vector<io::TrackEvent>> expected;
  for (int i = 0; i < kEvents; ++i) {
    const io::TrackEvent event = make_event(i);
    expected[event.object_id].push_back(event);
  }
  ASSERT_EQ(by_object.size(), expected.size());
  for (const auto& [object_id, events] : expected) {
    ASSERT_EQ(by_object[object_id].size(), events.size()) << object_id;
    for (std::size_t k = 0; k < events.size(); ++k) {
      testing::expect_same_event(events[k], by_object[object_id][k]);
    }
  }
}

TEST(BusOrbitStates, ABadSampleOnTheWireBecomesAConversionError) {
  // A peer that sends NaN (Cyclone serializes it; the IDL has no notion of finiteness): the
  // reader returns a ConversionError for it and goes on with the next sample.
  const Participant participant(test_domain());
  const EndpointOptions options = on_topic("bad_wire");
  OrbitStateReader reader(participant, options);
  const Topic topic(participant, argus_OrbitState_desc, options.topic_name);
  const Writer raw(participant, topic, qos::orbit_states_writer());
  ASSERT_TRUE(raw.wait_for_readers(1, kPatience));

  const io::StateRecord bad_record = make_state(7, 0);
  const OrbitStateSample bad(bad_record);
  argus_OrbitState wire = bad.get();
  wire.position_m[0] = std::nan("");
  raw.write(&wire);
  const io::StateRecord good = make_state(8, 0);
  raw.write(&OrbitStateSample(good).get());

  const auto results = take_until(participant, reader, 2);
  ASSERT_EQ(results.size(), 2u);
  ASSERT_TRUE(std::holds_alternative<ConversionError>(results[0]));
  const auto& error = std::get<ConversionError>(results[0]);
  EXPECT_EQ(error.reason, "non-finite");
  EXPECT_EQ(error.object_id, bad_record.object_id);
  ASSERT_TRUE(std::holds_alternative<io::StateRecord>(results[1]));
  testing::expect_same_state(good, std::get<io::StateRecord>(results[1]));
  EXPECT_EQ(reader.counters().conversion_errors, 1u);
  EXPECT_EQ(reader.counters().records, 1u);
}

TEST(BusOrbitStates, DisposeIsCountedNotReturned) {
  // DDS-NOTES.md: a dispose arrives as an invalid sample, or only as the instance state of
  // samples not yet taken. Both are counted; neither yields a record.
  const Participant participant(test_domain());
  const EndpointOptions options = on_topic("dispose");
  OrbitStateReader reader(participant, options);
  const Topic topic(participant, argus_OrbitState_desc, options.topic_name);
  const Writer raw(participant, topic, qos::orbit_states_writer());
  ASSERT_TRUE(raw.wait_for_readers(1, kPatience));

  const OrbitStateSample first(make_state(1, 0));
  raw.write(&first.get());
  ASSERT_EQ(take_until(participant, reader, 1).size(), 1u);
  ASSERT_GE(dds_dispose(raw.handle(), &first.get()), 0);  // after its data was taken
  const OrbitStateSample second(make_state(2, 0));
  raw.write(&second.get());
  ASSERT_GE(dds_dispose(raw.handle(), &second.get()), 0);  // before its data is taken
  ASSERT_TRUE(raw.wait_for_acknowledgments(kPatience));

  const auto results = reader.take();
  ASSERT_EQ(results.size(), 1u);  // object 2's OD; object 1's dispose has no data
  EXPECT_TRUE(std::holds_alternative<io::StateRecord>(results[0]));
  EXPECT_EQ(reader.counters().disposed_instances, 2u);
}

TEST(BusPartitions, SeparateShards) {
  const Participant participant(test_domain());
  EndpointOptions shard_a = on_topic("shards");
  shard_a.partitions = {"shard-a"};
  EndpointOptions shard_b = shard_a;
  shard_b.partitions = {"shard-b"};
  EndpointOptions all = shard_a;
  all.partitions = {"shard-*"};
  OrbitStateReader reader_all(participant, all);
  OrbitStateReader reader_b(participant, shard_b);
  const OrbitStateWriter writer_a(participant, shard_a);
  ASSERT_TRUE(writer_a.wait_for_readers(1, kPatience));
  writer_a.write(make_state(5, 0));
  ASSERT_TRUE(writer_a.wait_for_acknowledgments(kPatience));
  EXPECT_EQ(take_until(participant, reader_all, 1).size(), 1u);
  EXPECT_EQ(writer_a.matched_readers(), 1u);  // reader_b does not match
  EXPECT_TRUE(reader_b.take().empty());
}

TEST(BusShards, AContentFilterSplitsTheObjectsAndLosesNone) {
  // EndpointOptions::shard (argusd's `shard:` setting): two readers, shards 0 and 1 of 2, and an
  // unfiltered one, all fed by another process's 50 objects x 4 ODs. Each OD reaches exactly
  // the shard its id hashes to (shard_of), and the two shards together get everything.
  constexpr int kObjects = 50;
  constexpr int kPerObject = 4;
  const Participant participant(test_domain());
  const EndpointOptions all = on_topic("content_shards");
  const std::string& topic = all.topic_name;
  std::vector<EndpointOptions> shards(2, all);
  shards[0].shard = Shard{0, 2};
  shards[1].shard = Shard{1, 2};
  OrbitStateReader shard0(participant, shards[0]);
  OrbitStateReader shard1(participant, shards[1]);
  OrbitStateReader everything(participant, all);
  std::array<std::size_t, 2> expected{};
  for (int object = 0; object < kObjects; ++object) {
    expected[shard_of(make_state(object, 0).object_id, 2)] += kPerObject;
  }
  ASSERT_GT(expected[0], 0u);
  ASSERT_GT(expected[1], 0u);
  testing::PeerProcess peer(
      {"states", topic, std::to_string(kObjects), std::to_string(kPerObject)});
  EXPECT_EQ(take_until(participant, everything, std::size_t{kObjects} * kPerObject).size(),
            std::size_t{kObjects} * kPerObject);
  EXPECT_EQ(peer.read_line(), "done");
  EXPECT_EQ(peer.wait(), 0);
  std::array<OrbitStateReader*, 2> readers{&shard0, &shard1};
  for (std::uint32_t k = 0; k < 2; ++k) {
    const auto results = take_until(participant, *readers[k], expected[k]);
    EXPECT_EQ(results.size(), expected[k]) << "shard " << k;
    for (const TakeResult& result : results) {
      ASSERT_TRUE(std::holds_alternative<io::StateRecord>(result));
      EXPECT_EQ(shard_of(std::get<io::StateRecord>(result).object_id, 2), k);
    }
    EXPECT_TRUE(readers[k]->take().empty()) << "shard " << k << " got more";
  }
}

TEST(BusShards, AShardFilterOnReportsIsRefused) {
  const Participant participant(test_domain());
  EndpointOptions options = on_topic(unique_topic("report_shard"));
  options.shard = Shard{0, 2};
  EXPECT_THROW(ManeuverReportReader(participant, options), std::invalid_argument);
  options.shard = Shard{2, 2};
  EXPECT_THROW(OrbitStateReader(participant, options), std::invalid_argument);
}

TEST(BusOrbitStates, AFullReaderHoldsTheWriterBackAndLosesNothing) {
  // The daemon's OD readers are KEEP_ALL with a bound (qos::kOrbitStateReaderMaxSamples): a
  // reader that falls behind refuses samples at the bound, without acknowledging them, and the
  // reliable writer sends them again once it takes. The producers' writers are KEEP_ALL too:
  // they keep every unacknowledged OD and block (the peer writes again on TIMEOUT, as argus
  // replay does) instead of overwriting. A 100-sample reader that starts taking only 2 s after
  // its producer began writing 1 000 ODs of one object gets every one of them, in order. (A
  // keep-last-64 reader acknowledges what it then overwrites: it kept 64 of the 1 000 in the
  // same trial, and counted no loss.)
  constexpr int kOds = 1000;
  const std::string topic = unique_topic("full_reader");
  const Participant participant(test_domain());
  EndpointOptions options;
  options.topic_name = topic;
  options.max_samples = 100;
  OrbitStateReader reader(participant, options);
  testing::PeerProcess peer({"held-states", topic, "1", std::to_string(kOds)});
  ASSERT_TRUE(reader.wait_for_writers(1, kPatience));
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the producer writes meanwhile
  const auto results = take_until(participant, reader, kOds);
  EXPECT_EQ(peer.read_line(), "done");
  EXPECT_EQ(peer.wait(), 0);
  ASSERT_EQ(results.size(), std::size_t{kOds});
  std::uint64_t expected = 1;
  for (const TakeResult& result : results) {
    ASSERT_TRUE(std::holds_alternative<io::StateRecord>(result));
    EXPECT_EQ(std::get<io::StateRecord>(result).od_sequence, expected++);
  }
  const auto status = reader.status();
  EXPECT_EQ(status.samples_lost, 0u);
  EXPECT_GT(status.samples_rejected, 0u) << "the bound was reached: the writer was held back";
}

TEST(BusEndpoints, ReaderMaxSamplesIsForTheOdTopicsOnly) {
  const Participant participant(test_domain());
  EndpointOptions options;
  options.topic_name = unique_topic("max_samples");
  options.max_samples = -1;
  EXPECT_THROW(OrbitStateReader(participant, options), std::invalid_argument);
  options.max_samples = 10;
  EXPECT_NO_THROW(ElementSetReader(participant, options));
  options.topic_name = unique_topic("max_samples_reports");
  EXPECT_THROW(ManeuverReportReader(participant, options), std::invalid_argument);
}

}  // namespace
}  // namespace argus::bus
