#include "argus/bus/waitset.hpp"

#include <algorithm>

namespace argus::bus {

GuardCondition::GuardCondition(const Participant& participant)
    : Entity(check(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition")) {}

void GuardCondition::trigger() const {
  check(dds_set_guardcondition(handle(), true), "dds_set_guardcondition");
}

bool GuardCondition::take() const {
  bool triggered = false;
  check(dds_take_guardcondition(handle(), &triggered), "dds_take_guardcondition");
  return triggered;
}

bool Triggered::contains(const Entity& entity) const {
  return std::find(handles_.begin(), handles_.end(), entity.handle()) != handles_.end();
}

WaitSet::WaitSet(const Participant& participant)
    : Entity(check(dds_create_waitset(participant.handle()), "dds_create_waitset")) {}

void WaitSet::attach(const Entity& entity) {
  // The attach argument is the entity's own handle, so wait() can say who triggered.
  check(dds_waitset_attach(handle(), entity.handle(), static_cast<dds_attach_t>(entity.handle())),
        "dds_waitset_attach");
  ++attached_;
}

void WaitSet::detach(const Entity& entity) {
  check(dds_waitset_detach(handle(), entity.handle()), "dds_waitset_detach");
  --attached_;
}

Triggered WaitSet::wait(std::chrono::nanoseconds timeout) const {
  std::vector<dds_attach_t> slots(std::max<std::size_t>(attached_, 1));
  const dds_return_t n =
      check(dds_waitset_wait(handle(), slots.data(), slots.size(), to_dds_duration(timeout)),
            "dds_waitset_wait");
  std::vector<dds_entity_t> handles;
  const std::size_t count = std::min(static_cast<std::size_t>(n), slots.size());
  handles.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    handles.push_back(static_cast<dds_entity_t>(slots[i]));
  }
  return Triggered(std::move(handles));
}

}  // namespace argus::bus
