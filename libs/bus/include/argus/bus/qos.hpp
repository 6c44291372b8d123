#pragma once
// QoS of every Argus topic, in one place (the pattern of rclcpp's named profiles): endpoints take
// a Qos from the functions in namespace qos, never a hand-assembled one. Qos is an owning,
// copyable wrapper of Cyclone's dds_qos_t with chainable setters for the policies Argus uses.
#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace argus::bus {

// std::chrono duration -> Cyclone nanoseconds; durations.max() (or more) -> DDS_INFINITY.
dds_duration_t to_dds_duration(std::chrono::nanoseconds duration);

class Qos {
 public:
  Qos();  // Cyclone's defaults (every policy unset)
  ~Qos();
  Qos(const Qos& other);
  Qos& operator=(const Qos& other);
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos&& other) noexcept;

  // Reliable delivery; a write blocks at most `max_blocking` when the writer's unacknowledged
  // history is full, then fails with DDS_RETCODE_TIMEOUT.
  Qos& reliable(std::chrono::nanoseconds max_blocking);
  Qos& best_effort();
  Qos& keep_last(std::int32_t depth);  // per instance
  Qos& keep_all();
  // KEEP_ALL's bound: at most `max_samples` samples held in all (DDS_LENGTH_UNLIMITED: none).
  Qos& max_samples(std::int32_t max_samples);
  Qos& is_volatile();
  Qos& transient_local();
  // The history a transient-local writer keeps for late joiners (default depth 1 per instance,
  // DDS-NOTES.md). Resource limits unlimited.
  Qos& durability_service_keep_last(std::int32_t depth);
  Qos& liveliness_automatic(std::chrono::nanoseconds lease);
  // Whether unregistering an instance (also: deleting the writer) disposes it.
  Qos& autodispose(bool enabled);
  // Partitions of the endpoint (wildcards such as "shard-*" match on the other side).
  Qos& partitions(const std::vector<std::string>& names);

  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

namespace qos {

// How long a writer may be silent before its readers consider it dead (liveliness changed
// status: Reader::status().alive_writers drops). AUTOMATIC liveliness is asserted by Cyclone
// itself as long as the process runs, so this detects crashed or hung processes and lost
// networks, not idle ones. Readers request an infinite lease (any writer's offer is compatible:
// RxO needs offered lease <= requested lease) and still observe the writers' own leases.
inline constexpr std::chrono::seconds kLivelinessLease{5};

// Per-instance depth of the OrbitState producers' transient-local history (the durability
// service: what a reader that joins late or restarts gets). One instance is one object; 64 ODs
// of one object while a daemon restarts is far beyond any real tracking cadence. Each kept OD
// costs the producer ~4.2 kB (Cyclone 0.10 keeps a 4 kB block per sample for a string key:
// its serializer grows buffers in 4 kB steps), so a producer of a whole catalog lowers it
// (EndpointOptions::durable_depth; argus replay keeps 4).
inline constexpr std::int32_t kOrbitStateDepth = 64;
// The daemon's OD readers keep ALL samples, up to this many in all (about 1 kB each). Why not
// keep-last: a keep-last reader accepts and acknowledges every sample and overwrites an unread
// one when an object's ODs arrive faster than the daemon takes them; nothing counts that loss
// (tried: 1 000 ODs of one object to a keep-last-64 reader that waited 2 s gave 64 samples,
// samples_lost 0). A KEEP_ALL reader at its bound refuses the sample instead (counted in
// samples_rejected) and does not acknowledge it; the reliable writer keeps it and sends it
// again. A KEEP_ALL producer (Argus's own, below) is thereby held back and loses nothing (same
// trial: all 1 000 arrived, about 200 refusals). A keep-last producer that does not pace on
// acknowledgments can still overwrite unacknowledged ODs in its own history (unpaced, the
// same trial lost 2 to 222 of 1 000, uncounted: the writer
// declares them irrelevant). The daemon stops taking while its worker queues are full, which
// brings the back-pressure to the producers.
inline constexpr std::int32_t kOrbitStateReaderMaxSamples = 16384;
// Per-instance depth of TrackEvent histories (one instance per object id).
inline constexpr std::int32_t kTrackEventDepth = 64;
// How long a reliable write may block when readers lag (then it throws DdsError TIMEOUT).
inline constexpr std::chrono::seconds kMaxBlocking{1};

// Argus's OD producers (argus replay, benches, test peers): reliable, KEEP_ALL, TRANSIENT_LOCAL
// with a keep-last durability service of kOrbitStateDepth, so a daemon that (re)starts after
// the producer still receives the ODs it missed (DDS-NOTES.md: a late-joining reader otherwise
// loses what was written before discovery completed). Autodispose off: a producer that exits
// has not made the objects cease to exist.
// Why KEEP_ALL and not keep-last (DESIGN.md asks that a burst lose nothing): a keep-last
// writer overwrites an object's ODs that its readers have not yet acknowledged, silently, once
// more than the depth are in flight, so a fast producer had to pace itself on acknowledgments.
// A KEEP_ALL writer never drops an unacknowledged OD: when readers lag it blocks (up to
// kMaxBlocking, then the write fails with TIMEOUT and the producer retries), which is the
// back-pressure DESIGN.md wants. It also keeps less: with a reader matched, Cyclone 0.10's
// keep-last writer retained its whole keep-last depth of acknowledged ODs per object (64 x 4.2
// kB), the KEEP_ALL one only the durability service's depth. Measured with
// tools/bench/dds_layer_bench (batched, 2-core VM, durable depth 4), 100 objects: keep-last 64
// unpaced wrote 300 000 at 146 000/s and 118 363 arrived; KEEP_ALL, 200 000 of 200 000 arrived
// at 186 000/s. 10 000 objects x 20 ODs: 880 MB against 200 MB. External
// producers (Fast DDS, tests/interop) may stay keep-last: history is not a matched policy.
Qos orbit_states_writer();
// The daemon: reliable, KEEP_ALL up to kOrbitStateReaderMaxSamples, TRANSIENT_LOCAL (asks for
// the producers' history on matching; a volatile reader would get only new ODs).
Qos orbit_states_reader();
// Maneuver reports: reliable, TRANSIENT_LOCAL so that a late subscriber gets the reports already
// published. One instance per report_id, keep-last 1: a re-issued report (same id, e.g.
// confirmed later) replaces the earlier version, and a late joiner gets the newest version of
// every report the writer still holds. These are the policies both sides share; use the
// _writer / _reader variants for endpoints.
Qos maneuver_reports();
// + durability service keep-last 1 (what late joiners get), liveliness lease, autodispose off
// (a publisher that exits has not withdrawn its reports). The writer keeps the newest version
// of every report for as long as it lives (a few kB each): memory grows with the number of
// reports published, which at maneuver rates is small; a long-lived daemon that must bound it
// has to unregister old report instances (not provided yet).
Qos maneuver_reports_writer();
// + an infinite requested liveliness lease (accepts any writer's lease).
Qos maneuver_reports_reader();

// Operator events: reliable, VOLATILE (an event matters when it happens; a late operator
// console reads history from the store, not from DDS), keep-last kTrackEventDepth per object
// id. Shared policies; use the _writer / _reader variants for endpoints.
Qos track_events();
Qos track_events_writer();  // + liveliness lease
Qos track_events_reader();  // + infinite requested liveliness lease

}  // namespace qos
}  // namespace argus::bus
