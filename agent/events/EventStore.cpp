#include "agent/events/EventStore.h"

#include <algorithm>
#include <cassert>

namespace fetchworld::agent {

EventStore::EventStore(EventStoreOptions options) : options_(options) {}

Event* EventStore::find(std::uint64_t seq) {
  if (seq < first_seq_ || seq - first_seq_ >= events_.size()) return nullptr;
  return &events_[seq - first_seq_];
}

void EventStore::notify(const Event& e, Change change) {
  for (const auto& l : listeners_) l(e, change);
}

const Event& EventStore::append(Handle atom, double time, bool open) {
  if (!any_) first_time_ = time;
  any_ = true;
  last_time_ = std::max(last_time_, time);
  auto& seqs = by_atom_[atom];
  if (!seqs.empty()) {
    const Event& previous = events_[seqs.back() - first_seq_];
    if (previous.open || previous.end > time) overlapping_.insert(atom);
  }
  Event e;
  e.seq = first_seq_ + events_.size();
  e.atom = atom;
  e.start = e.end = time;
  e.open = open;
  events_.push_back(e);
  if (open) open_[atom] = e.seq;
  seqs.push_back(e.seq);
  EventSummary& s = summaries_[atom];
  if (s.count++ == 0) s.first = time;
  s.last = time;
  notify(events_.back(), Change::kStarted);
  return events_.back();
}

void EventStore::begin(Handle atom, double time) {
  if (!open_.count(atom)) append(atom, time, true);
}

void EventStore::end(Handle atom, double time) {
  auto it = open_.find(atom);
  if (it == open_.end()) return;
  Event* e = find(it->second);
  open_.erase(it);
  last_time_ = std::max(last_time_, time);
  if (!e) return;
  e->end = std::max(e->start, time);
  e->open = false;
  EventSummary& s = summaries_[atom];
  s.duration += e->end - e->start;
  s.last = time;
  notify(*e, Change::kEnded);
}

void EventStore::instant(Handle atom, double time) {
  notify(append(atom, time, false), Change::kEnded);
}

bool EventStore::isOpen(Handle atom) const {
  return open_.count(atom) > 0;
}

const Event* EventStore::latest(Handle atom) const {
  auto it = by_atom_.find(atom);
  if (it == by_atom_.end() || it->second.empty()) return nullptr;
  const std::uint64_t seq = it->second.back();
  if (seq < first_seq_) return nullptr;
  return &events_[seq - first_seq_];
}

std::vector<const Event*> EventStore::between(double from, double to) const {
  std::vector<const Event*> out;
  // Events are stored in order of start; scan back from the newest.
  for (auto it = events_.rbegin(); it != events_.rend(); ++it) {
    if (it->start > to) continue;
    if (it->start < from - options_.horizon) break;  // nothing older can still overlap
    if (it->open || it->end >= from) out.push_back(&*it);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<const Event*> EventStore::of(Handle atom, double from, double to) const {
  std::vector<const Event*> out;
  auto it = by_atom_.find(atom);
  if (it == by_atom_.end()) return out;
  const auto& seqs = it->second;
  const auto event = [&](std::uint64_t seq) -> const Event& {
    assert(seq >= first_seq_);  // forget() drops an atom's seqs with its events
    return events_[seq - first_seq_];
  };
  if (overlapping_.count(atom)) {
    for (std::uint64_t seq : seqs) {
      const Event& e = event(seq);
      if (e.start <= to && (e.open || e.end >= from)) out.push_back(&e);
    }
    return out;
  }
  // The atom's events follow one another: those that started by `to`, back
  // to the first that ended before `from` (every earlier one ended earlier still).
  auto last = std::upper_bound(seqs.begin(), seqs.end(), to,
                               [&](double t, std::uint64_t seq) { return t < event(seq).start; });
  while (last != seqs.begin()) {
    const Event& e = event(*--last);
    if (!e.open && e.end < from) break;
    out.push_back(&e);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

const EventSummary& EventStore::summary(Handle atom) const {
  static const EventSummary none;
  auto it = summaries_.find(atom);
  return it == summaries_.end() ? none : it->second;
}

void EventStore::forget(double now) {
  while (!events_.empty()) {
    const Event& e = events_.front();
    const bool too_many = events_.size() > options_.max_events;
    const bool too_old = !e.open && e.end < now - options_.horizon;
    if (!too_many && !too_old) break;
    if (e.open) open_.erase(e.atom);  // evicted while open: it will not be ended
    auto& seqs = by_atom_[e.atom];
    while (!seqs.empty() && seqs.front() <= e.seq) seqs.pop_front();
    if (seqs.empty()) by_atom_.erase(e.atom);
    events_.pop_front();
    ++first_seq_;
  }
}

}  // namespace fetchworld::agent
