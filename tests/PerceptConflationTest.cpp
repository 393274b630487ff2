// A slow client loses views, never what happened: percepts dropped from its
// send queue are conflated into the next one it gets (simserver/net/
// PerceptConflation.h). Unit tests of the merge, then real processes: a
// client that stops reading, and one paused with SIGSTOP.
#include <catch2/catch.hpp>

#include <csignal>
#include <deque>
#include <thread>

#include <nlohmann/json.hpp>

#include "ChildProcess.h"
#include "ServerProcess.h"
#include "TestPaths.h"
#include "common/Client.h"
#include "common/Framing.h"
#include "simserver/net/PerceptConflation.h"

using namespace fetchworld;
using namespace std::chrono_literals;
using test::ServerProcess;

namespace {

wire::Envelope perceptEnvelope(std::uint64_t frame, const std::string& word, double reward) {
  wire::Envelope e;
  wire::Percept& p = *e.mutable_percept();
  p.set_frame(frame);
  p.set_time(0.1 * static_cast<double>(frame));
  p.mutable_self()->mutable_position()->set_x(static_cast<double>(frame));
  p.add_heard()->set_text(word);
  p.add_rewards()->set_value(reward);
  auto* s = p.add_statuses();
  s->set_request_id(frame);
  s->set_state(wire::ACTION_DONE);
  auto* ev = p.add_events();
  ev->set_kind(wire::WorldEvent::SAID);
  ev->set_text(word);
  p.add_touch()->mutable_position()->set_z(static_cast<double>(frame));
  p.add_minds()->set_summary(word);
  p.add_polygons()->add_corners()->set_x(static_cast<double>(frame));
  return e;
}

wire::Percept decoded(const std::string& frame) {
  FrameDecoder decoder;
  decoder.feed(frame);
  wire::Envelope e;
  REQUIRE(decoder.next(e) == FrameDecoder::Status::kFrame);
  REQUIRE(e.has_percept());
  return e.percept();
}

struct Queued {
  std::shared_ptr<const std::string> frame;
  bool is_percept;
};

std::shared_ptr<const std::string> frameOf(const wire::Envelope& e) {
  return std::make_shared<const std::string>(encodeFrame(e));
}

wire::Command say(const std::string& text) {
  wire::Command c;
  c.mutable_say()->set_text(text);
  return c;
}

wire::Command reward(const std::string& agent, double value) {
  wire::Command c;
  c.mutable_reward()->set_agent(agent);
  c.mutable_reward()->set_value(value);
  return c;
}

// The teacher's i-th word and reward ("w<i>", i), then what it was sent is read.
void sayAndReward(Client& teacher, int i) {
  teacher.send(say("w" + std::to_string(i)));
  teacher.send(reward("dog", i));
  while (teacher.receive(0ms)) {
  }
}

// The words and rewards of sayAndReward 1 to n.
std::pair<std::vector<std::string>, std::vector<double>> saidAndGiven(int n) {
  std::pair<std::vector<std::string>, std::vector<double>> out;
  for (int i = 1; i <= n; ++i) {
    out.first.push_back("w" + std::to_string(i));
    out.second.push_back(i);
  }
  return out;
}

}  // namespace

TEST_CASE("conflation keeps what happened in the older percept, before the newer's",
          "[conflation]") {
  wire::Envelope older = perceptEnvelope(7, "sit", 1);
  older.mutable_percept()->set_episode_reset(true);
  const wire::Envelope newer = perceptEnvelope(8, "fetch", -1);
  const wire::Percept p = decoded(sim::conflatePercepts(encodeFrame(older), encodeFrame(newer)));
  // The view and the body are the newer's.
  CHECK(p.frame() == 8);
  CHECK(p.time() == Approx(0.8));
  CHECK(p.self().position().x() == 8);
  REQUIRE(p.polygons_size() == 1);
  CHECK(p.polygons(0).corners(0).x() == 8);
  // What happened is both's, the older's first.
  REQUIRE(p.heard_size() == 2);
  CHECK(p.heard(0).text() == "sit");
  CHECK(p.heard(1).text() == "fetch");
  REQUIRE(p.rewards_size() == 2);
  CHECK(p.rewards(0).value() == 1);
  CHECK(p.rewards(1).value() == -1);
  REQUIRE(p.statuses_size() == 2);
  CHECK(p.statuses(0).request_id() == 7);
  REQUIRE(p.events_size() == 2);
  CHECK(p.events(0).text() == "sit");
  REQUIRE(p.touch_size() == 2);
  CHECK(p.touch(0).position().z() == 7);
  REQUIRE(p.minds_size() == 2);
  CHECK(p.minds(0).summary() == "sit");
  CHECK(p.episode_reset());
  CHECK(p.frames_conflated() == 1);
  // Conflated again, it stands for all three.
  const wire::Percept q =
      decoded(sim::conflatePercepts(sim::conflatePercepts(encodeFrame(older), encodeFrame(newer)),
                                    encodeFrame(perceptEnvelope(9, "come", 2))));
  CHECK(q.frames_conflated() == 2);
  REQUIRE(q.heard_size() == 3);
  CHECK(q.heard(2).text() == "come");
}

TEST_CASE("a dropped percept goes into the next one queued, or into the one arriving",
          "[conflation]") {
  wire::Envelope reply;
  reply.mutable_reply()->set_accepted(true);
  std::deque<Queued> queue = {{frameOf(perceptEnvelope(1, "a", 1)), true},
                              {frameOf(reply), false},
                              {frameOf(perceptEnvelope(2, "b", 2)), true}};
  auto incoming = frameOf(perceptEnvelope(3, "c", 3));
  const std::size_t before = queue[0].frame->size() + queue[2].frame->size();
  const std::ptrdiff_t freed = sim::dropPercept(queue, 0, incoming);
  REQUIRE(queue.size() == 2);
  CHECK_FALSE(queue[0].is_percept);
  const wire::Percept into = decoded(*queue[1].frame);
  CHECK(into.frame() == 2);
  REQUIRE(into.heard_size() == 2);
  CHECK(into.heard(0).text() == "a");
  CHECK(static_cast<std::ptrdiff_t>(before) - freed ==
        static_cast<std::ptrdiff_t>(queue[1].frame->size()));
  // With no percept waiting after it, the arriving one takes it.
  sim::dropPercept(queue, 1, incoming);
  REQUIRE(queue.size() == 1);
  const wire::Percept last = decoded(*incoming);
  CHECK(last.frame() == 3);
  REQUIRE(last.heard_size() == 3);
  CHECK(last.heard(0).text() == "a");
  CHECK(last.heard(1).text() == "b");
  CHECK(last.frames_conflated() == 2);
}

TEST_CASE("a client that stops reading gets every status, word and reward once, in order",
          "[integration][conflation]") {
  ServerProcess server({"--speed", "max"});
  Client slow, teacher;
  slow.connect("127.0.0.1", server.port());
  slow.hello(wire::ROLE_AGENT, "slow");
  teacher.connect("127.0.0.1", server.port());
  teacher.hello(wire::ROLE_TEACHER, "teacher");
  // The slow agent barks and is spoken to and rewarded, reading nothing
  // meanwhile, for long enough to fill its socket's buffers many times over.
  constexpr int kCount = 40;
  std::vector<std::uint64_t> barks;
  for (int i = 1; i <= kCount; ++i) {
    wire::Command bark;
    bark.mutable_bark();
    barks.push_back(slow.send(bark));
    sayAndReward(teacher, i);
    std::this_thread::sleep_for(50ms);
  }
  teacher.send(say("end"));
  // Then it reads: the views it missed are gone, nothing that happened is.
  std::vector<std::string> words;
  std::vector<double> rewards;
  std::vector<std::pair<std::uint64_t, wire::ActionState>> statuses;
  std::uint64_t last_frame = 0, conflated = 0;
  bool gaps_accounted = true, ended = false;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (!ended && std::chrono::steady_clock::now() < deadline) {
    auto e = slow.receive(200ms);
    if (!e || !e->has_percept()) continue;
    const wire::Percept& p = e->percept();
    // Each percept stands for the frames since the one before it.
    if (last_frame != 0 && p.frame() != last_frame + 1 + p.frames_conflated()) {
      gaps_accounted = false;
    }
    last_frame = p.frame();
    conflated += p.frames_conflated();
    for (const auto& r : p.rewards()) rewards.push_back(r.value());
    for (const auto& s : p.statuses()) statuses.emplace_back(s.request_id(), s.state());
    for (const auto& h : p.heard()) {
      if (h.text() == "end") ended = true;
      if (h.text()[0] == 'w') words.push_back(h.text());
    }
  }
  REQUIRE(ended);
  CHECK(conflated > 0);  // percepts were dropped, and carried
  CHECK(gaps_accounted);
  const auto [said, given] = saidAndGiven(kCount);
  std::vector<std::pair<std::uint64_t, wire::ActionState>> reported;
  for (std::uint64_t bark : barks) {
    reported.emplace_back(bark, wire::ACTION_STARTED);
    reported.emplace_back(bark, wire::ACTION_DONE);
  }
  // "woof" is the agent's own bark, heard too; only the teacher's words count.
  CHECK(words == said);
  CHECK(rewards == given);
  CHECK(statuses == reported);
}

TEST_CASE("an agent paused with SIGSTOP hears every word and gets every reward once",
          "[integration][conflation]") {
  ServerProcess server({"--speed", "max"});
  test::ChildProcess listener(
      {"/usr/bin/python3", FETCHWORLD_SOURCE_DIR "/tests/python/percept_log.py",
       std::to_string(server.port()), FETCHWORLD_PYTHON_DIR},
      true);
  FILE* out = fdopen(listener.stdoutFd(), "r");
  REQUIRE(out);
  char line[1 << 16];
  REQUIRE(std::fgets(line, sizeof line, out));
  REQUIRE(std::string(line) == "joined\n");
  Client teacher;
  teacher.connect("127.0.0.1", server.port());
  teacher.hello(wire::ROLE_TEACHER, "teacher");
  constexpr int kCount = 30;
  for (int i = 1; i <= kCount; ++i) {
    // Paused for the middle third: the world runs on.
    if (i == kCount / 3) ::kill(listener.pid(), SIGSTOP);
    if (i == 2 * kCount / 3) ::kill(listener.pid(), SIGCONT);
    sayAndReward(teacher, i);
    std::this_thread::sleep_for(100ms);
  }
  teacher.send(say("end"));
  std::vector<std::string> words;
  std::vector<double> rewards;
  std::uint64_t conflated = 0;
  bool ended = false;
  while (!ended && std::fgets(line, sizeof line, out)) {
    const auto j = nlohmann::json::parse(line);
    conflated += j["conflated"].get<std::uint64_t>();
    for (const auto& r : j["rewards"]) rewards.push_back(r.get<double>());
    for (const auto& h : j["heard"]) {
      const auto text = h.get<std::string>();
      if (text == "end") ended = true;
      if (text[0] == 'w') words.push_back(text);
    }
  }
  std::fclose(out);
  REQUIRE(ended);
  CHECK(conflated > 0);
  const auto [said, given] = saidAndGiven(kCount);
  CHECK(words == said);
  CHECK(rewards == given);
  for (int i = 0; i < 100 && listener.running(); ++i) std::this_thread::sleep_for(50ms);
  CHECK(listener.stop() == 0);  // it ended by itself, at "end"
}
