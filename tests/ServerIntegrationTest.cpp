// Socket-level integration tests against the real simserver process on an
// ephemeral port, with real clients. No mocks.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "ServerProcess.h"
#include "TestPaths.h"
#include "common/Client.h"
#include "common/Framing.h"
#include "common/Version.h"
#include "teacher/scripted/ScriptedDemo.h"

using namespace fetchworld;
using namespace std::chrono_literals;
using test::ServerProcess;

namespace {

// A short curriculum: one lift rewarded, then two fetches.
teacher::Curriculum shortCurriculum(std::uint64_t seed) {
  teacher::Curriculum c = teacher::Curriculum::load(FETCHWORLD_CURRICULA_DIR "/fetch.json");
  c.seed = seed;
  c.stages[0].episodes = 1;
  c.stages[1].episodes = 2;
  c.criterion = {2, 2};
  return c;
}

wire::Percept nextPercept(Client& c, std::chrono::milliseconds timeout = 5000ms) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    auto e = c.receive(200ms);
    if (e && e->has_percept()) return e->percept();
    if (e && e->has_error()) FAIL("unexpected error: " << e->error().message());
  }
  FAIL("no percept within the timeout");
  return {};
}

// The next envelope that is an Error (skipping percepts and replies).
wire::Error nextError(Client& c) {
  for (int i = 0; i < 200; ++i) {
    auto e = c.receive(100ms);
    if (e && e->has_error()) return e->error();
  }
  FAIL("no Error envelope arrived");
  return {};
}

// Connects `client` to the server and says Hello in `role`.
wire::Welcome join(Client& client, const ServerProcess& server, wire::Role role,
                   const std::string& name, const wire::HelloOptions& options = {}) {
  client.connect("127.0.0.1", server.port());
  return client.hello(role, name, options);
}

wire::Command waitCommand() {
  wire::Command w;
  w.mutable_wait();
  return w;
}

}  // namespace

TEST_CASE("handshake: Welcome describes the world, then percepts arrive", "[integration]") {
  ServerProcess server({"--speed", "20"});
  Client agent;
  const wire::Welcome w = join(agent, server, wire::ROLE_AGENT, "test-agent");
  CHECK(w.avatar() == "dog");
  CHECK(w.world().name() == "fetch-room");
  CHECK(w.world().object_count() == 4);
  CHECK(w.protocol_major() == 1);
  CHECK(w.percept_period() == Approx(0.1));
  bool lists_lift = false;
  for (const auto& a : w.world().actions()) lists_lift = lists_lift || a == "lift";
  CHECK(lists_lift);
  const wire::Percept p1 = nextPercept(agent);
  const wire::Percept p2 = nextPercept(agent);
  CHECK(p2.frame() > p1.frame());
  CHECK(p2.time() > p1.time());
  CHECK(p1.polygons_size() > 0);  // polygon vision by default...
  CHECK(p1.objects_size() == 0);  // ...with no object names or ids
  CHECK(p1.self().energy() > 0.9);
}

TEST_CASE("object vision gives opaque ids that goto can follow", "[integration]") {
  ServerProcess server({"--speed", "20"});
  Client agent;
  agent.connect("127.0.0.1", server.port());
  wire::HelloOptions options;
  options.set_vision(wire::VISION_OBJECT);
  agent.hello(wire::ROLE_AGENT, "object-viewer", options);
  wire::Percept p = nextPercept(agent);
  for (int i = 0; i < 5 && p.objects_size() == 0; ++i) p = nextPercept(agent);
  REQUIRE(p.objects_size() > 0);
  for (const auto& o : p.objects()) {
    CHECK(o.id().rfind("o", 0) == 0);
    CHECK(o.id() != "ball");
    CHECK_FALSE(o.shape().empty());
  }
  wire::Command go;
  go.mutable_goto_()->set_object(p.objects(0).id());
  CHECK(agent.awaitReply(agent.send(go)).accepted());
  go.mutable_goto_()->set_object("ball");  // names are not the agent's to use
  const auto reply = agent.awaitReply(agent.send(go));
  CHECK(reply.code() == wire::REJECT_UNKNOWN_TARGET);
}

TEST_CASE("an agent can go to an avatar by its id and sees where an episode begins",
          "[integration]") {
  ServerProcess server({"--speed", "20"});
  Client agent, teacher;
  wire::HelloOptions options;
  options.set_vision(wire::VISION_OBJECT);
  join(agent, server, wire::ROLE_AGENT, "object-viewer", options);
  join(teacher, server, wire::ROLE_TEACHER, "teacher");
  // Turn until the teacher is in view.
  std::string teacher_id;
  for (int i = 0; i < 40 && teacher_id.empty(); ++i) {
    const wire::Percept p = nextPercept(agent);
    for (const auto& a : p.avatars()) {
      if (a.role() == wire::ROLE_TEACHER) teacher_id = a.id();
    }
    if (i % 10 == 0) {
      wire::Command turn;
      turn.mutable_turn()->set_angle(1.5);
      agent.send(turn);
    }
  }
  REQUIRE_FALSE(teacher_id.empty());
  wire::Command go;
  go.mutable_goto_()->set_object(teacher_id);
  const std::uint64_t id = agent.send(go);
  REQUIRE(agent.awaitReply(id).accepted());
  bool arrived = false;
  for (int i = 0; i < 300 && !arrived; ++i) {
    const wire::Percept p = nextPercept(agent);
    for (const auto& s : p.statuses()) {
      arrived = arrived || (s.request_id() == id && s.state() == wire::ACTION_DONE);
    }
  }
  CHECK(arrived);
  wire::Command reset;
  reset.mutable_reset_episode();
  REQUIRE(teacher.awaitReply(teacher.send(reset)).accepted());
  bool told = false;
  for (int i = 0; i < 5 && !told; ++i) told = nextPercept(agent).episode_reset();
  CHECK(told);
}

TEST_CASE("a protocol major mismatch is refused with a clear error", "[integration]") {
  ServerProcess server({"--speed", "20"});
  Client c;
  c.connect("127.0.0.1", server.port());
  wire::Envelope e;
  e.set_protocol_major(2);
  e.mutable_hello()->set_protocol_major(2);
  e.mutable_hello()->set_role(wire::ROLE_AGENT);
  c.sendEnvelope(e);
  const wire::Error err = nextError(c);
  CHECK(err.code() == wire::ERROR_VERSION_MISMATCH);
  CHECK(err.fatal());
  CHECK_THAT(err.message(), Catch::Contains("server speaks protocol 1." +
                                            std::to_string(kProtocolMinor) + ", client sent 2.0"));
  CHECK_THROWS_AS(c.receive(2000ms), ClientError);  // the server closed the connection
}

TEST_CASE("a second agent finds no free slot, an observer is still welcome", "[integration]") {
  ServerProcess server({"--speed", "20"});
  Client first, second, observer;
  join(first, server, wire::ROLE_AGENT, "one");
  second.connect("127.0.0.1", server.port());
  CHECK_THROWS_WITH(second.hello(wire::ROLE_AGENT, "two"),
                    Catch::Contains("ERROR_NO_SLOT") && Catch::Contains("no free agent avatar"));
  observer.connect("127.0.0.1", server.port());
  CHECK(observer.hello(wire::ROLE_OBSERVER, "viewer").avatar().empty());
  const wire::Percept p = nextPercept(observer);
  CHECK(p.objects_size() == 4);
  CHECK(p.avatars_size() == 2);
}

TEST_CASE("observers see the same frames, each world event once", "[integration]") {
  // Their frames are encoded once for all of them (Simulation::sendPercept).
  ServerProcess server({"--speed", "20"});
  Client teacher, a, b;
  join(teacher, server, wire::ROLE_TEACHER, "teacher");
  join(a, server, wire::ROLE_OBSERVER, "a");
  join(b, server, wire::ROLE_OBSERVER, "b");
  wire::Command say;
  say.mutable_say()->set_text("hello");
  REQUIRE(teacher.awaitReply(teacher.send(say)).accepted());
  auto saidIn = [](Client& c) {
    std::vector<std::uint64_t> frames;
    for (int i = 0; i < 15; ++i) {
      const wire::Percept p = nextPercept(c);
      for (const auto& e : p.events()) {
        if (e.kind() == wire::WorldEvent::SAID && e.text() == "hello") frames.push_back(p.frame());
      }
    }
    return frames;
  };
  const auto in_a = saidIn(a), in_b = saidIn(b);
  CHECK(in_a.size() == 1);
  CHECK(in_a == in_b);
}

TEST_CASE("a crowd of observers, written a few at a time, each gets every frame in order",
          "[integration]") {
  // More observers than one turn of the I/O thread writes (Server.cpp's kObserverTurn).
  ServerProcess server({"--speed", "realtime"});
  std::vector<Client> crowd(20);
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    join(crowd[i], server, wire::ROLE_OBSERVER, "observer-" + std::to_string(i));
  }
  // From a frame every observer had joined by, ten frames in a row.
  std::uint64_t start = 0;
  for (auto& c : crowd) start = std::max(start, nextPercept(c).frame());
  start += 2;
  for (auto& c : crowd) {
    std::vector<std::uint64_t> frames;
    while (frames.size() < 10) {
      const std::uint64_t f = nextPercept(c).frame();
      if (f >= start) frames.push_back(f);
    }
    for (std::size_t k = 0; k < frames.size(); ++k) CHECK(frames[k] == start + k);
  }
}

TEST_CASE("a teacher throws the ball and grants a reward the agent receives", "[integration]") {
  ServerProcess server({"--speed", "20"});
  Client teacher, agent;
  join(teacher, server, wire::ROLE_TEACHER, "teacher");
  join(agent, server, wire::ROLE_AGENT, "agent");

  wire::Command toss;
  toss.mutable_throw_()->set_object("ball");
  toss.mutable_throw_()->mutable_direction()->set_x(1);
  toss.mutable_throw_()->mutable_direction()->set_z(0.5);
  toss.mutable_throw_()->set_speed(4);
  REQUIRE(teacher.awaitReply(teacher.send(toss)).accepted());
  bool thrown_event = false, ball_flew = false;
  // Percepts queued before the throw come first; under a sanitizer there can be many.
  for (int i = 0; i < 100 && !(thrown_event && ball_flew); ++i) {
    const wire::Percept p = nextPercept(teacher);
    for (const auto& e : p.events())
      thrown_event = thrown_event || e.kind() == wire::WorldEvent::THROWN;
    for (const auto& o : p.objects()) {
      if (o.id() == "ball" && o.position().z() > 0.5 && o.velocity().x() > 2) ball_flew = true;
    }
  }
  CHECK(thrown_event);
  CHECK(ball_flew);

  wire::Command reward;
  reward.mutable_reward()->set_agent("dog");
  reward.mutable_reward()->set_value(0.75);
  REQUIRE(teacher.awaitReply(teacher.send(reward)).accepted());
  double got = 0;
  for (int i = 0; i < 20 && got == 0; ++i) {
    const wire::Percept p = nextPercept(agent);
    for (const auto& r : p.rewards()) got += r.value();
  }
  CHECK(got == 0.75);

  wire::Command bad = reward;
  bad.mutable_reward()->set_agent("nobody");
  const auto reply = teacher.awaitReply(teacher.send(bad));
  CHECK_FALSE(reply.accepted());
  CHECK(reply.code() == wire::REJECT_UNKNOWN_TARGET);
  CHECK_THAT(reply.reason(), Catch::Contains("nobody"));
}

TEST_CASE("a polygon-vision agent fetches the thrown ball to the teacher's feet", "[integration]") {
  ServerProcess server({"--lockstep", "--speed", "max", "--wait-clients", "2", "--seed", "3"});
  teacher::ScriptedDemoOptions o;
  o.port = server.port();
  o.curriculum = shortCurriculum(3);
  o.max_wall_seconds = 120;
  std::ostringstream progress;
  const teacher::ScriptedDemoResult r = teacher::runScriptedDemo(o, progress);
  INFO(progress.str());
  CHECK(r.episodes == 3);
  CHECK(r.successes == 3);
  CHECK(r.criterion_met);
  CHECK(r.lifts >= 3);
  CHECK(r.rewards_received == 3);  // the lift of stage 1, then a return per stage-2 episode
  CHECK(r.agent_saw_only_polygons);
}

TEST_CASE("lockstep runs with the same seed are exactly repeatable", "[integration]") {
  auto run = [](std::uint64_t seed) {
    ServerProcess server(
        {"--lockstep", "--speed", "max", "--wait-clients", "2", "--seed", std::to_string(seed)});
    teacher::ScriptedDemoOptions o;
    o.port = server.port();
    o.curriculum = shortCurriculum(seed);
    std::ostringstream progress;
    teacher::runScriptedDemo(o, progress);
    return progress.str();
  };
  const std::string a = run(5), b = run(5), c = run(6);
  CHECK(a == b);  // the same episode times to the last printed digit
  CHECK(a != c);  // and a different seed throws differently
}

TEST_CASE("a garbage frame closes only its own connection", "[integration]") {
  ServerProcess server({"--speed", "20"});
  Client good, bad;
  join(good, server, wire::ROLE_AGENT, "good");
  join(bad, server, wire::ROLE_OBSERVER, "bad");
  bad.sendRaw(std::string("\0\0\0\x06", 4) + "\xff\xff\xff\xff\xff\xff");
  const wire::Error err = nextError(bad);
  CHECK(err.code() == wire::ERROR_BAD_FRAME);
  CHECK(err.fatal());
  CHECK_THROWS_AS(
      [&] {
        for (int i = 0; i < 100; ++i) bad.receive(100ms);
      }(),
      ClientError);
  // The other client is undisturbed.
  const auto first = nextPercept(good).frame();
  for (int i = 0; i < 5; ++i) nextPercept(good);
  CHECK(nextPercept(good).frame() > first);
  CHECK(server.running());
}

TEST_CASE("an oversized frame is refused and closes only that connection", "[integration]") {
  ServerProcess server({"--speed", "20"});
  Client c, other;
  join(other, server, wire::ROLE_OBSERVER, "other");
  c.connect("127.0.0.1", server.port());
  c.sendRaw(std::string("\x7f\xff\xff\xff", 4));
  const wire::Error err = nextError(c);
  CHECK(err.code() == wire::ERROR_FRAME_TOO_LARGE);
  CHECK_THAT(err.message(), Catch::Contains("exceeds the limit"));
  nextPercept(other);
  CHECK(server.running());
}

TEST_CASE("commands the role may not send are rejected and the connection stays open",
          "[integration]") {
  ServerProcess server({"--speed", "20"});
  Client agent, observer, early;
  join(agent, server, wire::ROLE_AGENT, "agent");
  wire::Command toss;
  toss.mutable_throw_()->set_object("ball");
  toss.mutable_throw_()->mutable_direction()->set_x(1);
  toss.mutable_throw_()->set_speed(3);
  auto reply = agent.awaitReply(agent.send(toss));
  CHECK_FALSE(reply.accepted());
  CHECK(reply.code() == wire::REJECT_NOT_ALLOWED);
  wire::Command reset;
  reset.mutable_reset_episode();
  CHECK(agent.awaitReply(agent.send(reset)).code() == wire::REJECT_NOT_ALLOWED);
  // Still connected: a legal command is accepted.
  wire::Command turn;
  turn.mutable_turn()->set_angle(0.5);
  CHECK(agent.awaitReply(agent.send(turn)).accepted());
  // An impossible action gets a reason.
  wire::Command drop;
  drop.mutable_drop();
  reply = agent.awaitReply(agent.send(drop));
  CHECK(reply.code() == wire::REJECT_NOT_HOLDING);
  wire::Command empty;
  CHECK(agent.awaitReply(agent.send(empty)).code() == wire::REJECT_NO_ACTION);

  join(observer, server, wire::ROLE_OBSERVER, "observer");
  CHECK(observer.awaitReply(observer.send(turn)).code() == wire::REJECT_NOT_ALLOWED);
  CHECK(observer.awaitReply(observer.send(waitCommand())).accepted());

  early.connect("127.0.0.1", server.port());
  early.send(turn);
  const wire::Error err = nextError(early);
  CHECK(err.code() == wire::ERROR_NOT_WELCOMED);
  CHECK_FALSE(err.fatal());
  CHECK(early.hello(wire::ROLE_TEACHER, "late").avatar() == "teacher");
}

TEST_CASE("lockstep: the world waits for every agent's answer", "[integration]") {
  ServerProcess server({"--lockstep", "--speed", "max"});
  Client agent;
  join(agent, server, wire::ROLE_AGENT, "agent");
  const wire::Percept first = nextPercept(agent);
  // No answer: no new frame.
  auto e = agent.receive(300ms);
  CHECK_FALSE((e && e->has_percept()));
  // A command with `more` does not end the turn either.
  wire::Command say;
  say.mutable_say()->set_text("hello");
  say.set_more(true);
  agent.send(say);
  for (int i = 0; i < 3; ++i) {
    e = agent.receive(100ms);
    CHECK_FALSE((e && e->has_percept()));
  }
  agent.send(waitCommand());
  const wire::Percept second = nextPercept(agent);
  CHECK(second.frame() == first.frame() + 1);
  CHECK(second.time() == Approx(first.time() + 0.1));
}

TEST_CASE("lockstep: a silent teacher is absent after the timeout and stalls nobody",
          "[integration]") {
  // The default --lockstep-timeout (2 s): a teacher that says Hello and then
  // never answers once stopped the world for good.
  ServerProcess server({"--lockstep", "--speed", "max", "--lockstep-timeout", "0.5"});
  Client teacher, agent;
  join(teacher, server, wire::ROLE_TEACHER, "silent");
  join(agent, server, wire::ROLE_AGENT, "agent");
  std::uint64_t frame = nextPercept(agent).frame();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 20; ++i) {
    agent.send(waitCommand());
    const std::uint64_t next = nextPercept(agent).frame();
    CHECK(next == frame + 1);
    frame = next;
  }
  // Only the first frame waited for the teacher; the other 19 went at the agent's pace.
  CHECK(std::chrono::steady_clock::now() - start < 3s);
  // Once it answers, it is waited for again: the agent's answer alone is not enough.
  teacher.send(waitCommand());
  agent.send(waitCommand());
  frame = nextPercept(agent).frame();
  agent.send(waitCommand());
  auto e = agent.receive(200ms);
  CHECK_FALSE((e && e->has_percept()));
  CHECK(nextPercept(agent).frame() == frame + 1);  // until it is absent again
}

TEST_CASE("simserver's default lockstep timeout is a safe one", "[integration]") {
  ServerProcess server({"--lockstep", "--speed", "max"});
  Client teacher, agent;
  join(teacher, server, wire::ROLE_TEACHER, "silent");
  join(agent, server, wire::ROLE_AGENT, "agent");
  const std::uint64_t first = nextPercept(agent).frame();
  agent.send(waitCommand());
  CHECK(nextPercept(agent, 10000ms).frame() == first + 1);  // after at most the timeout
}

TEST_CASE("lockstep: a frame's commands apply in avatar order, whoever sends first",
          "[integration]") {
  ServerProcess server({"--lockstep", "--speed", "max", "--wait-clients", "2"});
  Client teacher, agent, observer;
  join(teacher, server, wire::ROLE_TEACHER, "teacher");
  join(agent, server, wire::ROLE_AGENT, "agent");
  join(observer, server, wire::ROLE_OBSERVER, "observer");
  nextPercept(teacher);
  nextPercept(agent);
  auto say = [](const std::string& text) {
    wire::Command c;
    c.mutable_say()->set_text(text);
    return c;
  };
  // Who spoke, in the order the world applied it.
  auto speakers = [&](Client& first, const std::string& a, Client& second, const std::string& b) {
    first.send(say(a));
    std::this_thread::sleep_for(100ms);
    second.send(say(b));
    std::vector<std::string> order;
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (order.size() < 2 && std::chrono::steady_clock::now() < deadline) {
      const wire::Percept p = nextPercept(observer);
      for (const auto& e : p.events()) {
        if (e.kind() == wire::WorldEvent::SAID) order.push_back(e.actor());
      }
    }
    nextPercept(teacher);
    nextPercept(agent);
    return order;
  };
  const auto agent_first = speakers(agent, "woof", teacher, "fetch");
  const auto teacher_first = speakers(teacher, "fetch", agent, "woof");
  REQUIRE(agent_first.size() == 2);
  CHECK(agent_first == teacher_first);
  CHECK(agent_first.front() == "teacher");  // the world file lists the teacher's avatar first
}

TEST_CASE("a client that stops reading loses stale percepts but stalls nobody", "[integration]") {
  ServerProcess server({"--speed", "max"});
  Client slow, observer;
  join(slow, server, wire::ROLE_AGENT, "slow");
  join(observer, server, wire::ROLE_OBSERVER, "observer");
  const auto before = nextPercept(observer).frame();
  // The slow client reads nothing for a while, and for frames enough to fill
  // its socket's buffers on a slow machine too (a sanitizer build stepping
  // fewer of them in the time); the observer keeps up.
  std::uint64_t latest = before;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < start + 1500ms ||
         (latest < before + 5000 && std::chrono::steady_clock::now() < start + 20s)) {
    latest = nextPercept(observer).frame();
  }
  // The world kept running (a stalled one would not move; a loaded sanitizer
  // build on two cores still steps some 600 frames a second).
  CHECK(latest > before + 100);
  // Now the slow client reads: frames were skipped and counted, after what
  // the socket's buffers held (thousands of percepts, small since the
  // corners are packed: a count of 2,000 reads did not always reach them).
  std::uint64_t dropped = 0, last_frame = 0;
  const auto reading = std::chrono::steady_clock::now();
  while (dropped == 0 && std::chrono::steady_clock::now() < reading + 20s) {
    const wire::Percept p = nextPercept(slow);
    dropped = p.frames_dropped();
    last_frame = p.frame();
  }
  CHECK(dropped > 0);
  CHECK(last_frame > 0);
  CHECK(server.running());
}

TEST_CASE("the server exits cleanly after --duration and on SIGTERM", "[integration]") {
  ServerProcess timed({"--speed", "max", "--duration", "5"});
  for (int i = 0; i < 100 && timed.running(); ++i) std::this_thread::sleep_for(50ms);
  CHECK_FALSE(timed.running());
  CHECK(timed.stop() == 0);
  ServerProcess forever({"--speed", "20"});
  CHECK(forever.running());
  CHECK(forever.stop() == 0);
}
