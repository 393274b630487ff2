#pragma once
// What the I/O thread hands a Service (the Simulation or a Replay): a
// client connected, sent an envelope or left; and a request to stop. The
// source's own thread takes the items in batches, waiting as it says.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "fetchworld.pb.h"
#include "simserver/net/ConnectionCounters.h"

namespace fetchworld::sim {

struct Incoming {
  enum class Kind { kConnected, kEnvelope, kDisconnected } kind;
  std::uint64_t client = 0;
  wire::Envelope envelope;
  std::shared_ptr<ConnectionCounters> counters;
};

class Inbox {
 public:
  using Clock = std::chrono::steady_clock;
  // Thread-safe: called from the I/O thread.
  void connected(std::uint64_t client, std::shared_ptr<ConnectionCounters> counters);
  void received(std::uint64_t client, wire::Envelope&& envelope);
  void disconnected(std::uint64_t client);
  void requestStop();

  // Whether anything is waiting, read without the lock (for a brief spin).
  bool hasInput() const { return has_input_.load(std::memory_order_acquire); }
  enum class Wait { kNo, kUntil, kForever };
  // Swaps what is waiting into `batch`, first waiting for input (or a stop)
  // as `wait` says (kUntil: at most until `until`). False once stopped.
  bool take(std::vector<Incoming>& batch, Wait wait, Clock::time_point until = {});

 private:
  void push(Incoming item);
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Incoming> items_;
  bool stop_ = false;
  std::atomic<bool> has_input_{false};
};

}  // namespace fetchworld::sim
