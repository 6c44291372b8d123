#include "argus/bus/entity.hpp"

#include <utility>

namespace argus::bus {

Entity::~Entity() {
  if (handle_ > 0) {
    // Fails harmlessly (ALREADY_DELETED / BAD_PARAMETER) when a parent was deleted first.
    static_cast<void>(dds_delete(handle_));
  }
}

Entity::Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}

Entity& Entity::operator=(Entity&& other) noexcept {
  std::swap(handle_, other.handle_);  // our old handle dies with `other`
  return *this;
}

Participant::Participant(dds_domainid_t domain_id)
    : Entity(check(dds_create_participant(domain_id, nullptr, nullptr), "dds_create_participant")) {
}

Topic::Topic(const Participant& participant, const dds_topic_descriptor_t& descriptor,
             const std::string& name)
    : Entity(
          check(dds_create_topic(participant.handle(), &descriptor, name.c_str(), nullptr, nullptr),
                "dds_create_topic(" + name + ")")),
      name_(name) {}

Writer::Writer(const Participant& participant, const Topic& topic, const Qos& qos)
    : Entity(check(dds_create_writer(participant.handle(), topic.handle(), qos.get(), nullptr),
                   "dds_create_writer(" + topic.name() + ")")) {}

void Writer::write(const void* sample) const {
  check(dds_write(handle(), sample), "dds_write");
}

void Writer::flush() const {
  dds_write_flush(handle());
}

void set_write_batching(bool enabled) {
  dds_write_set_batch(enabled);
}

std::uint32_t Writer::matched_readers() const {
  dds_publication_matched_status_t status;
  check(dds_get_publication_matched_status(handle(), &status),
        "dds_get_publication_matched_status");
  return status.current_count;
}

namespace {

// Waits on the status condition of `entity` (restricted to `status_mask`) until
// `satisfied()` holds or `timeout` passes. `satisfied` must read the status with its
// dds_get_*_status call, which resets the trigger, so the loop sleeps until the next change.
template <class Satisfied>
bool wait_for_status(dds_entity_t entity, std::uint32_t status_mask,
                     std::chrono::nanoseconds timeout, Satisfied&& satisfied) {
  check(dds_set_status_mask(entity, status_mask), "dds_set_status_mask");
  const dds_entity_t participant = check(dds_get_participant(entity), "dds_get_participant");
  Entity waitset(check(dds_create_waitset(participant), "dds_create_waitset"));
  check(dds_waitset_attach(waitset.handle(), entity, 0), "dds_waitset_attach");
  const dds_duration_t timeout_ns = to_dds_duration(timeout);
  const dds_time_t deadline =
      timeout_ns == DDS_INFINITY ? DDS_NEVER : dds_time() + timeout_ns;  // no overflow: both ns
  while (!satisfied()) {
    dds_attach_t triggered = 0;
    const dds_return_t n = check(dds_waitset_wait_until(waitset.handle(), &triggered, 1, deadline),
                                 "dds_waitset_wait_until");
    if (n == 0) {
      return satisfied();  // deadline passed
    }
  }
  return true;
}

}  // namespace

bool Writer::wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
  return wait_for_status(handle(), DDS_PUBLICATION_MATCHED_STATUS, timeout,
                         [&] { return matched_readers() >= count; });
}

bool Writer::wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
  // A batched write not yet sent can never be acknowledged: send it first.
  flush();
  const dds_return_t rc = dds_wait_for_acks(handle(), to_dds_duration(timeout));
  if (rc == DDS_RETCODE_TIMEOUT) {
    return false;
  }
  check(rc, "dds_wait_for_acks");
  return true;
}

ReadCondition::ReadCondition(dds_entity_t reader)
    : Entity(check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition")) {}

Reader::Reader(const Participant& participant, const Topic& topic, const Qos& qos)
    : Entity(check(dds_create_reader(participant.handle(), topic.handle(), qos.get(), nullptr),
                   "dds_create_reader(" + topic.name() + ")")),
      read_condition_(handle()) {}

ReaderStatus Reader::status() const {
  ReaderStatus out;
  dds_subscription_matched_status_t matched;
  check(dds_get_subscription_matched_status(handle(), &matched),
        "dds_get_subscription_matched_status");
  out.matched_writers = matched.current_count;
  dds_liveliness_changed_status_t liveliness;
  check(dds_get_liveliness_changed_status(handle(), &liveliness),
        "dds_get_liveliness_changed_status");
  out.alive_writers = liveliness.alive_count;
  out.not_alive_writers = liveliness.not_alive_count;
  dds_sample_lost_status_t lost;
  check(dds_get_sample_lost_status(handle(), &lost), "dds_get_sample_lost_status");
  out.samples_lost = lost.total_count;
  dds_sample_rejected_status_t rejected;
  check(dds_get_sample_rejected_status(handle(), &rejected), "dds_get_sample_rejected_status");
  out.samples_rejected = rejected.total_count;
  dds_requested_incompatible_qos_status_t incompatible;
  check(dds_get_requested_incompatible_qos_status(handle(), &incompatible),
        "dds_get_requested_incompatible_qos_status");
  out.incompatible_qos = incompatible.total_count;
  return out;
}

bool Reader::wait_for_writers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
  return wait_for_status(handle(), DDS_SUBSCRIPTION_MATCHED_STATUS, timeout, [&] {
    dds_subscription_matched_status_t matched;
    check(dds_get_subscription_matched_status(handle(), &matched),
          "dds_get_subscription_matched_status");
    return matched.current_count >= count;
  });
}

Reader::Loan::Loan(dds_entity_t reader, std::size_t max_samples) : reader_(reader) {
  // samples_[0] == nullptr asks Cyclone to lend its own buffers (no copy into ours).
  const dds_return_t n = dds_take(reader_, samples_, infos_, kChunk,
                                  static_cast<uint32_t>(std::min(max_samples, kChunk)));
  count_ = static_cast<std::size_t>(check(n, "dds_take"));
}

Reader::Loan::~Loan() {
  if (count_ > 0) {
    static_cast<void>(dds_return_loan(reader_, samples_, static_cast<int32_t>(count_)));
  }
}

}  // namespace argus::bus
