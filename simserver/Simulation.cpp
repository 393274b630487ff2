#include "simserver/Simulation.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <thread>

#include "common/Commands.h"
#include "common/Framing.h"
#include "common/Log.h"
#include "common/Version.h"
#include "common/WireGeometry.h"
#include "simserver/CommandRouting.h"
#include "simserver/net/Handshake.h"
#include "simserver/world/WireConversion.h"

namespace fetchworld::sim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kLockstepSpin = std::chrono::microseconds(200);
constexpr std::size_t kMaxMindBytes = 64u << 10;
// The recording's observer: no connection has this id (they count up from 1).
constexpr std::uint64_t kRecorderId = ~std::uint64_t{0};

}  // namespace

struct Simulation::Client {
  std::uint64_t id = 0;
  std::shared_ptr<ConnectionCounters> counters;
  bool welcomed = false;
  wire::Role role = wire::ROLE_UNSPECIFIED;
  std::string name;
  wire::VisionLevel vision = wire::VISION_POLYGON;
  int avatar = -1;
  std::uint64_t salt = 0;
  bool minds_sent = false;  // a teacher's or observer's first percept carries every Mind
  bool refused = false;     // its token was wrong: nothing more it sends is looked at
};

Simulation::Simulation(const WorldSpec& spec, SimulationOptions options, Outbox outbox)
    : spec_(spec),
      options_(options),
      outbox_(std::move(outbox)),
      gate_(options_.lockstep, options_.lockstep_timeout) {
  if (options_.record) {
    wire::RecordingHeader header;
    header.set_format_version(kRecordingFormat);
    header.set_world_json(options_.record->world_json);
    header.set_seed(options_.seed);
    for (const auto& f : options_.record->flags) header.add_flags(f);
    header.set_server_version(kVersion);
    *header.mutable_welcome() = welcome(nullptr);
    recorder_ = std::make_unique<RecordingWriter>(options_.record->path, header);
    auto c = std::make_unique<Client>();
    c->id = kRecorderId;
    c->welcomed = true;
    c->role = wire::ROLE_OBSERVER;
    c->name = "recording";
    clients_[kRecorderId] = std::move(c);
  }
}

Simulation::~Simulation() = default;

SimulationStats Simulation::stats() const {
  std::lock_guard lock(stats_mutex_);
  return stats_;
}

bool Simulation::isController(const Client& c) const {
  return c.welcomed && (c.role == wire::ROLE_AGENT || c.role == wire::ROLE_TEACHER);
}

void Simulation::sendError(const Client& client, std::uint64_t request_id, wire::ErrorCode code,
                           const std::string& message, bool fatal) {
  if (fatal) {
    FW_LOG(kInfo, "sim") << "closing client " << client.id << ": " << message;
  }
  sim::sendError(outbox_, client.id, request_id, {code, message, fatal});
}

void Simulation::reply(const Client& client, std::uint64_t request_id, const CommandResult& r) {
  sendReply(outbox_, client.id, request_id, r.accepted(), toWire(r.code), r.reason);
}

void Simulation::handle(Incoming& item) {
  switch (item.kind) {
    case Incoming::Kind::kConnected: {
      auto c = std::make_unique<Client>();
      c->id = item.client;
      c->counters = std::move(item.counters);
      c->salt = options_.seed * 0x100000001b3ull + item.client;
      clients_[item.client] = std::move(c);
      ++live_.clients_seen;
      return;
    }
    case Incoming::Kind::kDisconnected: {
      auto it = clients_.find(item.client);
      if (it == clients_.end()) return;
      if (it->second->avatar >= 0) {
        FW_LOG(kInfo, "sim") << "client " << item.client << " (" << it->second->name
                             << ") left; avatar '" << spec_.avatars[it->second->avatar].name
                             << "' is free";
        world_->stop(it->second->avatar, 0);
        world_->takeInbox(it->second->avatar);
        // Those who watch learn that this mind is gone.
        if (auto m = minds_.find(it->second->avatar); m != minds_.end()) {
          wire::Mind gone;
          gone.set_avatar(m->second.avatar());
          gone.set_role(m->second.role());
          gone.set_time(world_->time());
          gone.set_summary("disconnected");
          m->second = gone;
          minds_changed_.push_back(it->second->avatar);
        }
      }
      gate_.forget(item.client);
      clients_.erase(it);
      return;
    }
    case Incoming::Kind::kEnvelope: {
      auto it = clients_.find(item.client);
      if (it == clients_.end()) return;  // already gone
      Client& c = *it->second;
      // Handled: the connection may read more (ConnectionLimits::max_pending).
      if (c.counters) c.counters->pending.fetch_sub(1, std::memory_order_acq_rel);
      // One guess per connection: Hellos sent behind a wrong token are not checked.
      if (c.refused) return;
      const wire::Envelope& e = item.envelope;
      switch (e.body_case()) {
        case wire::Envelope::kHello:
          handleHello(c, e);
          return;
        case wire::Envelope::kCommand:
          if (!c.welcomed) {
            sendError(c, e.request_id(), wire::ERROR_NOT_WELCOMED, "send Hello before any command",
                      false);
            return;
          }
          handleCommand(c, e);
          return;
        case wire::Envelope::kMind:
          handleMind(c, e);
          return;
        case wire::Envelope::BODY_NOT_SET:
          sendError(c, e.request_id(), wire::ERROR_UNEXPECTED_MESSAGE,
                    "envelope carries no message", false);
          return;
        default:
          sendError(c, e.request_id(), wire::ERROR_UNEXPECTED_MESSAGE,
                    "clients may send only Hello, Command and Mind", false);
          return;
      }
    }
  }
}

bool Simulation::holdTurnEnd(Incoming& item) {
  // Commands with `more` apply at once: their client may wait for the reply.
  if (!options_.lockstep || item.kind != Incoming::Kind::kEnvelope ||
      !item.envelope.has_command() || item.envelope.command().more()) {
    return false;
  }
  auto it = clients_.find(item.client);
  if (it == clients_.end() || !it->second->welcomed) return false;
  gate_.answered(it->second->id, it->second->name);
  gate_.hold(std::move(item));
  return true;
}

void Simulation::applyHeld() {
  auto avatarOf = [&](std::uint64_t client) {
    auto it = clients_.find(client);
    // Observers (no avatar) and clients gone since come last.
    return it == clients_.end() || it->second->avatar < 0 ? INT_MAX : it->second->avatar;
  };
  for (auto& item : gate_.takeHeld(avatarOf)) handle(item);
}

void Simulation::handleHello(Client& c, const wire::Envelope& e) {
  const wire::Hello& hello = e.hello();
  if (const auto refusal = checkHello(hello, c.welcomed)) {
    sendError(c, e.request_id(), refusal->code, refusal->message, refusal->fatal);
    return;
  }
  if (hello.role() != wire::ROLE_AGENT && hello.role() != wire::ROLE_TEACHER &&
      hello.role() != wire::ROLE_OBSERVER) {
    sendError(c, e.request_id(), wire::ERROR_BAD_HELLO,
              "Hello needs a role: agent, teacher or observer", true);
    return;
  }
  if (const auto refusal = checkTeacherToken(hello, options_.teacher_token)) {
    ++live_.auth_refusals;
    c.refused = true;
    FW_LOG(kWarn, "sim") << "client " << c.id << " '" << hello.name()
                         << "' asked for the teacher role: " << refusal->message;
    sendError(c, e.request_id(), refusal->code, refusal->message, refusal->fatal);
    return;
  }
  if (hello.role() != wire::ROLE_OBSERVER) {
    const AvatarRole wanted =
        hello.role() == wire::ROLE_AGENT ? AvatarRole::kAgent : AvatarRole::kTeacher;
    for (std::size_t i = 0; i < spec_.avatars.size() && c.avatar < 0; ++i) {
      if (spec_.avatars[i].role != wanted) continue;
      bool taken = false;
      for (const auto& [id, other] : clients_)
        taken = taken || other->avatar == static_cast<int>(i);
      if (!taken) c.avatar = static_cast<int>(i);
    }
    if (c.avatar < 0) {
      sendError(c, e.request_id(), wire::ERROR_NO_SLOT,
                std::string("no free ") + (wanted == AvatarRole::kAgent ? "agent" : "teacher") +
                    " avatar in world '" + spec_.name + "'",
                true);
      return;
    }
    world_->takeInbox(c.avatar);  // nothing sensed before the session began
  }
  c.welcomed = true;
  c.role = hello.role();
  if (c.counters && isController(c)) c.counters->controller.store(true, std::memory_order_relaxed);
  c.name = hello.name();
  c.vision = hello.options().vision();
  wire::Envelope out;
  out.set_protocol_major(kProtocolMajor);
  out.set_request_id(e.request_id());
  *out.mutable_welcome() = welcome(&c);
  outbox_.send(c.id, std::make_shared<const std::string>(encodeFrame(out)), false);
  FW_LOG(kInfo, "sim") << "client " << c.id << " '" << c.name << "' joined as "
                       << wire::Role_Name(c.role)
                       << (c.avatar >= 0 ? " controlling '" + spec_.avatars[c.avatar].name + "'"
                                         : std::string());
  // The current frame, so that the client can act before the world moves on.
  std::vector<wire::WorldEvent> none;
  sendPercept(c, none);
}

wire::Welcome Simulation::welcome(const Client* c) const {
  if (!c) return welcomeFor(spec_, options_.lockstep, nullptr);
  const Welcomed w{c->id, c->avatar, c->role == wire::ROLE_TEACHER};
  return welcomeFor(spec_, options_.lockstep, &w);
}

void Simulation::deliverPercept(const Client& c, std::shared_ptr<const std::string> frame) {
  if (c.id == kRecorderId) {
    recorder_->append(*frame);
    return;
  }
  outbox_.send(c.id, std::move(frame), true);
}

void Simulation::handleCommand(Client& c, const wire::Envelope& e) {
  const wire::Command& command = e.command();
  const CommandSender sender{c.avatar, c.role == wire::ROLE_TEACHER,
                             [&](const std::string& id) { return resolveTarget(c, id); }};
  const CommandResult result = applyCommand(*world_, sender, command, e.request_id());
  if (result.accepted() && c.avatar >= 0 && command.action_case() != wire::Command::kWait) {
    world_->noteAction(c.avatar, findCommand(command.action_case())->name);
  }
  reply(c, e.request_id(), result);
  if (!command.more()) gate_.answered(c.id, c.name);
}

Target Simulation::resolveTarget(const Client& c, const std::string& id) const {
  if (c.role == wire::ROLE_TEACHER) return {world_->findObject(id), world_->findAvatar(id)};
  // Agents name things only by the opaque ids their object vision showed them.
  for (std::size_t i = 0; i < spec_.objects.size(); ++i) {
    if (PerceptBuilder::opaqueId(c.salt, static_cast<int>(i)) == id)
      return {static_cast<int>(i), -1};
  }
  for (std::size_t i = 0; i < spec_.avatars.size(); ++i) {
    if (PerceptBuilder::opaqueAvatarId(c.salt, static_cast<int>(i)) == id) {
      return {-1, static_cast<int>(i)};
    }
  }
  return {};
}

void Simulation::handleMind(Client& c, const wire::Envelope& e) {
  if (!isController(c) || c.avatar < 0) {
    sendError(c, e.request_id(), wire::ERROR_UNEXPECTED_MESSAGE,
              "only an agent or the teacher publishes a Mind", false);
    return;
  }
  if (e.mind().ByteSizeLong() > kMaxMindBytes) {
    sendError(c, e.request_id(), wire::ERROR_FRAME_TOO_LARGE,
              "a Mind may have " + std::to_string(kMaxMindBytes) + " bytes at most, not " +
                  std::to_string(e.mind().ByteSizeLong()),
              false);
    return;
  }
  wire::Mind& mind = minds_[c.avatar] = e.mind();
  mind.set_avatar(spec_.avatars[c.avatar].name);
  mind.set_role(c.role);
  mind.set_time(world_->time());
  if (std::find(minds_changed_.begin(), minds_changed_.end(), c.avatar) == minds_changed_.end()) {
    minds_changed_.push_back(c.avatar);
  }
}

void Simulation::sendPercept(Client& c, const std::vector<wire::WorldEvent>& events,
                             ObserverFrames* shared) {
  const std::uint64_t dropped = c.counters ? c.counters->percepts_dropped.load() : 0;
  const bool observer = c.role == wire::ROLE_OBSERVER && c.avatar < 0;
  std::shared_ptr<const std::string> frame;
  // An observer's first percept carries every Mind, so it is its own.
  if (observer && shared && c.minds_sent) {
    auto& slot = shared->frames[dropped];
    if (!slot) {
      if (shared->percept.empty()) shared->percept = buildPercept(c, events, 0).SerializeAsString();
      slot = std::make_shared<const std::string>(encodePerceptFrame(shared->percept, dropped));
    }
    frame = slot;
  } else {
    wire::Envelope envelope;
    envelope.set_protocol_major(kProtocolMajor);
    *envelope.mutable_percept() = buildPercept(c, events, dropped);
    frame = std::make_shared<const std::string>(encodeFrame(envelope));
  }
  if (c.role != wire::ROLE_AGENT) c.minds_sent = true;
  live_.percept_bytes += frame->size();
  ++live_.percepts_sent;
  gate_.perceptSent(c.id, frame_, isController(c));
  deliverPercept(c, std::move(frame));
}

wire::Percept Simulation::buildPercept(Client& c, const std::vector<wire::WorldEvent>& events,
                                       std::uint64_t dropped) {
  wire::Percept p;
  p.set_frame(frame_);
  p.set_time(world_->time());
  p.set_frames_dropped(dropped);
  if (c.role == wire::ROLE_AGENT) {
    percepts_->addPolygonVision(c.avatar, p);
    if (c.vision == wire::VISION_OBJECT) {
      percepts_->addObjectVision(c.avatar, false, c.salt, p);
      percepts_->addAvatars(c.avatar, false, c.salt, p);
    }
    // Agents see no world events, but may know where an episode begins.
    for (const auto& e : events) tellAgent(e, p);
  } else {
    // Teachers and observers see every object by name, and every avatar.
    percepts_->addObjectVision(-1, true, 0, p);
    percepts_->addAvatars(p);
    for (const auto& e : events) *p.add_events() = e;
    if (!c.minds_sent) {
      for (const auto& [avatar, mind] : minds_) *p.add_minds() = mind;
    } else {
      for (const int avatar : minds_changed_) *p.add_minds() = minds_.at(avatar);
    }
  }
  if (c.avatar >= 0) {
    const bool names = c.role != wire::ROLE_AGENT;
    percepts_->addProprioception(c.avatar, p, names || c.vision == wire::VISION_OBJECT, names,
                                 c.salt);
    AvatarInbox inbox = world_->takeInbox(c.avatar);
    for (const auto& s : inbox.statuses) *p.add_statuses() = toWire(s);
    for (const auto& h : inbox.heard) *p.add_heard() = toWire(h);
    for (const auto& r : inbox.rewards) *p.add_rewards() = toWire(r);
    for (const auto& t : inbox.touch) *p.add_touch() = toWire(t);
  }
  return p;
}

void Simulation::advance() {
  // Avatars nobody controls still sense things; forget it so it never piles up.
  for (std::size_t a = 0; a < spec_.avatars.size(); ++a) {
    bool owned = false;
    for (const auto& [id, c] : clients_) owned = owned || c->avatar == static_cast<int>(a);
    if (!owned) world_->takeInbox(static_cast<int>(a));
  }
  world_->advancePercept();
  ++frame_;
  std::vector<wire::WorldEvent> events;
  for (const auto& e : world_->takeEvents()) events.push_back(toWire(e));
  ObserverFrames observer_frames;
  for (auto& [id, c] : clients_) {
    if (c->welcomed && isController(*c)) sendPercept(*c, events, &observer_frames);
  }
  outbox_.flush();
  for (auto& [id, c] : clients_) {
    if (c->welcomed && !isController(*c)) sendPercept(*c, events, &observer_frames);
  }
  if (outbox_.flushDeferred) outbox_.flushDeferred();
  minds_changed_.clear();
  gate_.framesSent(Clock::now());
}

bool Simulation::waitForInput(std::vector<Incoming>& batch, Clock::time_point next_frame) {
  bool timed_out = false;
  const bool can_advance = started_ && gate_.open(timed_out);
  // In lockstep an answer usually comes within microseconds: spinning
  // briefly saves the wake-up latency that would otherwise cap the
  // real-time factor (see scripts/bench-world).
  if (!can_advance && gate_.lockstep() && started_) {
    const auto spin_until = Clock::now() + kLockstepSpin;
    while (!inbox_.hasInput() && Clock::now() < spin_until) std::this_thread::yield();
  }
  // Sleep until there is input, or until the next frame is due and allowed.
  if (!can_advance) {
    if (gate_.timesOut() && started_)
      return inbox_.take(batch, Inbox::Wait::kUntil, gate_.deadline());
    return inbox_.take(batch, Inbox::Wait::kForever);
  }
  if (options_.speed > 0) return inbox_.take(batch, Inbox::Wait::kUntil, next_frame);
  return inbox_.take(batch, Inbox::Wait::kNo);
}

void Simulation::handleBatch(std::vector<Incoming>& batch) {
  // Agents and teachers first, and their replies out before the rest is
  // handled: a crowd of observers (or a flood from one) does not delay them.
  // Each client's items keep their order.
  controller_items_.resize(batch.size());
  bool any_other = false;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    auto it = clients_.find(batch[i].client);
    controller_items_[i] = it != clients_.end() && isController(*it->second);
    any_other = any_other || !controller_items_[i];
  }
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (controller_items_[i] && !holdTurnEnd(batch[i])) handle(batch[i]);
  }
  if (any_other) {
    outbox_.flush();
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (!controller_items_[i] && !holdTurnEnd(batch[i])) handle(batch[i]);
    }
  }
  batch.clear();
}

bool Simulation::startWhenJoined() {
  if (started_) return true;
  int controllers = 0;
  for (const auto& [id, c] : clients_) controllers += isController(*c);
  if (controllers < options_.wait_clients) return false;
  started_ = true;
  FW_LOG(kInfo, "sim") << controllers << " clients connected; the world starts";
  return true;
}

void Simulation::publishStats(Clock::time_point wall_start) {
  live_.frames = frame_;
  live_.steps = world_->stepCount();
  live_.sim_time = world_->time();
  live_.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  live_.world = world_->counters();
  std::lock_guard lock(stats_mutex_);
  stats_ = live_;
}

void Simulation::run() {
  world_ = std::make_unique<World>(spec_, options_.seed);
  percepts_ = std::make_unique<PerceptBuilder>(*world_);
  const double period = spec_.physics.step * spec_.stepsPerPercept();
  const auto wall_start = Clock::now();
  auto next_frame = wall_start;
  gate_.framesSent(wall_start);
  started_ = options_.wait_clients <= 0;
  std::vector<Incoming> batch;
  while (true) {
    // Replies and percepts of the last pass go out together, before any wait.
    outbox_.flush();
    if (!waitForInput(batch, next_frame)) break;
    handleBatch(batch);
    if (!started_) {
      if (!startWhenJoined()) continue;
      next_frame = Clock::now();
    }
    bool timed_out = false;
    if (!gate_.open(timed_out)) continue;
    const auto now = Clock::now();
    if (options_.speed > 0 && now < next_frame) continue;
    if (timed_out) {
      ++live_.lockstep_timeouts;
      gate_.markAbsent([&](std::uint64_t id) { return clients_.at(id)->name; });
    }
    applyHeld();
    advance();
    if (options_.speed > 0) {
      next_frame += std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(period / options_.speed));
      // After a stall, do not race to catch up.
      if (now - next_frame > std::chrono::seconds(1)) next_frame = now;
    }
    publishStats(wall_start);
    if (options_.duration > 0 && world_->time() >= options_.duration - 1e-9) break;
  }
  live_.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  std::lock_guard lock(stats_mutex_);
  stats_ = live_;
}

}  // namespace fetchworld::sim
