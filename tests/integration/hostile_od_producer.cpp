// A hostile OD producer for the fault tests: writes raw argus_OrbitState samples (the idlc C
// struct, so it can send what no well-behaved producer's encoder would: enum values outside
// the IDL, sequences of the wrong length, strings without their NUL) over DDS on loopback.
//
//   hostile_od_producer DOMAIN COUNT [FIRST]
//       waits for one reader, writes COUNT samples (numbered from FIRST, default 0, so that a
//       second run continues the first's ids and epochs) cycling through the kinds below, waits
//       until the reader acknowledged them, prints one line per kind "KIND WRITTEN REFUSED" and
//       exits 0; 3 when no reader matched, 4 when not acknowledged. REFUSED counts what Cyclone's
//       own serializer would not put on the wire (it checks enum values on write): those reach a
//       daemon only from a foreign implementation, and libs/bus's conversion tests cover them.
//
// Ids come from a pool of 10 000 (so the reader's instances stay bounded, as they would for a
// real catalog); the `older` kind sends well-formed ODs of 100 victim objects whose epochs go
// backwards, so only each victim's first is new and every later one is older than its track.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "argus.h"
#include "argus/bus/endpoints.hpp"
#include "argus/bus/entity.hpp"
#include "argus/bus/error.hpp"
#include "argus/bus/qos.hpp"

namespace {

using namespace argus;

constexpr std::array<const char*, 11> kKinds = {
    "nan-position",       "infinite-velocity", "huge-position", "unknown-frame",
    "short-covariance",   "negative-variance", "empty-id",      "zero-position",
    "unknown-time-scale", "absurd-epoch",      "older"};

// An enum field holding a value outside the IDL's (what a foreign or broken encoder can send).
template <class Enum>
void set_raw_enum(Enum& field, std::int32_t raw) {
  static_assert(sizeof(Enum) == sizeof raw);
  std::memcpy(&field, &raw, sizeof raw);
}

void put_id(argus_OrbitState& s, const std::string& id) {
  std::snprintf(s.object_id, sizeof(s.object_id), "%s", id.c_str());
}

int run(int argc, char** argv) {
  if (argc < 3) return 2;
  const auto domain = static_cast<dds_domainid_t>(std::atoi(argv[1]));
  const long count = std::atol(argv[2]);
  const long first = argc > 3 ? std::atol(argv[3]) : 0;
  bus::Participant participant(domain);
  bus::Topic topic(participant, argus_OrbitState_desc, bus::kOrbitStateTopic);
  bus::Qos qos = bus::qos::orbit_states_writer();
  qos.durability_service_keep_last(1);  // memory: 10 000 instances
  bus::Writer writer(participant, topic, qos);
  if (!writer.wait_for_readers(1, std::chrono::seconds(30))) return 3;

  std::array<double, 21> covariance{};
  std::array<long, kKinds.size()> written{};
  std::array<long, kKinds.size()> refused{};
  const std::int64_t epoch0_ns = 825'681'600'000'000'000LL;  // 2026-03-01
  for (long n = first; n < first + count; ++n) {
    const std::size_t kind = static_cast<std::size_t>(n) % kKinds.size();
    argus_OrbitState s{};
    put_id(s, "h" + std::to_string(n % 10000));
    s.epoch_tai_ns = epoch0_ns + n * 1'000'000'000LL;
    s.epoch_scale = argus_SCALE_TAI;
    s.frame = argus_FRAME_GCRF;
    s.position_m[0] = 7000e3;
    s.velocity_mps[1] = 7546.0;
    std::snprintf(s.source, sizeof(s.source), "hostile");
    s.od_sequence = static_cast<std::uint64_t>(n);
    covariance.fill(0.0);
    for (int i = 0, k = 0; i < 6; k += 6 - i, ++i) covariance[static_cast<std::size_t>(k)] = 1.0;
    s.covariance._buffer = covariance.data();
    s.covariance._length = 21;
    s.covariance._maximum = 21;
    switch (kind) {
      case 0:
        s.position_m[1] = std::numeric_limits<double>::quiet_NaN();
        break;
      case 1:
        s.velocity_mps[2] = std::numeric_limits<double>::infinity();
        break;
      case 2:
        s.position_m[0] = 1e300;
        break;
      case 3:
        set_raw_enum(s.frame, 42);
        break;
      case 4:
        s.covariance._length = 5;
        break;
      case 5:
        covariance[0] = -1.0;
        break;
      case 6:
        s.object_id[0] = '\0';
        break;
      case 7:
        s.position_m[0] = 0.0;  // the Earth's centre
        break;
      case 8:
        set_raw_enum(s.epoch_scale, 9);
        break;
      case 9:
        s.epoch_tai_ns = std::numeric_limits<std::int64_t>::max();
        break;
      default:
        // A victim's epochs run backwards: each OD a second older than the one before.
        put_id(s, "victim" + std::to_string(n % 100));
        s.epoch_tai_ns = epoch0_ns + (10'000'000LL - n) * 1'000'000'000LL;
        break;
    }
    try {
      writer.write(&s);
      ++written[kind];
    } catch (const bus::DdsError& e) {
      if (e.code() != DDS_RETCODE_BAD_PARAMETER) throw;
      ++refused[kind];
    }
    // Pace by acknowledgment, so that no instance's keep-last history overflows unread.
    if (n % 2000 == 1999 && !writer.wait_for_acknowledgments(std::chrono::seconds(60))) return 4;
  }
  if (!writer.wait_for_acknowledgments(std::chrono::seconds(60))) return 4;
  for (std::size_t k = 0; k < kKinds.size(); ++k) {
    std::printf("%s %ld %ld\n", kKinds[k], written[k], refused[k]);
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hostile_od_producer: %s\n", e.what());
    return 1;
  }
}
