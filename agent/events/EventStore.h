#pragma once
// The agent's timeline: events are atoms (such as (EvaluationLink holding X))
// that hold over an interval. A persistent event has a start and, later, an
// end; an instantaneous one starts and ends at once.
//
// Memory is bounded: events that ended more than `horizon` seconds ago, or
// beyond `max_events`, are forgotten oldest first; what is forgotten stays
// summarised per atom (count, total duration, first and last time).

#include <cstdint>
#include <deque>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent {

struct Event {
  std::uint64_t seq = 0;  // position in the timeline, from 0
  Handle atom;
  double start = 0;
  double end = 0;  // the start, for an instantaneous event; the latest time while open
  bool open = false;
};

struct EventSummary {
  std::uint64_t count = 0;
  double duration = 0;  // of the closed events
  double first = 0;
  double last = 0;
};

struct EventStoreOptions {
  double horizon = 600.0;           // seconds of closed events kept
  std::size_t max_events = 200000;  // events kept at most
};

class EventStore {
 public:
  enum class Change { kStarted, kEnded };
  // Told of every start and every end (an instantaneous event: both, at once).
  using Listener = std::function<void(const Event&, Change)>;

  explicit EventStore(EventStoreOptions options = {});

  // Starts a persistent event; nothing happens when the atom is already open.
  void begin(Handle atom, double time);
  void end(Handle atom, double time);
  void instant(Handle atom, double time);
  bool isOpen(Handle atom) const;
  // The atom's latest event, if it is still stored.
  const Event* latest(Handle atom) const;

  // Events overlapping [from, to], in order of start.
  std::vector<const Event*> between(double from, double to) const;
  // The atom's events overlapping [from, to], in order of start.
  std::vector<const Event*> of(Handle atom, double from, double to) const;
  const std::deque<Event>& events() const { return events_; }
  const EventSummary& summary(Handle atom) const;
  double firstTime() const { return first_time_; }
  double lastTime() const { return last_time_; }

  // Applies the memory policy as of `now`.
  void forget(double now);

  void subscribe(Listener listener) { listeners_.push_back(std::move(listener)); }

 private:
  Event* find(std::uint64_t seq);
  const Event& append(Handle atom, double time, bool open);
  void notify(const Event& e, Change change);

  EventStoreOptions options_;
  std::deque<Event> events_;
  std::uint64_t first_seq_ = 0;
  std::unordered_map<Handle, std::uint64_t> open_;  // atom -> seq of its open event
  std::unordered_map<Handle, std::deque<std::uint64_t>> by_atom_;
  std::unordered_map<Handle, EventSummary> summaries_;
  // Atoms with an event that began before the one before it ended (an
  // instant while the atom was open, or a time earlier than its last): of()
  // cannot assume that each ended before the next began.
  std::unordered_set<Handle> overlapping_;
  std::vector<Listener> listeners_;
  double first_time_ = 0;
  double last_time_ = 0;
  bool any_ = false;
};

}  // namespace fetchworld::agent
