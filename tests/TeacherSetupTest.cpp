// Tests teacher-bot's episode set-up against the real server: a hiding the
// agent is to watch ("seen": true) waits until the agent faces the place.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ServerProcess.h"
#include "TestPaths.h"
#include "common/Client.h"
#include "common/WireGeometry.h"
#include "teacher/TeacherBot.h"

using namespace fetchworld;
using namespace std::chrono_literals;

namespace {

wire::Command waitCommand() {
  wire::Command w;
  w.mutable_wait();
  return w;
}

// two-crates.json with the dog turned by `yaw`.
std::string twoCratesWithDogYaw(double yaw) {
  std::ifstream in(FETCHWORLD_WORLDS_DIR "/two-crates.json");
  nlohmann::json world = nlohmann::json::parse(in);
  for (auto& a : world["avatars"]) {
    if (a["role"] == "agent") a["yaw"] = yaw;
  }
  const std::string path = "/tmp/fetchworld-teacher-setup-" + std::to_string(getpid()) + "-" +
                           std::to_string(static_cast<int>(std::lround(yaw * 100))) + ".json";
  std::ofstream(path) << world.dump();
  return path;
}

// Runs the a-not-b set-up with an agent that does nothing but wait, turned
// by `yaw`; returns the simulated seconds from the set-up's start until the
// ball lies behind crate A (beyond it, seen from the dog).
double secondsUntilHidden(double yaw) {
  test::ServerProcess server({"--lockstep", "--speed", "max", "--wait-clients", "2", "--seed", "1",
                              "--world", twoCratesWithDogYaw(yaw)});
  teacher::Curriculum c = teacher::Curriculum::load(FETCHWORLD_CURRICULA_DIR "/a-not-b.json");
  Client teacher_link, agent_link;
  teacher_link.connect("127.0.0.1", server.port());
  agent_link.connect("127.0.0.1", server.port());
  const wire::Welcome welcome = teacher_link.hello(wire::ROLE_TEACHER, "test-teacher");
  agent_link.hello(wire::ROLE_AGENT, "still-dog");
  std::string dog;
  for (const auto& a : welcome.world().avatars()) {
    if (a.role() == wire::ROLE_AGENT) dog = a.name();
  }
  teacher::TeacherBot bot(c, welcome.avatar(), dog);
  double start = -1;
  for (int frame = 0; frame < 300; ++frame) {
    auto env = teacher_link.receive(30000ms);
    REQUIRE(env);
    if (!env->has_percept()) continue;
    const wire::Percept& p = env->percept();
    Eigen::Vector3d ball, crate, dog_at;
    for (const auto& o : p.objects()) {
      if (o.id() == "ball") ball = toEigen(o.position());
      if (o.id() == "crate_a") crate = toEigen(o.position());
    }
    for (const auto& a : p.avatars()) {
      if (a.name() == dog) dog_at = toEigen(a.position());
    }
    if (start < 0) start = p.time();
    const Eigen::Vector2d away = (crate - dog_at).head<2>().normalized();
    if ((ball - crate).head<2>().norm() < 0.8 && (ball - crate).head<2>().dot(away) > 0.2) {
      return p.time() - start;
    }
    bot.onPercept(p, teacher_link);
    // The dog's turn: nothing but waiting.
    for (;;) {
      auto a = agent_link.receive(30000ms);
      REQUIRE(a);
      if (a->has_percept()) break;
    }
    agent_link.send(waitCommand());
  }
  FAIL("the ball was never hidden behind crate A");
  return -1;
}

}  // namespace

TEST_CASE("a hiding the agent is to watch waits, a while, until the agent faces the place",
          "[integration][teacher]") {
  // Facing both crates (the shipped world): shown for show_seconds (1 s), then hidden.
  const double facing = secondsUntilHidden(-0.3);
  CHECK(facing >= 1.0);
  CHECK(facing < 2.0);
  // Crate A behind the dog, which never turns: hidden anyway, after the wait (5 s more).
  const double away = secondsUntilHidden(-1.57);
  CHECK(away >= 6.0);
  CHECK(away < 7.0);
}
