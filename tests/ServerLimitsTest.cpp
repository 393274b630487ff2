// The server's limits against clients that misbehave, with the real simserver
// process and real sockets: connections that never say Hello, frames never
// finished, a crowd of nearly whole frames, and a command flood.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

#include "ServerProcess.h"
#include "common/Client.h"
#include "common/Framing.h"
#include "common/TokenFile.h"

using namespace fetchworld;
using namespace std::chrono_literals;
using test::ServerProcess;

namespace {
// The first Error the client gets within `timeout`; code ERROR_UNSPECIFIED if none.
wire::Error awaitError(Client& c, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  try {
    while (std::chrono::steady_clock::now() < deadline) {
      auto e = c.receive(100ms);
      if (e && e->has_error()) return e->error();
    }
  } catch (const ClientError&) {
  }
  return {};
}

int perceptsWithin(Client& c, std::chrono::milliseconds span) {
  int n = 0;
  const auto deadline = std::chrono::steady_clock::now() + span;
  while (std::chrono::steady_clock::now() < deadline) {
    auto e = c.receive(50ms);
    n += e && e->has_percept();
  }
  return n;
}
}  // namespace

TEST_CASE("connections that never say Hello are closed, and their slots serve others",
          "[integration]") {
  // 63 such connections once locked every new client out for as long as they stayed.
  ServerProcess server({"--max-clients", "3", "--hello-timeout", "1"});
  std::vector<std::unique_ptr<Client>> idle;
  for (int i = 0; i < 3; ++i) {
    idle.push_back(std::make_unique<Client>());
    idle.back()->connect("127.0.0.1", server.port());
  }
  idle[2]->sendRaw(std::string("\0\0", 2));  // half a length prefix
  // A whole frame that is not a Hello greets no more than nothing does.
  wire::Envelope wait;
  wait.set_protocol_major(1);
  wait.mutable_command()->mutable_wait();
  idle[1]->sendEnvelope(wait);
  std::this_thread::sleep_for(200ms);
  Client late;
  late.connect("127.0.0.1", server.port());
  const wire::Error full = awaitError(late, 2000ms);
  CHECK(full.code() == wire::ERROR_NO_SLOT);
  CHECK_THAT(full.message(), Catch::Contains("server is full (3 clients)"));
  for (auto& c : idle) {
    wire::Error e = awaitError(*c, 4000ms);
    // (The Wait is answered first: not welcomed, and the connection stays.)
    if (e.code() == wire::ERROR_NOT_WELCOMED) e = awaitError(*c, 4000ms);
    CHECK(e.code() == wire::ERROR_TIMEOUT);
    CHECK_THAT(e.message(), Catch::Contains("no Hello within"));
  }
  // The slots free as the server closes those connections, just after their errors.
  std::string avatar, refusal;
  for (int attempt = 0; attempt < 20 && avatar.empty(); ++attempt) {
    Client agent;
    agent.connect("127.0.0.1", server.port());
    try {
      avatar = agent.hello(wire::ROLE_AGENT, "agent").avatar();
    } catch (const std::exception& e) {
      refusal = e.what();
      std::this_thread::sleep_for(100ms);
    }
  }
  INFO("last refusal: " << refusal);
  CHECK_FALSE(avatar.empty());
}

TEST_CASE("unfinished frames of all clients together stay within the server's budget",
          "[integration]") {
  // 40 nearly whole 16 MiB frames once took the server to 684 MB.
  ServerProcess server({"--frame-budget", "2000000"});
  Client agent;
  agent.connect("127.0.0.1", server.port());
  agent.hello(wire::ROLE_AGENT, "agent");
  // 36 clients, each 60,000 bytes into a Hello one byte longer (within the
  // 64 KiB a Hello may have): 2.16 MB against a budget of 2 MB.
  std::vector<std::unique_ptr<Client>> crowd;
  const std::uint32_t length = 60001;
  std::string prefix(4, '\0');
  for (int i = 0; i < 4; ++i) prefix[i] = static_cast<char>((length >> (24 - 8 * i)) & 0xff);
  const std::string body(length - 1 - 4, 'x');
  for (int i = 0; i < 36; ++i) {
    crowd.push_back(std::make_unique<Client>());
    crowd.back()->connect("127.0.0.1", server.port());
    crowd.back()->sendRaw(prefix + body);
  }
  int over = 0;
  for (auto& c : crowd) over += awaitError(*c, 300ms).code() == wire::ERROR_OVER_BUDGET;
  CHECK(over >= 1);
  CHECK(over <= 4);
  CHECK(perceptsWithin(agent, 1000ms) >= 5);  // the agent is still served
  CHECK(server.running());
}

TEST_CASE("a large frame before the Hello, or from an observer, is refused at its prefix",
          "[integration]") {
  // A megabyte held before the Hello cost every client's latency; a Hello
  // and an observer's Wait are small.
  ServerProcess server;
  Client stranger;
  stranger.connect("127.0.0.1", server.port());
  stranger.sendRaw(std::string("\0\x10\0\0", 4));  // 1 MiB to come
  wire::Error err = awaitError(stranger, 2000ms);
  CHECK(err.code() == wire::ERROR_FRAME_TOO_LARGE);
  CHECK_THAT(err.message(), Catch::Contains("65536"));

  Client observer;
  observer.connect("127.0.0.1", server.port());
  observer.hello(wire::ROLE_OBSERVER, "viewer");
  observer.sendRaw(std::string("\0\x01\0\x01", 4));  // 65,537 bytes to come
  err = awaitError(observer, 2000ms);
  CHECK(err.code() == wire::ERROR_FRAME_TOO_LARGE);

  // An agent's frames may be larger: a 100 kB say is read whole and answered.
  Client agent;
  agent.connect("127.0.0.1", server.port());
  agent.hello(wire::ROLE_AGENT, "agent");
  wire::Command say;
  say.mutable_say()->set_text(std::string(100000, 'a'));
  CHECK(agent.awaitReply(agent.send(say)).code() == wire::REJECT_BAD_ARGUMENT);
  CHECK(server.running());
}

TEST_CASE("a command flood is read more slowly and stalls nobody", "[integration]") {
  // Three flooding clients once took the server to 1.4 GB and the agent
  // down to 1.6 percepts a second.
  ServerProcess server;  // real time: 10 percepts a second
  Client agent;
  agent.connect("127.0.0.1", server.port());
  agent.hello(wire::ROLE_AGENT, "agent");
  wire::Envelope wait;
  wait.set_protocol_major(1);
  wait.mutable_command()->mutable_wait();
  std::string burst;
  for (int i = 0; i < 20000; ++i) burst += encodeFrame(wait);
  std::vector<std::unique_ptr<Client>> floods;
  std::vector<std::thread> senders;
  for (int i = 0; i < 3; ++i) {
    floods.push_back(std::make_unique<Client>());
    floods.back()->connect("127.0.0.1", server.port());
    floods.back()->hello(wire::ROLE_OBSERVER, "flood");
    // Sent from threads: the server reads them slowly, so a send may block.
    senders.emplace_back([&, c = floods.back().get()] {
      try {
        c->sendRaw(burst);
      } catch (const ClientError&) {
      }
    });
  }
  const int got = perceptsWithin(agent, 2000ms);
  INFO(got << " percepts in 2 s");
  CHECK(got >= 17);
  for (auto& t : senders) t.join();
  CHECK(server.running());
}

TEST_CASE("with a token file, only a client with the secret is the teacher", "[integration]") {
  // Any local process could once take the teacher role and grant rewards,
  // 1e300 among them; the agent's own process could reward itself.
  const std::string token_file = "/tmp/fetchworld-token-" + std::to_string(getpid());
  std::ofstream(token_file) << "s3cret-token\n";
  ServerProcess server({"--teacher-token-file", token_file, "--stats", "--duration", "1000"});
  auto tryTeacher = [&](const std::string& token) {
    Client c;
    c.connect("127.0.0.1", server.port());
    wire::HelloOptions o;
    o.set_token(token);
    try {
      c.hello(wire::ROLE_TEACHER, "who", o);
      return std::string("welcomed");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
  };
  CHECK_THAT(tryTeacher(""),
             Catch::Contains("the teacher role needs the server's token, and none"));
  CHECK_THAT(tryTeacher(""), Catch::Contains("--token-file"));
  CHECK_THAT(tryTeacher("s3cret-tokeN"), Catch::Contains("the token given is not the server's"));
  Client agent;
  agent.connect("127.0.0.1", server.port());
  agent.hello(wire::ROLE_AGENT, "agent");
  wire::Command reward;
  reward.mutable_reward()->set_agent("dog");
  reward.mutable_reward()->set_value(1);
  const auto self_reward = agent.awaitReply(agent.send(reward));
  CHECK(self_reward.code() == wire::REJECT_NOT_ALLOWED);

  Client teacher;
  teacher.connect("127.0.0.1", server.port());
  wire::HelloOptions o;
  o.set_token("s3cret-token");
  const wire::Welcome w = teacher.hello(wire::ROLE_TEACHER, "teacher", o);
  std::string dog;
  for (const auto& a : w.world().avatars()) {
    if (a.role() == wire::ROLE_AGENT) dog = a.name();
  }
  reward.mutable_reward()->set_agent(dog);
  reward.mutable_reward()->set_value(1e300);
  const auto huge = teacher.awaitReply(teacher.send(reward));
  CHECK(huge.code() == wire::REJECT_BAD_ARGUMENT);
  reward.mutable_reward()->set_value(-1);  // a punishment is a reward too
  CHECK(teacher.awaitReply(teacher.send(reward)).accepted());
  CHECK(server.stop() == 0);
  const std::string stats = server.readStdout();
  CHECK_THAT(stats, Catch::Contains("\"auth_refusals\":3"));
  std::remove(token_file.c_str());
}

TEST_CASE("secrets compare equal only when equal, whatever the lengths") {
  CHECK(constantTimeEqual("abc", "abc"));
  CHECK_FALSE(constantTimeEqual("abc", "abd"));
  CHECK_FALSE(constantTimeEqual("abc", "ab"));
  CHECK_FALSE(constantTimeEqual("", "a"));
  CHECK(constantTimeEqual("", ""));
}

TEST_CASE("a welcomed client whose frame never finishes is closed after the frame timeout",
          "[integration]") {
  ServerProcess server;
  Client slow, agent;
  slow.connect("127.0.0.1", server.port());
  slow.hello(wire::ROLE_OBSERVER, "slow");
  agent.connect("127.0.0.1", server.port());
  agent.hello(wire::ROLE_AGENT, "agent");
  slow.sendRaw(std::string("\0\0\0\x10\x08", 5));  // 5 of a 20-byte frame, then nothing
  const wire::Error e = awaitError(slow, 14000ms);
  CHECK(e.code() == wire::ERROR_TIMEOUT);
  CHECK_THAT(e.message(), Catch::Contains("still not whole"));
  CHECK(perceptsWithin(agent, 500ms) >= 3);  // the others are served all along
}

TEST_CASE("wrong tokens are tried ten a second at most, and the real teacher still gets in",
          "[integration]") {
  // Refusals were answered at full speed: thousands of guesses a second.
  const std::string token_file = "/tmp/fetchworld-token-pace-" + std::to_string(getpid());
  std::ofstream(token_file) << "the-real-secret\n";
  ServerProcess server({"--teacher-token-file", token_file, "--stats", "--duration", "1000"});
  std::atomic<bool> stop{false};
  std::atomic<int> refused{0};
  std::vector<std::thread> guessers;
  const auto start = std::chrono::steady_clock::now();
  for (int g = 0; g < 8; ++g) {
    guessers.emplace_back([&, g] {
      for (int i = 0; !stop; ++i) {
        try {
          Client c;
          c.connect("127.0.0.1", server.port());
          wire::HelloOptions o;
          o.set_token("guess-" + std::to_string(g) + "-" + std::to_string(i));
          c.hello(wire::ROLE_TEACHER, "guesser", o, 20000ms);
        } catch (const ServerError& e) {
          if (e.error().code() == wire::ERROR_UNAUTHORIZED) ++refused;
        } catch (const ClientError&) {
        }
      }
    });
  }
  std::this_thread::sleep_for(1000ms);
  const auto asked = std::chrono::steady_clock::now();
  Client teacher;
  teacher.connect("127.0.0.1", server.port());
  wire::HelloOptions o;
  o.set_token("the-real-secret");
  CHECK_FALSE(teacher.hello(wire::ROLE_TEACHER, "teacher", o, 20000ms).avatar().empty());
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  std::this_thread::sleep_for(1000ms);
  stop = true;
  for (auto& t : guessers) t.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO("refusals " << refused << " in " << seconds << " s; the teacher waited " << waited << " s");
  CHECK(refused <= 10 + 10 * seconds + 1);  // a burst of 10, then 10 a second
  CHECK(refused >= 5);                      // the guessers were answered, only slowly
  CHECK(waited < 8 / 10.0 + 1.5);           // at most its place behind the 8 guessers' Hellos
  std::remove(token_file.c_str());
}
