#include "simserver/LockstepGate.h"

#include <algorithm>

#include "common/Log.h"

namespace fetchworld::sim {

void LockstepGate::perceptSent(std::uint64_t client, std::uint64_t frame, bool controller) {
  Turn& t = turns_[client];
  t.last_frame_sent = frame;
  t.awaiting = controller;
}

void LockstepGate::answered(std::uint64_t client, const std::string& name) {
  Turn& t = turns_[client];
  if (t.absent) {
    FW_LOG(kInfo, "sim") << "client " << client << " '" << name
                         << "' answers again; lockstep waits for it";
    t.absent = false;
  }
  t.awaiting = false;
}

bool LockstepGate::open(bool& timed_out) const {
  timed_out = false;
  if (!lockstep_) return true;
  const bool all = std::none_of(turns_.begin(), turns_.end(), [](const auto& entry) {
    return entry.second.awaiting && !entry.second.absent;
  });
  if (all) return true;
  if (timeout_ > 0 && Clock::now() > deadline()) {
    timed_out = true;
    return true;
  }
  return false;
}

LockstepGate::Clock::time_point LockstepGate::deadline() const {
  return frame_sent_at_ +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_));
}

void LockstepGate::markAbsent(const std::function<std::string(std::uint64_t)>& name_of) {
  for (auto& [client, t] : turns_) {
    if (!t.awaiting || t.absent) continue;
    FW_LOG(kWarn, "sim") << "client " << client << " '" << name_of(client)
                         << "' did not answer frame " << t.last_frame_sent << " within " << timeout_
                         << " s: absent, the world no longer waits for it";
    t.absent = true;
  }
}

std::vector<Incoming> LockstepGate::takeHeld(const std::function<int(std::uint64_t)>& avatar_of) {
  std::vector<Incoming> out = std::move(held_);
  held_.clear();
  std::stable_sort(out.begin(), out.end(), [&](const Incoming& a, const Incoming& b) {
    return avatar_of(a.client) < avatar_of(b.client);
  });
  return out;
}

}  // namespace fetchworld::sim
