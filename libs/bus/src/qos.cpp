#include "argus/bus/qos.hpp"

#include <limits>
#include <new>
#include <utility>

namespace argus::bus {

dds_duration_t to_dds_duration(std::chrono::nanoseconds duration) {
  if (duration >= std::chrono::nanoseconds::max()) {
    return DDS_INFINITY;
  }
  if (duration.count() < 0) {
    return 0;
  }
  return static_cast<dds_duration_t>(duration.count());
}

namespace {

dds_qos_t* create_qos() {
  dds_qos_t* qos = dds_create_qos();
  if (qos == nullptr) {
    throw std::bad_alloc();
  }
  return qos;
}

}  // namespace

Qos::Qos() : qos_(create_qos()) {}

Qos::~Qos() {
  if (qos_ != nullptr) {
    dds_delete_qos(qos_);
  }
}

Qos::Qos(const Qos& other) : qos_(create_qos()) {
  dds_copy_qos(qos_, other.qos_);
}

Qos& Qos::operator=(const Qos& other) {
  if (this != &other) {
    Qos copy(other);
    std::swap(qos_, copy.qos_);
  }
  return *this;
}

Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}

Qos& Qos::operator=(Qos&& other) noexcept {
  std::swap(qos_, other.qos_);
  return *this;
}

Qos& Qos::reliable(std::chrono::nanoseconds max_blocking) {
  dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, to_dds_duration(max_blocking));
  return *this;
}

Qos& Qos::best_effort() {
  dds_qset_reliability(qos_, DDS_RELIABILITY_BEST_EFFORT, 0);
  return *this;
}

Qos& Qos::keep_last(std::int32_t depth) {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
  return *this;
}

Qos& Qos::keep_all() {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  return *this;
}

Qos& Qos::max_samples(std::int32_t max_samples) {
  dds_qset_resource_limits(qos_, max_samples, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return *this;
}

Qos& Qos::is_volatile() {
  dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
  return *this;
}

Qos& Qos::transient_local() {
  dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
  return *this;
}

Qos& Qos::durability_service_keep_last(std::int32_t depth) {
  dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return *this;
}

Qos& Qos::liveliness_automatic(std::chrono::nanoseconds lease) {
  dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, to_dds_duration(lease));
  return *this;
}

Qos& Qos::autodispose(bool enabled) {
  dds_qset_writer_data_lifecycle(qos_, enabled);
  return *this;
}

Qos& Qos::partitions(const std::vector<std::string>& names) {
  std::vector<const char*> pointers;
  pointers.reserve(names.size());
  for (const std::string& name : names) {
    pointers.push_back(name.c_str());
  }
  dds_qset_partition(qos_, static_cast<uint32_t>(pointers.size()), pointers.data());
  return *this;
}

namespace qos {

Qos orbit_states_writer() {
  Qos q;
  q.reliable(kMaxBlocking)
      .keep_all()
      .transient_local()
      .durability_service_keep_last(kOrbitStateDepth)
      .liveliness_automatic(kLivelinessLease)
      .autodispose(false);
  return q;
}

Qos orbit_states_reader() {
  Qos q;
  q.reliable(kMaxBlocking)
      .keep_all()
      .max_samples(kOrbitStateReaderMaxSamples)
      .transient_local()
      .liveliness_automatic(std::chrono::nanoseconds::max());
  return q;
}

Qos maneuver_reports() {
  Qos q;
  q.reliable(kMaxBlocking).keep_last(1).transient_local();
  return q;
}

Qos maneuver_reports_writer() {
  Qos q = maneuver_reports();
  q.durability_service_keep_last(1).liveliness_automatic(kLivelinessLease).autodispose(false);
  return q;
}

Qos maneuver_reports_reader() {
  Qos q = maneuver_reports();
  q.liveliness_automatic(std::chrono::nanoseconds::max());
  return q;
}

Qos track_events() {
  Qos q;
  q.reliable(kMaxBlocking).keep_last(kTrackEventDepth).is_volatile();
  return q;
}

Qos track_events_writer() {
  Qos q = track_events();
  q.liveliness_automatic(kLivelinessLease);
  return q;
}

Qos track_events_reader() {
  Qos q = track_events();
  q.liveliness_automatic(std::chrono::nanoseconds::max());
  return q;
}

}  // namespace qos
}  // namespace argus::bus
