// The other process of the bus tests: writes records over real loopback DDS so that the test
// process reads what crossed the network stack, not Cyclone's in-process shortcut.
//
//   bus_test_peer states TOPIC OBJECTS PER_OBJECT
//       waits for one reader, writes OBJECTS x PER_OBJECT ODs (testing::make_state), waits until
//       the reader acknowledged them, prints "done" and exits.
//   bus_test_peer late-states TOPIC OBJECTS PER_OBJECT [DURABLE_DEPTH]
//   bus_test_peer late-reports TOPIC COUNT
//       writes before any reader exists, prints "ready", and keeps the writer (and so its
//       transient-local history) alive until its stdin closes.
//   bus_test_peer one-state TOPIC
//       waits for one reader, writes one OD, prints "written", and lives until its stdin closes
//       (or it is killed: the liveliness test).
// The domain comes from ARGUS_TEST_DOMAIN, the Cyclone profile from CYCLONEDDS_URI. Exit codes:
// 0 success, 1 exception, 2 bad usage, 3 no reader matched, 4 not acknowledged.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "argus/bus/endpoints.hpp"
#include "bus_test_records.hpp"

namespace {

using namespace argus;
constexpr std::chrono::seconds kPatience{60};

void wait_for_stdin_eof() {
  while (std::fgetc(stdin) != EOF) {
  }
}

int run(int argc, char** argv) {
  if (argc < 3) {
    return 2;
  }
  const std::string role = argv[1];
  bus::EndpointOptions options;
  options.topic_name = argv[2];
  const char* domain_text = std::getenv("ARGUS_TEST_DOMAIN");
  bus::Participant participant(
      static_cast<dds_domainid_t>(domain_text == nullptr ? 71 : std::atoi(domain_text)));

  if (role == "states" || role == "held-states" || role == "late-states") {
    if (argc < 5) {
      return 2;
    }
    const int objects = std::atoi(argv[3]);
    const int per_object = std::atoi(argv[4]);
    if (argc > 5) {
      options.durable_depth = std::atoi(argv[5]);
    }
    bus::OrbitStateWriter writer(participant, options);
    if (role != "late-states" && !writer.wait_for_readers(1, kPatience)) {
      return 3;
    }
    for (int sequence = 0; sequence < per_object; ++sequence) {
      for (int object = 0; object < objects; ++object) {
        // "held-states": as argus replay does, write again while the reader holds the KEEP_ALL
        // writer back. The others write once: a write that times out fails the peer.
        if (role == "held-states") {
          writer.write_with_back_pressure(bus::testing::make_state(object, sequence), kPatience);
        } else {
          writer.write(bus::testing::make_state(object, sequence));
        }
      }
    }
    if (role != "late-states") {
      if (!writer.wait_for_acknowledgments(kPatience)) {
        return 4;
      }
      std::printf("done\n");
      std::fflush(stdout);
      return 0;
    }
    std::printf("ready\n");
    std::fflush(stdout);
    wait_for_stdin_eof();
    return 0;
  }
  if (role == "one-state") {
    bus::OrbitStateWriter writer(participant, options);
    if (!writer.wait_for_readers(1, kPatience)) {
      return 3;
    }
    writer.write(bus::testing::make_state(0, 0));
    std::printf("written\n");
    std::fflush(stdout);
    wait_for_stdin_eof();
    return 0;
  }
  if (role == "late-reports" && argc >= 4) {
    const int count = std::atoi(argv[3]);
    bus::ManeuverReportWriter writer(participant, options);
    for (int i = 0; i < count; ++i) {
      writer.write(bus::testing::make_report(i));
    }
    std::printf("ready\n");
    std::fflush(stdout);
    wait_for_stdin_eof();
    return 0;
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bus_test_peer: %s\n", e.what());
    return 1;
  }
}
