#include "simserver/net/Inbox.h"

namespace fetchworld::sim {

void Inbox::push(Incoming item) {
  std::lock_guard lock(mutex_);
  items_.push_back(std::move(item));
  has_input_.store(true, std::memory_order_release);
  wake_.notify_one();
}

void Inbox::connected(std::uint64_t client, std::shared_ptr<ConnectionCounters> counters) {
  push({Incoming::Kind::kConnected, client, {}, std::move(counters)});
}

void Inbox::received(std::uint64_t client, wire::Envelope&& envelope) {
  push({Incoming::Kind::kEnvelope, client, std::move(envelope), nullptr});
}

void Inbox::disconnected(std::uint64_t client) {
  push({Incoming::Kind::kDisconnected, client, {}, nullptr});
}

void Inbox::requestStop() {
  std::lock_guard lock(mutex_);
  stop_ = true;
  has_input_.store(true, std::memory_order_release);
  wake_.notify_one();
}

bool Inbox::take(std::vector<Incoming>& batch, Wait wait, Clock::time_point until) {
  std::unique_lock lock(mutex_);
  auto ready = [&] { return stop_ || !items_.empty(); };
  if (!ready()) {
    if (wait == Wait::kForever) {
      wake_.wait(lock, ready);
    } else if (wait == Wait::kUntil) {
      wake_.wait_until(lock, until, ready);
    }
  }
  if (stop_) return false;
  batch.swap(items_);
  has_input_.store(false, std::memory_order_relaxed);
  return true;
}

}  // namespace fetchworld::sim
