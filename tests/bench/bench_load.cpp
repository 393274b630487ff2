// bench-load: the real simserver under well-behaved and hostile clients at
// once (not a test). One agent answers every percept and times its command
// replies; well-behaved observers read everything; hostile clients flood
// commands without reading, stay idle, send half a length prefix, or hold
// nearly whole frames (of 64 KiB, or of 1 MB, refused at its prefix), and reconnect whenever the
// server drops them; a newcomer connects every 2 s and times its Welcome. Prints the agent's
// percepts per second, its reply latencies, the server's peak memory and the
// newcomers' worst welcome time. Beside them, a byte echoed over loopback
// TCP between this process and one of its own, ten times a second, gives the
// machine's floor under the same load: the reply time of a server that does
// nothing at all.
// Usage: bench-load [SECONDS=60] [GOOD=64] [HOSTILE=64]; BENCH_TRACE=1 prints
// each reply slower than 2 ms with its time; BENCH_CROWD_NICE=N gives the
// crowd's session the autogroup nice N (a diagnostic of CPU contention).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ServerProcess.h"
#include "common/Client.h"
#include "common/Framing.h"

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

// Well-behaved observers and hostile clients until `end`; returns how often
// the hostile ones were dropped and came back.
int runCrowd(std::uint16_t port, int observers, int hostile, Clock::time_point end) {
  std::vector<std::thread> threads;
  // Well-behaved observers (the agent is one of the good clients).
  for (int i = 0; i < observers; ++i) {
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
            // A nearly whole Hello, every other one of a megabyte (refused
            // at its prefix), the others as large as a Hello may be.
            c.sendRaw(reconnects % 2 ? frameOfLength(1000000, 999000)
                                     : frameOfLength(65536, 65000));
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
  for (auto& t : threads) t.join();
  return reconnects.load();
}

// A process of its own session that echoes every byte on a loopback
// connection; returns the connected socket, or -1.
int startEcho(pid_t& echo_pid) {
  const int listener = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (listener < 0 || bind(listener, reinterpret_cast<sockaddr*>(&address), length) != 0 ||
      listen(listener, 1) != 0 ||
      getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    if (listener >= 0) close(listener);
    return -1;
  }
  echo_pid = fork();
  if (echo_pid < 0) {
    close(listener);
    return -1;
  }
  if (echo_pid == 0) {
    setsid();
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    if (connect(s, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) _exit(1);
    const int one = 1;
    setsockopt(s, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    char byte;
    while (read(s, &byte, 1) == 1 && write(s, &byte, 1) == 1) {
    }
    _exit(0);
  }
  const int s = accept(listener, nullptr, nullptr);
  close(listener);
  const int one = 1;
  if (s >= 0) setsockopt(s, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60;
  const int good = argc > 2 ? std::atoi(argv[2]) : 64;
  const int hostile = argc > 3 ? std::atoi(argv[3]) : 64;
  const int cap = good + hostile + 16;
  // The server, the agent and the crowd are three processes, each a session
  // of its own as on separate machines: the kernel's autogroup scheduling
  // then weighs them as three groups, where in one process the crowd's 130
  // threads would each weigh as much as the agent's one.
  test::ServerProcess server({"--max-clients", std::to_string(cap)}, /*own_session=*/true);
  const std::uint16_t port = server.port();
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(seconds));
  int crowd_pipe[2];
  if (pipe(crowd_pipe) != 0) return 1;
  const pid_t crowd = fork();
  if (crowd < 0) return 1;
  if (crowd == 0) {
    setsid();
    // A diagnostic: BENCH_CROWD_NICE=N weighs the crowd's session less (its
    // autogroup's nice), as if its clients ran on other machines.
    if (const char* nice = getenv("BENCH_CROWD_NICE"))
      std::ofstream("/proc/self/autogroup") << nice;
    close(crowd_pipe[0]);
    const int reconnects = runCrowd(port, good - 1, hostile, end);
    const ssize_t ignored = write(crowd_pipe[1], &reconnects, sizeof reconnects);
    (void)ignored;
    _exit(0);  // not the parent's destructors: they would stop the server
  }
  close(crowd_pipe[1]);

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
      if (getenv("BENCH_TRACE") && reply_ms.back() > 2)
        std::fprintf(stderr, "slow %.1f ms at %.2f s\n", reply_ms.back(),
                     std::chrono::duration<double>(sent - start).count());
    }
    agent_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  });

  // The floor: a loopback echo, at the agent's pace, half a frame after it.
  std::vector<double> echo_ms;
  pid_t echo_pid = -1;
  const int echo = startEcho(echo_pid);
  std::thread echoer([&] {
    if (echo < 0) return;
    std::this_thread::sleep_for(50ms);
    while (Clock::now() < end) {
      const auto sent = Clock::now();
      char byte = 'x';
      if (write(echo, &byte, 1) != 1 || read(echo, &byte, 1) != 1) return;
      echo_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
      std::this_thread::sleep_for(100ms);
    }
  });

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
  agent.join();
  echoer.join();
  if (echo >= 0) close(echo);  // the echo process reads end of file and exits
  if (echo_pid > 0) waitpid(echo_pid, nullptr, 0);
  // A flood may still be blocked in a send the server reads slowly; it ends
  // when the server does.
  server.stop();
  int reconnects = 0;
  if (read(crowd_pipe[0], &reconnects, sizeof reconnects) != sizeof reconnects) reconnects = -1;
  waitpid(crowd, nullptr, 0);
  std::printf(
      "bench-load: %d good clients (1 agent), %d hostile (floods, idle, half prefixes, "
      "partial frames), %.0f s at real time\n",
      good, hostile, seconds);
  std::printf("agent percepts/s %.2f; command replies p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
              static_cast<double>(percepts) / std::max(agent_seconds, 1e-9),
              percentile(reply_ms, 0.5), percentile(reply_ms, 0.99), percentile(reply_ms, 1.0));
  std::printf(
      "loopback echo in the same run (the machine's floor, no server): p50 %.2f ms, p99 %.2f ms, "
      "max %.2f ms\n",
      percentile(echo_ms, 0.5), percentile(echo_ms, 0.99), percentile(echo_ms, 1.0));
  std::printf(
      "server peak RSS %.1f MB; newcomers welcomed %zu, refused %d, worst %.1f ms; "
      "hostile reconnects %d\n",
      static_cast<double>(peak_rss) / 1024.0, welcome_ms.size(), refused,
      percentile(welcome_ms, 1.0), reconnects);
  return 0;
}
