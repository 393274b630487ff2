#include "simserver/replay/Replay.h"

#include <cmath>

#include "common/Framing.h"
#include "common/Log.h"
#include "common/Version.h"
#include "simserver/net/Handshake.h"

namespace fetchworld::sim {

Replay::Replay(Recording recording, double speed, int wait_clients, Outbox outbox)
    : recording_(std::move(recording)),
      speed_(speed),
      wait_clients_(wait_clients),
      outbox_(std::move(outbox)) {}

SimulationStats Replay::stats() const {
  std::lock_guard lock(stats_mutex_);
  return stats_;
}

void Replay::error(std::uint64_t id, std::uint64_t request_id, wire::ErrorCode code,
                   const std::string& message, bool fatal) {
  sendError(outbox_, id, request_id, {code, message, fatal});
}

void Replay::reply(std::uint64_t id, std::uint64_t request_id, bool accepted, wire::RejectCode code,
                   const std::string& reason) {
  sendReply(outbox_, id, request_id, accepted, code, reason);
}

void Replay::handle(Incoming& item) {
  switch (item.kind) {
    case Incoming::Kind::kConnected:
      clients_[item.client] = Client{std::move(item.counters), false};
      ++live_.clients_seen;
      return;
    case Incoming::Kind::kDisconnected:
      clients_.erase(item.client);
      return;
    case Incoming::Kind::kEnvelope:
      break;
  }
  auto it = clients_.find(item.client);
  if (it == clients_.end()) return;
  Client& c = it->second;
  if (c.counters) c.counters->pending.fetch_sub(1, std::memory_order_acq_rel);
  const wire::Envelope& e = item.envelope;
  if (e.has_hello()) {
    handleHello(item.client, c, e);
  } else if (!c.welcomed) {
    error(item.client, e.request_id(), wire::ERROR_NOT_WELCOMED, "send Hello first", false);
  } else if (e.has_replay_control()) {
    handleControl(item.client, e);
  } else if (e.has_command()) {
    if (e.command().has_wait()) {
      reply(item.client, e.request_id(), true, wire::REJECT_UNSPECIFIED, "");
    } else {
      reply(item.client, e.request_id(), false, wire::REJECT_NOT_ALLOWED,
            "a replay takes only wait, and ReplayControl to pause, seek and set the pace");
    }
  } else {
    error(item.client, e.request_id(), wire::ERROR_UNEXPECTED_MESSAGE,
          "a replay takes only Hello, Command (wait) and ReplayControl", false);
  }
}

void Replay::handleHello(std::uint64_t id, Client& c, const wire::Envelope& e) {
  const wire::Hello& hello = e.hello();
  if (const auto refusal = checkHello(hello, c.welcomed)) {
    error(id, e.request_id(), refusal->code, refusal->message, refusal->fatal);
    return;
  }
  if (hello.role() != wire::ROLE_OBSERVER) {
    error(id, e.request_id(), wire::ERROR_NO_SLOT,
          "a replay has no avatar to control: connect as an observer", true);
    return;
  }
  c.welcomed = true;
  if (wait_clients_ > 0 && --wait_clients_ == 0) restartClock();
  wire::Envelope out;
  out.set_protocol_major(kProtocolMajor);
  out.set_request_id(e.request_id());
  *out.mutable_welcome() = recording_.header().welcome();
  out.mutable_welcome()->set_session_id(id);
  out.mutable_welcome()->set_replay(true);
  out.mutable_welcome()->set_replay_start(recording_.percepts().front().time());
  out.mutable_welcome()->set_replay_end(recording_.percepts().back().time());
  outbox_.send(id, std::make_shared<const std::string>(encodeFrame(out)), false);
  sendFirst(id);
}

void Replay::handleControl(std::uint64_t id, const wire::Envelope& e) {
  const wire::ReplayControl& control = e.replay_control();
  if (control.has_speed() && !(control.speed() > 0 && control.speed() <= 1e6)) {
    reply(id, e.request_id(), false, wire::REJECT_BAD_ARGUMENT,
          "speed must be more than 0 and at most 1e6");
    return;
  }
  if (control.has_seek() && !std::isfinite(control.seek())) {
    reply(id, e.request_id(), false, wire::REJECT_BAD_ARGUMENT, "seek must be a finite time");
    return;
  }
  if (control.has_pause()) paused_ = control.pause();
  if (control.has_speed()) speed_ = control.speed();
  if (control.has_seek()) {
    const auto& percepts = recording_.percepts();
    std::size_t i = 0;
    while (i + 1 < percepts.size() && percepts[i].time() < control.seek()) ++i;
    position_ = i;
    // Everyone watching starts again from here, with the minds known at this point.
    for (const auto& [other, client] : clients_) {
      if (client.welcomed) sendFirst(other);
    }
  }
  restartClock();
  reply(id, e.request_id(), true, wire::REJECT_UNSPECIFIED, "");
}

void Replay::sendFirst(std::uint64_t id) {
  std::map<std::string, wire::Mind> minds;
  const auto& percepts = recording_.percepts();
  for (std::size_t i = 0; i < position_; ++i) {
    for (const auto& m : percepts[i].minds()) minds[m.avatar()] = m;
  }
  if (minds.empty()) {
    outbox_.send(id, recording_.frames()[position_], true);
  } else {
    wire::Envelope envelope;
    envelope.set_protocol_major(kProtocolMajor);
    *envelope.mutable_percept() = percepts[position_];
    for (const auto& m : percepts[position_].minds()) minds[m.avatar()] = m;
    envelope.mutable_percept()->clear_minds();
    for (const auto& [avatar, m] : minds) *envelope.mutable_percept()->add_minds() = m;
    outbox_.send(id, std::make_shared<const std::string>(encodeFrame(envelope)), true);
  }
  ++live_.percepts_sent;
}

void Replay::sendCurrent() {
  const auto& frame = recording_.frames()[position_];
  for (const auto& [id, c] : clients_) {
    if (!c.welcomed) continue;
    outbox_.send(id, frame, true);
    ++live_.percepts_sent;
    live_.percept_bytes += frame->size();
  }
  ++live_.frames;
  live_.sim_time = recording_.percepts()[position_].time();
}

Replay::Clock::time_point Replay::due(std::size_t index) const {
  const double seconds = (recording_.percepts()[index].time() - origin_time_) / speed_;
  return origin_wall_ + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(std::max(0.0, seconds)));
}

void Replay::restartClock() {
  origin_wall_ = Clock::now();
  origin_time_ = recording_.percepts()[position_].time();
}

void Replay::run() {
  const auto start = Clock::now();
  restartClock();
  const std::size_t last = recording_.frames().size() - 1;
  bool announced_end = false;
  std::vector<Incoming> batch;
  while (true) {
    const bool playing = !paused_ && wait_clients_ <= 0 && position_ < last;
    const bool running = playing ? inbox_.take(batch, Inbox::Wait::kUntil, due(position_ + 1))
                                 : inbox_.take(batch, Inbox::Wait::kForever);
    if (!running) break;
    for (auto& item : batch) handle(item);
    batch.clear();
    // Every frame that is due goes out: a slow client's connection keeps the newest.
    while (!paused_ && wait_clients_ <= 0 && position_ < last &&
           Clock::now() >= due(position_ + 1)) {
      ++position_;
      sendCurrent();
    }
    if (position_ == last && !announced_end) {
      announced_end = true;
      FW_LOG(kInfo, "replay") << "the recording ends at frame " << position_
                              << "; serving it until stopped";
    }
    outbox_.flush();
    live_.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    std::lock_guard lock(stats_mutex_);
    stats_ = live_;
  }
  outbox_.flush();
}

}  // namespace fetchworld::sim
