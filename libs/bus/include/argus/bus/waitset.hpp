#pragma once
// Waiting on several DDS conditions from one thread (the model loop of Cyclone's
// examples/roundtrip/pong.c: a waitset, read conditions, dds_take until empty), preferred over
// listeners, which run on Cyclone's own threads (DDS-NOTES.md).
#include <dds/dds.h>

#include <chrono>
#include <utility>
#include <vector>

#include "argus/bus/entity.hpp"

namespace argus::bus {

// A condition the application triggers itself, to wake a waitset from another thread: e.g. the
// daemon's signal thread (sigwait/signalfd) triggers it on SIGTERM. Not async-signal-safe
// (Cyclone takes locks): never trigger it from inside a signal handler.
class GuardCondition : public Entity {
 public:
  explicit GuardCondition(const Participant& participant);
  void trigger() const;
  // Whether it was triggered, and resets it.
  bool take() const;
};

// The entities that woke one WaitSet::wait() (empty: timeout).
class Triggered {
 public:
  explicit Triggered(std::vector<dds_entity_t> handles) : handles_(std::move(handles)) {}
  bool empty() const { return handles_.empty(); }
  bool contains(const Entity& entity) const;
  const std::vector<dds_entity_t>& handles() const { return handles_; }

 private:
  std::vector<dds_entity_t> handles_;
};

class WaitSet : public Entity {
 public:
  explicit WaitSet(const Participant& participant);
  // Attach conditions (Reader::read_condition(), GuardCondition) of the same participant.
  // The entity must outlive its attachment (detach it, or destroy the waitset first).
  void attach(const Entity& entity);
  void detach(const Entity& entity);
  // Blocks until an attached condition triggers or `timeout` passes; returns what triggered.
  // A read condition keeps triggering while its reader holds samples: take them all.
  Triggered wait(std::chrono::nanoseconds timeout) const;

 private:
  std::size_t attached_ = 0;
};

}  // namespace argus::bus
