// simserver --record and --replay, with the real server processes: what a
// replay serves is what was recorded, byte for byte, and what was recorded is
// what the run's observers got.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <thread>

#include "ChildProcess.h"
#include "ServerProcess.h"
#include "TestPaths.h"
#include "common/Asio.h"
#include "common/Client.h"
#include "common/Framing.h"
#include "common/Version.h"
#include "simserver/replay/Recording.h"

using namespace fetchworld;
using namespace std::chrono_literals;
using test::ServerProcess;
namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

// An observer that keeps every frame exactly as the server wrote it.
class RawObserver {
 public:
  explicit RawObserver(std::uint16_t port) : socket_(io_) {
    socket_.connect({asio::ip::make_address("127.0.0.1"), port});
    wire::Envelope hello;
    hello.set_protocol_major(kProtocolMajor);
    hello.mutable_hello()->set_protocol_major(kProtocolMajor);
    hello.mutable_hello()->set_role(wire::ROLE_OBSERVER);
    hello.mutable_hello()->set_name("raw");
    send(hello);
  }
  void send(const wire::Envelope& envelope) {
    asio::write(socket_, asio::buffer(encodeFrame(envelope)));
  }
  // The next frame's bytes (prefix included), or "" when the server closed or `timeout` passed.
  std::string nextFrame(std::chrono::milliseconds timeout = 3000ms) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    socket_.non_blocking(true);
    while (true) {
      if (buffer_.size() >= 4) {
        const std::uint32_t n = (std::uint32_t(std::uint8_t(buffer_[0])) << 24) |
                                (std::uint32_t(std::uint8_t(buffer_[1])) << 16) |
                                (std::uint32_t(std::uint8_t(buffer_[2])) << 8) |
                                std::uint32_t(std::uint8_t(buffer_[3]));
        if (buffer_.size() >= 4 + n) {
          std::string frame = buffer_.substr(0, 4 + n);
          buffer_.erase(0, 4 + n);
          return frame;
        }
      }
      if (std::chrono::steady_clock::now() > deadline) return "";
      char bytes[65536];
      boost::system::error_code ec;
      const std::size_t got = socket_.read_some(asio::buffer(bytes), ec);
      if (ec == asio::error::would_block) {
        std::this_thread::sleep_for(1ms);
        continue;
      }
      if (ec) return "";
      buffer_.append(bytes, got);
    }
  }
  // The next frame that is a percept.
  std::string nextPerceptFrame(wire::Percept* percept = nullptr,
                               std::chrono::milliseconds timeout = 3000ms) {
    while (true) {
      const std::string frame = nextFrame(timeout);
      if (frame.empty()) return frame;
      wire::Envelope e;
      REQUIRE(e.ParseFromArray(frame.data() + 4, static_cast<int>(frame.size() - 4)));
      if (!e.has_percept()) {
        last_other_ = e;
        continue;
      }
      if (percept) *percept = e.percept();
      return frame;
    }
  }
  const wire::Envelope& lastOther() const { return last_other_; }

 private:
  asio::io_context io_;
  tcp::socket socket_;
  std::string buffer_;
  wire::Envelope last_other_;
};

std::string tempPath(const std::string& name) {
  return "/tmp/fetchworld-" + name + "-" + std::to_string(getpid());
}

}  // namespace

TEST_CASE("a recorded lockstep run replays frame for frame, byte for byte",
          "[record][integration]") {
  const std::string file = tempPath("recording.fwr");
  std::vector<std::string> live;  // what an observer of the run got, from its first frame
  {
    ServerProcess server(
        {"--record", file, "--lockstep", "--speed", "5", "--duration", "4", "--wait-clients", "1"});
    RawObserver observer(server.port());
    REQUIRE(!observer.nextPerceptFrame().empty());  // the frame it joined at: not the recording's
    Client agent;
    agent.connect("127.0.0.1", server.port());
    agent.hello(wire::ROLE_AGENT, "agent");
    // The agent answers every frame and, once, says what it thinks.
    std::thread answering([&agent] {
      bool published = false;
      try {
        while (true) {
          auto e = agent.receive(200ms);
          if (!e || !e->has_percept()) continue;
          if (!published && e->percept().frame() >= 5) {
            wire::Envelope mind;
            mind.set_protocol_major(kProtocolMajor);
            mind.mutable_mind()->set_summary("recorded thought");
            agent.sendEnvelope(mind);
            published = true;
          }
          wire::Command wait;
          wait.mutable_wait();
          agent.send(wait);
        }
      } catch (const ClientError&) {
        // The server ended the run.
      }
    });
    while (true) {
      const std::string frame = observer.nextPerceptFrame();
      if (frame.empty()) break;
      live.push_back(frame);
    }
    answering.join();
    CHECK(server.waitForExit(10));
  }
  const sim::Recording recording = sim::Recording::load(file);
  CHECK(recording.header().format_version() == 1);
  CHECK(recording.header().welcome().world().name() == "fetch-room");
  CHECK(recording.header().seed() == 1);
  CHECK_THAT(recording.header().world_json(), Catch::Contains("\"ball\""));
  REQUIRE(recording.frames().size() >= 39);  // 4 simulated s at 10 frames a second
  CHECK(recording.percepts().front().frame() == 1);
  bool mind_recorded = false;
  for (const auto& p : recording.percepts()) {
    for (const auto& m : p.minds())
      mind_recorded = mind_recorded || m.summary() == "recorded thought";
  }
  CHECK(mind_recorded);
  // What was recorded is what the live observer got: each percept it got
  // whole is the recorded one, byte for byte; one that stands for frames it
  // fell behind on (a loaded machine) covers them; the very last may not
  // reach it before the server exits.
  std::map<std::uint64_t, std::size_t> recorded_at;  // frame number -> index
  for (std::size_t i = 0; i < recording.percepts().size(); ++i) {
    recorded_at[recording.percepts()[i].frame()] = i;
  }
  std::size_t covered = 0, whole = 0;
  for (const std::string& frame : live) {
    wire::Envelope e;
    REQUIRE(e.ParseFromArray(frame.data() + 4, static_cast<int>(frame.size() - 4)));
    covered += 1 + e.percept().frames_conflated();
    if (e.percept().frames_conflated() > 0) continue;
    INFO("frame " << e.percept().frame());
    const auto at = recorded_at.find(e.percept().frame());
    REQUIRE(at != recorded_at.end());
    CHECK(*recording.frames()[at->second] == frame);
    ++whole;
  }
  CHECK(covered + 1 >= recording.frames().size());
  CHECK(whole > 0);

  // Replayed, every frame comes again in order, byte for byte; as live, a
  // watcher that falls behind (a loaded machine: the sanitizers' build) gets
  // one percept for the frames it missed, which covers them.
  ServerProcess replay({"--replay", file, "--speed", "20", "--wait-clients", "1"});
  RawObserver watcher(replay.port());
  std::size_t replay_covered = 0, replay_whole = 0, next = 0;
  while (replay_covered < recording.frames().size()) {
    const std::string frame = watcher.nextPerceptFrame();
    if (frame.empty()) break;
    wire::Envelope e;
    REQUIRE(e.ParseFromArray(frame.data() + 4, static_cast<int>(frame.size() - 4)));
    const std::uint64_t merged = e.percept().frames_conflated();
    replay_covered += 1 + merged;
    next += merged;
    INFO("frame " << next);
    REQUIRE(next < recording.frames().size());
    if (merged == 0) {
      CHECK(frame == *recording.frames()[next]);
      ++replay_whole;
    }
    ++next;
  }
  CHECK(replay_covered == recording.frames().size());
  CHECK(replay_whole * 2 >= recording.frames().size());
  CHECK(replay.stop() == 0);
  std::remove(file.c_str());
}

TEST_CASE("a replay pauses, seeks and changes pace, and has no avatar to control",
          "[record][integration]") {
  const std::string file = tempPath("recording-controls.fwr");
  {
    ServerProcess server({"--record", file, "--speed", "20", "--duration", "6"});
    CHECK(server.waitForExit(10));
  }
  ServerProcess replay({"--replay", file, "--speed", "2"});
  RawObserver watcher(replay.port());
  wire::Percept p;
  REQUIRE(!watcher.nextPerceptFrame(&p).empty());
  auto control = [&](std::optional<bool> pause, std::optional<double> seek,
                     std::optional<double> speed) {
    wire::Envelope e;
    e.set_protocol_major(kProtocolMajor);
    e.set_request_id(7);
    if (pause) e.mutable_replay_control()->set_pause(*pause);
    if (seek) e.mutable_replay_control()->set_seek(*seek);
    if (speed) e.mutable_replay_control()->set_speed(*speed);
    watcher.send(e);
  };
  control(true, std::nullopt, std::nullopt);
  // Paused: after what was already on its way, no frame for half a second.
  while (!watcher.nextPerceptFrame(&p, 300ms).empty()) {
  }
  CHECK(watcher.nextPerceptFrame(&p, 500ms).empty());
  CHECK(watcher.lastOther().reply().accepted());
  control(std::nullopt, 4.0, std::nullopt);  // seek while paused: that frame, at once
  REQUIRE(!watcher.nextPerceptFrame(&p).empty());
  CHECK(p.time() == Approx(4.0).margin(0.11));
  control(false, std::nullopt, 0.0);  // a pace of 0 is refused
  CHECK(watcher.nextFrame(1000ms) != "");
  bool refused = false;
  for (int i = 0; i < 20 && !refused; ++i) {
    watcher.nextPerceptFrame(&p, 100ms);
    refused = watcher.lastOther().has_reply() && !watcher.lastOther().reply().accepted() &&
              watcher.lastOther().reply().code() == wire::REJECT_BAD_ARGUMENT;
  }
  CHECK(refused);
  control(false, std::nullopt, 10.0);  // play on, faster
  wire::Percept later;
  REQUIRE(!watcher.nextPerceptFrame(&later).empty());
  REQUIRE(!watcher.nextPerceptFrame(&later).empty());
  CHECK(later.time() > p.time());

  Client agent;
  agent.connect("127.0.0.1", replay.port());
  CHECK_THROWS_WITH(agent.hello(wire::ROLE_AGENT, "agent"),
                    Catch::Contains("a replay has no avatar to control"));
  // The Hello is checked as the live server checks it (simserver/Handshake), in the same words.
  Client future;
  future.connect("127.0.0.1", replay.port());
  wire::Envelope newer;
  newer.set_protocol_major(2);
  newer.mutable_hello()->set_protocol_major(2);
  newer.mutable_hello()->set_role(wire::ROLE_OBSERVER);
  future.sendEnvelope(newer);
  const auto refused_hello = future.receive(2000ms);
  REQUIRE(refused_hello);
  REQUIRE(refused_hello->has_error());
  CHECK(refused_hello->error().code() == wire::ERROR_VERSION_MISMATCH);
  CHECK_THAT(refused_hello->error().message(),
             Catch::Contains("server speaks protocol 1." + std::to_string(kProtocolMinor) +
                             ", client sent 2.0"));
  CHECK(replay.stop() == 0);

  // A live server refuses ReplayControl, without closing the connection.
  ServerProcess live;
  RawObserver observer(live.port());
  REQUIRE(!observer.nextPerceptFrame().empty());
  wire::Envelope e;
  e.set_protocol_major(kProtocolMajor);
  e.mutable_replay_control()->set_pause(true);
  observer.send(e);
  bool unexpected = false;
  for (int i = 0; i < 20 && !unexpected; ++i) {
    observer.nextPerceptFrame(nullptr, 100ms);
    unexpected = observer.lastOther().has_error() &&
                 observer.lastOther().error().code() == wire::ERROR_UNEXPECTED_MESSAGE &&
                 !observer.lastOther().error().fatal();
  }
  CHECK(unexpected);
  CHECK(!observer.nextPerceptFrame().empty());
  CHECK(live.stop() == 0);
  std::remove(file.c_str());
}

TEST_CASE("a file that is not a whole recording is refused, naming the file and where",
          "[record][integration]") {
  const std::string file = tempPath("bad-recording.fwr");
  {
    ServerProcess server({"--record", file, "--speed", "20", "--duration", "1"});
    CHECK(server.waitForExit(10));
  }
  std::ifstream in(file, std::ios::binary);
  const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto refusal = [&](const std::string& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    try {
      sim::Recording::load(file);
      return std::string("loaded");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
  };
  CHECK_THAT(refusal("{\"not\": \"a recording\"}"), Catch::Contains("not a fetchworld recording"));
  CHECK_THAT(refusal(whole.substr(0, whole.size() - 7)), Catch::Contains("cut off"));
  CHECK_THAT(refusal(whole.substr(0, whole.size() - 7)), Catch::Contains(file));
  CHECK_THAT(refusal(std::string(sim::kRecordingMagic)), Catch::Contains("RecordingHeader"));
  // The server exits 2 (a bad input file) with the same message.
  test::ChildProcess replay({FETCHWORLD_SIMSERVER_EXE, "--replay", file});
  for (int i = 0; i < 500 && replay.running(); ++i) std::this_thread::sleep_for(10ms);
  CHECK(replay.stop() == 2);
  std::remove(file.c_str());
}
