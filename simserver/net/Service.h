#pragma once
// What serves the server's clients: the live Simulation, or a Replay of a
// recording. Either runs on a thread of its own; the I/O thread hands it
// envelopes through these calls, and it hands encoded frames back through an
// Outbox.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "fetchworld.pb.h"
#include "simserver/net/ConnectionCounters.h"
#include "simserver/net/Inbox.h"
#include "simserver/world/WorldReports.h"

namespace fetchworld::sim {

struct SimulationStats {
  std::uint64_t frames = 0;
  std::uint64_t steps = 0;
  double sim_time = 0;
  double wall_seconds = 0;
  std::uint64_t percepts_sent = 0;
  std::uint64_t percept_bytes = 0;
  std::uint64_t lockstep_timeouts = 0;
  std::uint64_t clients_seen = 0;
  std::uint64_t auth_refusals = 0;  // teacher Hellos without the token
  WorldCounters world;
};

// Where the simulation sends encoded frames; called on the simulation thread.
// Frames given to send() may wait until flush(), which the simulation calls
// once per pass of its loop so that the I/O thread is woken once, not per frame.
struct Outbox {
  std::function<void(std::uint64_t client, std::shared_ptr<const std::string> frame,
                     bool is_percept)>
      send;
  std::function<void(std::uint64_t client, const wire::Error& error)> fatal;
  std::function<void()> flush;
  // As flush, but the frames go out a little later: observers' percepts wait
  // so that the controllers' replies to the same frame are not behind them.
  std::function<void()> flushDeferred;
};

class Service {
 public:
  virtual ~Service() = default;
  // Thread-safe: called from the I/O thread; what it hands over waits in the inbox.
  void connected(std::uint64_t client, std::shared_ptr<ConnectionCounters> counters) {
    inbox_.connected(client, std::move(counters));
  }
  void received(std::uint64_t client, wire::Envelope&& envelope) {
    inbox_.received(client, std::move(envelope));
  }
  void disconnected(std::uint64_t client) { inbox_.disconnected(client); }
  void requestStop() { inbox_.requestStop(); }
  // Serves until requestStop() (or its own end), taking what waits in the inbox.
  virtual void run() = 0;
  virtual SimulationStats stats() const = 0;

 protected:
  Inbox inbox_;
};

}  // namespace fetchworld::sim
