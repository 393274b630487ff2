#pragma once
// Lockstep: the world advances one percept period only once every agent and
// teacher has answered the last frame, or after the lockstep timeout, when
// those that did not answer are absent (not waited for until they answer
// again). A turn-ending command is held until every answer is in, and the
// frame's held commands apply in avatar order, whichever client sent first.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "simserver/net/Inbox.h"

namespace fetchworld::sim {

class LockstepGate {
 public:
  using Clock = std::chrono::steady_clock;
  // `timeout`: wall seconds to wait for an answer; 0 waits forever.
  LockstepGate(bool lockstep, double timeout) : lockstep_(lockstep), timeout_(timeout) {}
  bool lockstep() const { return lockstep_; }

  // Frame `frame`'s percept went to `client`; a controller's answer is awaited.
  void perceptSent(std::uint64_t client, std::uint64_t frame, bool controller);
  // The frame's percepts are out, at `when`: the timeout counts from here.
  void framesSent(Clock::time_point when) { frame_sent_at_ = when; }
  // `client` ended its turn.
  void answered(std::uint64_t client, const std::string& name);
  void forget(std::uint64_t client) { turns_.erase(client); }

  // Whether the world may advance now (always, without lockstep); `timed_out`
  // when only because the timeout passed.
  bool open(bool& timed_out) const;
  // Whether a wait for answers should end at deadline() (a timeout is set).
  bool timesOut() const { return lockstep_ && timeout_ > 0; }
  Clock::time_point deadline() const;
  // After a timeout: each client still awaited is absent from now on.
  void markAbsent(const std::function<std::string(std::uint64_t)>& name_of);

  // A turn-ending command, to apply once the gate opens.
  void hold(Incoming item) { held_.push_back(std::move(item)); }
  // The held commands in the order they apply: by `avatar_of` their client's avatar.
  std::vector<Incoming> takeHeld(const std::function<int(std::uint64_t)>& avatar_of);

 private:
  struct Turn {
    std::uint64_t last_frame_sent = 0;
    bool awaiting = false;
    bool absent = false;  // missed the timeout: not waited for until it answers
  };
  bool lockstep_;
  double timeout_;
  Clock::time_point frame_sent_at_{};
  std::map<std::uint64_t, Turn> turns_;
  std::vector<Incoming> held_;
};

}  // namespace fetchworld::sim
