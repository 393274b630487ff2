// The server's limits against clients that misbehave, with the real simserver
// process and real sockets: connections that never say Hello, frames never
// finished, a crowd of nearly whole frames, and a command flood.
#include <catch2/catch.hpp>

#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "ServerProcess.h"
#include "common/Client.h"
#include "common/Frame.h"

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
  std::this_thread::sleep_for(200ms);
  Client late;
  late.connect("127.0.0.1", server.port());
  const wire::Error full = awaitError(late, 2000ms);
  CHECK(full.code() == wire::ERROR_NO_SLOT);
  CHECK_THAT(full.message(), Catch::Contains("server is full (3 clients)"));
  for (auto& c : idle) {
    const wire::Error e = awaitError(*c, 4000ms);
    CHECK(e.code() == wire::ERROR_TIMEOUT);
    CHECK_THAT(e.message(), Catch::Contains("no Hello within"));
  }
  Client agent;
  agent.connect("127.0.0.1", server.port());
  CHECK_FALSE(agent.hello(wire::ROLE_AGENT, "agent").avatar().empty());
}

TEST_CASE("unfinished frames of all clients together stay within the server's budget",
          "[integration]") {
  // 40 nearly whole 16 MiB frames once took the server to 684 MB.
  ServerProcess server;
  Client agent;
  agent.connect("127.0.0.1", server.port());
  agent.hello(wire::ROLE_AGENT, "agent");
  // 36 clients, each 1,000,000 bytes into a frame one byte longer: 36 MB
  // against a budget of 32 MiB.
  std::vector<std::unique_ptr<Client>> crowd;
  const std::uint32_t length = 1000001;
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
