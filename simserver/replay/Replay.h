#pragma once
// simserver --replay FILE: a recording served to observers (TCP or the
// page) at its recorded pace times a speed, as the live run's observers got
// it, frame for frame and byte for byte. Observers pause, seek and change
// the pace with ReplayControl; nobody controls an avatar.

#include <chrono>
#include <map>
#include <mutex>
#include <vector>

#include "simserver/net/Inbox.h"
#include "simserver/net/Service.h"
#include "simserver/replay/Recording.h"

namespace fetchworld::sim {

class Replay : public Service {
 public:
  // speed: times the recorded pace (more than 0). The first frame waits
  // until wait_clients observers have joined.
  Replay(Recording recording, double speed, int wait_clients, Outbox outbox);

  void run() override;
  SimulationStats stats() const override;

 private:
  using Clock = std::chrono::steady_clock;
  struct Client {
    std::shared_ptr<ConnectionCounters> counters;
    bool welcomed = false;
  };
  void handle(Incoming& item);
  void handleHello(std::uint64_t id, Client& client, const wire::Envelope& envelope);
  void handleControl(std::uint64_t id, const wire::Envelope& envelope);
  void reply(std::uint64_t id, std::uint64_t request_id, bool accepted, wire::RejectCode code,
             const std::string& reason);
  void error(std::uint64_t id, std::uint64_t request_id, wire::ErrorCode code,
             const std::string& message, bool fatal);
  // The current frame to one client that has none yet: with every Mind
  // published up to it, so a late joiner knows them all.
  void sendFirst(std::uint64_t id);
  void sendCurrent();
  Clock::time_point due(std::size_t index) const;
  void restartClock();

  const Recording recording_;
  double speed_;
  int wait_clients_;
  Outbox outbox_;
  std::map<std::uint64_t, Client> clients_;
  std::size_t position_ = 0;
  bool paused_ = false;
  Clock::time_point origin_wall_;
  double origin_time_ = 0;
  SimulationStats live_;

  mutable std::mutex stats_mutex_;
  SimulationStats stats_;
};

}  // namespace fetchworld::sim
