// fastdds_peer: a foreign DDS participant for the interop test. It is an eProsima Fast DDS 2.9
// program (no Cyclone DDS in this process) built on the C++ types that fastddsgen generates from
// proto/argus.idl at build time, so what argusd reads and writes is checked against a second
// implementation of the same IDL and of RTPS, not against Cyclone talking to itself.
//
//   fastdds_peer --domain N --states FILE.jsonl [--expect K] [--timeout S]
//
// Publishes every OD of a state JSON Lines file (DESIGN.md) as argus::OrbitState, waits until a
// reader acknowledged all of them, and prints every argus::ManeuverReport it receives as one
// JSON line on stdout: {"report_id", "object_id", "model", "dv_total_mps", "report_json"} (the
// report's typed fields, and its complete JSON report as the string that crossed the wire).
// Exits 0 once the states are acknowledged and K distinct reports arrived, 1 when that has not
// happened within the timeout (or Fast DDS fails), 2 on bad usage or a bad input file (nothing
// is published then). Progress goes to stderr.
//
// The QoS and transport follow DDS-NOTES.md, "Interop with Fast DDS 2.9.1"; each setting says
// which pitfall it avoids.
#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <exception>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "argus/io/state_jsonl.hpp"
// fastddsgen's output for proto/argus.idl: classes argus::OrbitState, argus::ManeuverReport, ...
// and their TopicDataTypes. Argus's own code lives in argus::io and argus::astro, so the two
// never collide.
#include "argusPubSubTypes.h"

namespace {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// Topic names are the ones argusd uses (libs/bus endpoints.hpp); type names are fastddsgen's
// "argus::OrbitState", the same as Cyclone's, so no mapping is needed.
constexpr const char* kOrbitStateTopic = "argus_OrbitState";
constexpr const char* kManeuverReportTopic = "argus_ManeuverReport";

// IDL bounds of the strings written (proto/argus.idl). fastddsgen maps bounded strings to
// fixed_string<N>, which truncates silently: anything longer must be refused before writing.
constexpr std::size_t kObjectIdBound = 64;
constexpr std::size_t kSourceBound = 128;
constexpr std::size_t kCovarianceLength = 21;

// Per-instance history depth of the OD writer: the depth of Argus's own producers' transient-local
// history (bus::qos::kOrbitStateDepth), so that a daemon that joins late gets as many ODs.
constexpr std::int32_t kOrbitStateDepth = 64;

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- states file -> generated OrbitState ------------------------------------------------------

argus::Frame wire_frame(argus::astro::Frame frame) {
  switch (frame) {
    case argus::astro::Frame::GCRF:
      return argus::FRAME_GCRF;
    case argus::astro::Frame::EME2000:
      return argus::FRAME_EME2000;
    case argus::astro::Frame::TEME:
      return argus::FRAME_TEME;
    case argus::astro::Frame::ITRF:
      return argus::FRAME_ITRF;
  }
  throw BadInput("frame " + std::to_string(static_cast<int>(frame)) + " has no IDL enumerator");
}

argus::TimeScale wire_scale(argus::astro::TimeScale scale) {
  switch (scale) {
    case argus::astro::TimeScale::UTC:
      return argus::SCALE_UTC;
    case argus::astro::TimeScale::TAI:
      return argus::SCALE_TAI;
    case argus::astro::TimeScale::TT:
      return argus::SCALE_TT;
    case argus::astro::TimeScale::GPS:
      return argus::SCALE_GPS;
  }
  throw BadInput("time scale " + std::to_string(static_cast<int>(scale)) +
                 " has no IDL enumerator");
}

void check_bounded(const std::string& text, std::size_t bound, const char* field) {
  if (text.size() > bound) {
    throw BadInput(std::string(field) + " is " + std::to_string(text.size()) +
                   " bytes, more than its IDL bound of " + std::to_string(bound));
  }
  if (text.find('\0') != std::string::npos) {
    throw BadInput(std::string(field) + " contains a NUL byte");
  }
}

std::vector<double> optional_sequence(const std::optional<double>& value) {
  return value ? std::vector<double>{*value} : std::vector<double>{};
}

// The same mapping as Argus's Cyclone conversion (libs/bus convert.cpp): SI units, the epoch as
// TAI nanoseconds since J2000, the covariance as the lower triangle row by row.
argus::OrbitState to_wire(const argus::io::StateRecord& record) {
  if (record.object_id.empty()) {
    throw BadInput("object_id is empty");
  }
  check_bounded(record.object_id, kObjectIdBound, "object_id");
  check_bounded(record.source, kSourceBound, "source");
  argus::OrbitState sample;
  sample.object_id(record.object_id);
  sample.epoch_tai_ns(record.state.epoch.tai_ns());
  sample.epoch_scale(wire_scale(record.epoch_scale));
  sample.frame(wire_frame(record.frame));
  for (int i = 0; i < 3; ++i) {
    sample.position_m()[static_cast<std::size_t>(i)] = record.state.position_m[i];
    sample.velocity_mps()[static_cast<std::size_t>(i)] = record.state.velocity_mps[i];
  }
  if (record.covariance) {
    std::vector<double> lower;
    lower.reserve(kCovarianceLength);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j <= i; ++j) {
        lower.push_back((*record.covariance)(i, j));
      }
    }
    sample.covariance(std::move(lower));
  }
  sample.drag_m2kg(optional_sequence(record.drag_m2kg));
  sample.srp_m2kg(optional_sequence(record.srp_m2kg));
  sample.source(record.source);
  sample.od_sequence(record.od_sequence);
  return sample;
}

// Every line of the file, converted; the first bad line throws BadInput with its line number, so
// that nothing of a bad file is published.
std::vector<argus::OrbitState> read_states(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw BadInput(path + ": cannot open");
  }
  argus::io::StateJsonlReader reader(in);
  std::vector<argus::OrbitState> samples;
  while (auto item = reader.next()) {
    const std::string where = path + ":" + std::to_string(item->line_number) + ": ";
    if (const auto* rejected = std::get_if<argus::io::StateJsonlReader::Rejected>(&item->value)) {
      throw BadInput(where + rejected->error.reason() + ": " + rejected->error.what());
    }
    try {
      samples.push_back(to_wire(std::get<argus::io::StateRecord>(item->value)));
    } catch (const BadInput& e) {
      throw BadInput(where + e.what());
    }
  }
  return samples;
}

// ---- Fast DDS entities ------------------------------------------------------------------------

// Loopback only, unicast only (DDS-NOTES.md): a UDPv4 transport whitelisted to 127.0.0.1 in place
// of the built-in ones (which add shared memory and every interface), 127.0.0.1 as the initial
// peer, and explicit unicast locators so that Fast DDS adds no multicast ones. Port 0 lets Fast
// DDS compute the well-known RTPS ports of the domain, which Cyclone's unicast discovery
// (ParticipantIndex auto, deploy/cyclonedds-loopback.xml) probes.
dds::DomainParticipantQos loopback_participant_qos() {
  // Built from the library defaults, not the factory's, so that an XML profile in the working
  // directory or FASTRTPS_DEFAULT_PROFILES_FILE cannot change what is tested.
  dds::DomainParticipantQos qos;
  qos.name("argus-fastdds-peer");
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  eprosima::fastrtps::rtps::Locator_t loopback;  // UDPv4, port 0
  eprosima::fastrtps::rtps::IPLocator::setIPv4(loopback, 127, 0, 0, 1);
  qos.wire_protocol().builtin.initialPeersList.push_back(loopback);
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(loopback);
  qos.wire_protocol().default_unicast_locator_list.push_back(loopback);
  return qos;
}

// Fast DDS's default ResourceLimits allow 10 instances, and its reader then acknowledges and
// drops the rest; LENGTH_UNLIMITED (-1) is broken in 2.9.1. 0 means unlimited.
void unlimited_resources(dds::ResourceLimitsQosPolicy& limits) {
  limits.max_samples = 0;
  limits.max_instances = 0;
  limits.max_samples_per_instance = 0;
}

// What DESIGN.md asks of OD producers: reliable, keep-last per object, TRANSIENT_LOCAL, so that
// argusd's transient-local reader gets the ODs written before discovery completed (a volatile
// writer loses them, DDS-NOTES.md). Argus's own producers are KEEP_ALL (bus/qos.hpp); a foreign
// producer keeping the last kOrbitStateDepth per object is what the contract allows.
dds::DataWriterQos orbit_state_writer_qos() {
  dds::DataWriterQos qos;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(1, 0);
  qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = kOrbitStateDepth;
  unlimited_resources(qos.resource_limits());
  // Cyclone's reader acknowledges on heartbeats only: with Fast DDS's default period (3 s),
  // wait_for_acknowledgments takes up to 3 s.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100'000'000);
  // Data sharing is between Fast DDS processes only; the peer talks to Cyclone.
  qos.data_sharing().off();
  return qos;
}

// What argusd offers for reports (bus::qos::maneuver_reports): reliable, TRANSIENT_LOCAL (a late
// subscriber gets the reports already published), keep-last 1 per report_id.
dds::DataReaderQos maneuver_report_reader_qos() {
  dds::DataReaderQos qos;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  unlimited_resources(qos.resource_limits());
  // report_json is an unbounded string: its payloads outgrow the size fastddsgen computes (255
  // bytes for an unbounded string), so the history must reallocate rather than refuse them.
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos.data_sharing().off();
  return qos;
}

// Cyclone 0.10.2 rejects a whole endpoint announcement that carries XTypes type information
// (DDS-NOTES.md). fastddsgen runs without -typeobject, so no TypeObject is registered; turning
// auto-fill off as well keeps the peer silent about types even if one were. (Tried with 2.9.1:
// either measure alone is enough; with a registered TypeObject and auto-fill on, argusd received
// no OD and the peer no report.)
dds::TypeSupport without_type_information(dds::TopicDataType* type) {
  dds::TypeSupport support(type);
  support->auto_fill_type_information(false);
  support->auto_fill_type_object(false);
  return support;
}

// Owns the participant; deleting it deletes every entity it contains.
class Participant {
 public:
  explicit Participant(std::uint32_t domain)
      : participant_(dds::DomainParticipantFactory::get_instance()->create_participant(
            domain, loopback_participant_qos())) {
    if (participant_ == nullptr) {
      throw std::runtime_error("cannot create a Fast DDS participant on domain " +
                               std::to_string(domain));
    }
  }
  ~Participant() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds::Topic* topic(const char* name, dds::TypeSupport type) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register type " + type.get_type_name());
    }
    dds::Topic* topic =
        participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) {
      throw std::runtime_error(std::string("cannot create topic ") + name);
    }
    return topic;
  }

  dds::DataWriter* writer(dds::Topic* topic, const dds::DataWriterQos& qos) {
    dds::Publisher* publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriter* writer =
        publisher == nullptr ? nullptr : publisher->create_datawriter(topic, qos);
    if (writer == nullptr) {
      throw std::runtime_error("cannot create a writer of " + topic->get_name());
    }
    return writer;
  }

  dds::DataReader* reader(dds::Topic* topic, const dds::DataReaderQos& qos) {
    dds::Subscriber* subscriber = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    dds::DataReader* reader =
        subscriber == nullptr ? nullptr : subscriber->create_datareader(topic, qos);
    if (reader == nullptr) {
      throw std::runtime_error("cannot create a reader of " + topic->get_name());
    }
    return reader;
  }

 private:
  dds::DomainParticipant* participant_;
};

// ---- the run ----------------------------------------------------------------------------------

struct Options {
  std::uint32_t domain = 0;
  std::string states_path;
  std::size_t expected_reports = 0;
  double timeout_s = 60.0;
};

std::string report_line(const argus::ManeuverReport& report) {
  nlohmann::json line;
  line["report_id"] = report.report_id().to_string();
  line["object_id"] = report.object_id().to_string();
  line["model"] = report.model().to_string();
  line["dv_total_mps"] = report.dv_total_mps();
  line["report_json"] = report.report_json();
  return line.dump();
}

bool has_matched_reader(dds::DataWriter& writer) {
  dds::PublicationMatchedStatus status;
  writer.get_publication_matched_status(status);
  return status.current_count > 0;
}

// Fast DDS logs to stdout by default, which carries the reports: send all of its log to stderr.
void fastdds_log_to_stderr() {
  auto consumer = std::make_unique<dds::StdoutErrConsumer>();
  consumer->stderr_threshold(dds::Log::Kind::Info);
  dds::Log::ClearConsumers();
  dds::Log::RegisterConsumer(std::move(consumer));
}

int run(const Options& options) {
  std::vector<argus::OrbitState> states = read_states(options.states_path);
  fastdds_log_to_stderr();
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.timeout_s));

  Participant participant(options.domain);
  dds::DataWriter* writer = participant.writer(
      participant.topic(kOrbitStateTopic,
                        without_type_information(new argus::OrbitStatePubSubType())),
      orbit_state_writer_qos());
  dds::DataReader* reader = participant.reader(
      participant.topic(kManeuverReportTopic,
                        without_type_information(new argus::ManeuverReportPubSubType())),
      maneuver_report_reader_qos());

  // Written at once, before any reader is known: the transient-local history delivers them when
  // argusd matches, which is the late-joiner case DDS-NOTES.md warns about.
  for (argus::OrbitState& state : states) {
    if (!writer->write(&state)) {
      std::cerr << "fastdds_peer: write of OD " << state.od_sequence() << " of object "
                << state.object_id().to_string() << " failed\n";
      return kExitFailure;
    }
  }
  std::cerr << "fastdds_peer: wrote " << states.size() << " states on domain " << options.domain
            << "\n";

  // Both conditions are waited for in one loop, in slices, so that reports are taken while the
  // states are still being acknowledged.
  const eprosima::fastrtps::Duration_t slice(0, 100'000'000);
  bool acknowledged = false;
  std::set<std::string> report_ids;
  while (!acknowledged || report_ids.size() < options.expected_reports) {
    if (Clock::now() > deadline) {
      std::cerr << "fastdds_peer: timeout after " << options.timeout_s << " s: states "
                << (acknowledged ? "acknowledged" : "NOT acknowledged") << ", " << report_ids.size()
                << " of " << options.expected_reports << " reports\n";
      return kExitFailure;
    }
    // With no matched reader wait_for_acknowledgments succeeds at once: a reader must exist.
    if (!acknowledged && has_matched_reader(*writer) &&
        writer->wait_for_acknowledgments(slice) == ReturnCode_t::RETCODE_OK) {
      acknowledged = true;
      std::cerr << "fastdds_peer: " << states.size() << " states acknowledged\n";
    }
    reader->wait_for_unread_message(slice);
    argus::ManeuverReport report;
    dds::SampleInfo info;
    while (reader->take_next_sample(&report, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) {
        continue;  // an instance's dispose or unregistration: no report in it
      }
      std::cout << report_line(report) << std::endl;
      report_ids.insert(report.report_id().to_string());
    }
  }
  std::cerr << "fastdds_peer: received " << report_ids.size() << " reports\n";
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fastdds_peer: publishes OrbitStates and reads ManeuverReports with Fast DDS"};
  Options options;
  // 232: the largest domain id whose RTPS ports fit in 16 bits (port base 7400, gain 250).
  app.add_option("--domain", options.domain, "DDS domain id")
      ->required()
      ->check(CLI::Range(0, 232));
  app.add_option("--states", options.states_path, "state JSON Lines file to publish")->required();
  app.add_option("--expect", options.expected_reports,
                 "distinct maneuver reports to receive before exiting");
  app.add_option("--timeout", options.timeout_s, "seconds before giving up (exit 1)")
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    return run(options);
  } catch (const BadInput& e) {
    std::cerr << "fastdds_peer: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "fastdds_peer: " << e.what() << "\n";
    return kExitFailure;
  }
}
