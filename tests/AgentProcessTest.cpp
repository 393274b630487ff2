// agentd as a process: how it ends on bad input files and when the world goes
// away (the exit codes docs/executables.md promises: 1 failure, 2 bad usage or input).
#include <catch2/catch.hpp>

#include <chrono>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "ChildProcess.h"
#include "FrameProxy.h"
#include "ServerProcess.h"
#include "TestPaths.h"

using namespace fetchworld;

namespace {
// The exit status of `child` once it has ended by itself, or -1000 after `seconds`.
int exitWithin(test::ChildProcess& child, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (!child.running()) return child.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1000;
}
}  // namespace

TEST_CASE("teacher-bot exits 2 for a --start-stage the curriculum does not have", "[integration]") {
  test::ServerProcess server;
  for (const char* stage : {"0", "3", "-1"}) {
    INFO(stage);
    test::ChildProcess teacher(
        {FETCHWORLD_TEACHER_EXE, "--port", std::to_string(server.port()), "--start-stage", stage});
    CHECK(exitWithin(teacher, 20) == 2);
    std::ifstream log(teacher.logPath());
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    CHECK(text.find("--start-stage must be from 1 to 2") != std::string::npos);
  }
}

TEST_CASE("agentd exits 2 for a bad --load file and 1 when the server dies under it",
          "[integration]") {
  test::ServerProcess server;
  const std::string port = std::to_string(server.port());
  const std::string bad = "/tmp/fetchworld-bad-" + std::to_string(getpid()) + ".scm";
  std::ofstream(bad) << "(ConceptNode \"a\" (stv nan nan))\n";
  for (const std::string& file : {bad, std::string("/tmp"), std::string("/no/such/file.scm")}) {
    INFO(file);
    test::ChildProcess agent({FETCHWORLD_AGENTD_EXE, "--port", port, "--load", file});
    CHECK(exitWithin(agent, 20) == 2);
  }
  std::remove(bad.c_str());

  test::ChildProcess agent({FETCHWORLD_AGENTD_EXE, "--port", port});
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  REQUIRE(agent.running());
  server.stop();
  CHECK(exitWithin(agent, 20) == 1);
}

TEST_CASE("agentd gives up a step whose status never comes, and goes on acting", "[integration]") {
  test::ServerProcess server({"--speed", "20"});
  // Between agentd and the world, a proxy keeps back every status of the
  // first step the world accepts that is not a goto (a goto may be re-aimed
  // under a new id).
  std::mutex m;
  std::set<std::uint64_t> sent;
  std::uint64_t withheld = 0;
  int commands_after = 0;
  std::string seen;
  test::FrameProxy proxy(
      server.port(),
      [&](const wire::Envelope& e) {
        if (!e.has_command() || e.command().has_wait()) return;
        std::lock_guard<std::mutex> lock(m);
        if (withheld != 0) {
          ++commands_after;
          seen += e.command().ShortDebugString() + "\n";
        }
        if (!e.command().has_goto_()) sent.insert(e.request_id());
      },
      [&](wire::Envelope& e) {
        std::lock_guard<std::mutex> lock(m);
        if (e.has_reply() && e.reply().accepted() && withheld == 0 && sent.count(e.request_id())) {
          withheld = e.request_id();
        }
        if (!e.has_percept() || withheld == 0) return;
        auto* statuses = e.mutable_percept()->mutable_statuses();
        for (int i = statuses->size() - 1; i >= 0; --i) {
          if (statuses->Get(i).request_id() == withheld) statuses->DeleteSubrange(i, 1);
        }
      });
  test::ChildProcess agent({FETCHWORLD_AGENTD_EXE, "--port", std::to_string(proxy.port())});
  // 40 simulated seconds (step_timeout) are 2 s at 20 times real time.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  auto acting = [&] {
    std::lock_guard<std::mutex> lock(m);
    return commands_after >= 3;
  };
  while (!acting() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  CHECK(acting());
  agent.stop();
  std::ifstream log(agent.logPath());
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  INFO(text);
  INFO(seen);
  CHECK(text.find(") within 40 s: given up") != std::string::npos);
}
