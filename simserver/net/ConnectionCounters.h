#pragma once
// What a client may cost the server, and the counters its connection shares
// with the simulation thread: the same for every kind of ClientLink.

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace fetchworld::sim {

// What one client may cost the server. A client that exceeds the first
// three is closed with an Error; one that sends faster than the last two is
// read more slowly (TCP then slows the sender), never cut off for it.
struct ConnectionLimits {
  std::size_t max_frame_bytes = 1u << 20;  // a frame from an agent or the teacher
  // A frame from a client not yet welcomed (its Hello) or from an observer
  // (which may only wait): a large one is refused at its length prefix.
  std::size_t max_small_frame_bytes = 64u << 10;
  std::size_t max_queued_bytes = 8u << 20;  // unsent frames to the client
  std::size_t max_queued_percepts = 2;      // older unsent percepts are dropped
  double hello_timeout = 5.0;               // seconds to the first whole frame (the Hello)
  double frame_timeout = 10.0;              // seconds a begun frame may take to arrive whole
  std::size_t max_pending = 256;            // envelopes the simulation has not handled yet
  // Sustained rates, with a burst of as many: for observers and clients not
  // yet welcomed (who can only wait), and for agents and the teacher (far
  // above a lockstep agent at full speed, a command a frame).
  double max_envelopes_per_second = 100;
  double max_controller_envelopes_per_second = 100000;
};

// Bytes of unfinished client frames held by every connection together, and
// the most they may be: what a crowd of nearly complete frames cannot exceed.
struct FrameBudget {
  std::atomic<std::size_t> held{0};
  std::size_t limit = 32u << 20;
};

// Shared with the simulation thread, which reports it in each percept.
struct ConnectionCounters {
  std::atomic<std::uint64_t> percepts_dropped{0};
  std::atomic<std::uint64_t> bytes_sent{0};
  // Envelopes handed to the simulation that it has not handled yet.
  std::atomic<std::size_t> pending{0};
  // Set by the simulation once the client is welcomed as an agent or the teacher.
  std::atomic<bool> controller{false};
};

}  // namespace fetchworld::sim
