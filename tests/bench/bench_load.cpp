// bench-load: the real simserver under well-behaved and hostile clients at
// once (not a test). One agent answers every percept and times its command
// replies; well-behaved observers read everything; hostile clients flood
// commands without reading, stay idle, send half a length prefix, or hold
// nearly whole 1 MB frames, and reconnect whenever the server drops them; a
// newcomer connects every 2 s and times its Welcome. Prints the agent's
// percepts per second, its reply latencies, the server's peak memory and the
// newcomers' worst welcome time.
// Usage: bench-load [SECONDS=60] [GOOD=64] [HOSTILE=64]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ServerProcess.h"
#include "common/Client.h"
#include "common/Frame.h"

using namespace fetchworld;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

long rssKilobytes(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

std::string frameOfLength(std::uint32_t length, std::size_t present) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[i] = static_cast<char>((length >> (24 - 8 * i)) & 0xff);
  return s + std::string(present, 'x');
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60;
  const int good = argc > 2 ? std::atoi(argv[2]) : 64;
  const int hostile = argc > 3 ? std::atoi(argv[3]) : 64;
  const int cap = good + hostile + 16;
  test::ServerProcess server({"--max-clients", std::to_string(cap)});
  const std::uint16_t port = server.port();
  std::atomic<bool> stop{false};
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);

  // The agent: answers every percept, times the reply to each command.
  std::vector<double> reply_ms;
  std::uint64_t percepts = 0;
  double agent_seconds = 0;
  std::thread agent([&] {
    Client c;
    c.connect("127.0.0.1", port);
    c.hello(wire::ROLE_AGENT, "agent");
    const auto start = Clock::now();
    while (Clock::now() < end) {
      auto e = c.receive(200ms);
      if (!e || !e->has_percept()) continue;
      ++percepts;
      wire::Command turn;
      turn.mutable_turn()->set_angle(0.1);
      const auto sent = Clock::now();
      const auto reply = c.awaitReply(c.send(turn), 5000ms);
      (void)reply;
      reply_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
    }
    agent_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  });

  std::vector<std::thread> threads;
  // Well-behaved observers (the agent is one of the good clients).
  for (int i = 0; i + 1 < good; ++i) {
    threads.emplace_back([&] {
      try {
        Client c;
        c.connect("127.0.0.1", port);
        c.hello(wire::ROLE_OBSERVER, "observer");
        while (Clock::now() < end) c.receive(200ms);
      } catch (const std::exception&) {
      }
    });
  }
  // Hostile clients, four kinds, each reconnecting when dropped.
  std::atomic<int> reconnects{0};
  for (int i = 0; i < hostile; ++i) {
    threads.emplace_back([&, kind = i % 4] {
      wire::Envelope wait;
      wait.set_protocol_major(1);
      wait.mutable_command()->mutable_wait();
      std::string burst;
      for (int k = 0; k < 2000; ++k) burst += encodeFrame(wait);
      while (Clock::now() < end) {
        try {
          Client c;
          c.connect("127.0.0.1", port);
          if (kind == 0) {  // a flood, never reading a reply
            c.hello(wire::ROLE_OBSERVER, "flood");
            while (Clock::now() < end) c.sendRaw(burst);
          } else if (kind == 2) {
            c.sendRaw(std::string("\0\0", 2));  // half a length prefix
          } else if (kind == 3) {
            c.sendRaw(frameOfLength(1000000, 999000));  // a nearly whole frame
          }
          // Idle (kind 1), or waiting to be dropped.
          while (Clock::now() < end) c.receive(500ms);
        } catch (const std::exception&) {
          ++reconnects;
          std::this_thread::sleep_for(100ms);
        }
      }
    });
  }
  // Newcomers, and the server's memory.
  std::vector<double> welcome_ms;
  long peak_rss = 0;
  int refused = 0;
  while (Clock::now() < end) {
    const auto t0 = Clock::now();
    try {
      Client c;
      c.connect("127.0.0.1", port);
      c.hello(wire::ROLE_OBSERVER, "newcomer");
      welcome_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    } catch (const std::exception&) {
      ++refused;
    }
    for (int k = 0; k < 20 && Clock::now() < end; ++k) {
      peak_rss = std::max(peak_rss, rssKilobytes(server.pid()));
      std::this_thread::sleep_for(100ms);
    }
  }
  stop = true;
  agent.join();
  for (auto& t : threads) t.join();
  std::printf(
      "bench-load: %d good clients (1 agent), %d hostile (floods, idle, half prefixes, "
      "1 MB partial frames), %.0f s at real time\n",
      good, hostile, seconds);
  std::printf("agent percepts/s %.2f; command replies p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
              static_cast<double>(percepts) / std::max(agent_seconds, 1e-9),
              percentile(reply_ms, 0.5), percentile(reply_ms, 0.99), percentile(reply_ms, 1.0));
  std::printf(
      "server peak RSS %.1f MB; newcomers welcomed %zu, refused %d, worst %.1f ms; "
      "hostile reconnects %d\n",
      static_cast<double>(peak_rss) / 1024.0, welcome_ms.size(), refused,
      percentile(welcome_ms, 1.0), reconnects.load());
  return 0;
}
