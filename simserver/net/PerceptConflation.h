#pragma once
// A percept a slow client's send queue drops is more than a stale view: it
// carries what happened in its frame (action statuses, world events, rewards,
// utterances heard, touches, published minds, an episode's reset). Conflation
// moves those into the next percept the client will get, so that a slow
// reader loses views only, never an event; the state parts (the view,
// proprioception, time) are the newer percept's. Shared by the TCP and the
// WebSocket links, whose queues hold the same encoded frames.

#include <cstddef>
#include <deque>
#include <memory>
#include <string>

namespace fetchworld::sim {

// The percept frame `newer` (encodeFrame of an Envelope with a Percept) with
// what happened in the percept frame `older` before its own; its
// frames_conflated counts both percepts' own and those conflated into them.
std::string conflatePercepts(const std::string& older, const std::string& newer);

// Drops the waiting percept at `at` of a send queue (items with `frame` and
// `is_percept`), conflating it into the next percept queued after it or, when
// there is none, into `incoming` (the percept about to be queued). Returns the
// bytes the queue's frames hold less (negative when conflation made them more).
template <class Outgoing>
std::ptrdiff_t dropPercept(std::deque<Outgoing>& queue, std::size_t at,
                           std::shared_ptr<const std::string>& incoming) {
  const std::string& dropped = *queue[at].frame;
  std::ptrdiff_t freed = static_cast<std::ptrdiff_t>(dropped.size());
  std::size_t next = at + 1;
  while (next < queue.size() && !queue[next].is_percept) ++next;
  std::shared_ptr<const std::string>& into = next < queue.size() ? queue[next].frame : incoming;
  auto merged = std::make_shared<const std::string>(conflatePercepts(dropped, *into));
  if (next < queue.size()) {
    freed +=
        static_cast<std::ptrdiff_t>(into->size()) - static_cast<std::ptrdiff_t>(merged->size());
  }
  into = std::move(merged);
  queue.erase(queue.begin() + static_cast<std::ptrdiff_t>(at));
  return freed;
}

}  // namespace fetchworld::sim
