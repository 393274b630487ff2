// Tests teacher-bot's episode set-up against the real server: a hiding the
// agent is to watch ("seen": true) waits until the agent faces the place.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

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
// A lockstep server of `world` with a teacher and an agent connected.
struct Session {
  test::ServerProcess server;
  Client teacher_link, agent_link;
  std::string teacher, dog;  // their avatars
  explicit Session(const std::string& world)
      : server({"--lockstep", "--speed", "max", "--wait-clients", "2", "--seed", "1", "--world",
                world}) {
    teacher_link.connect("127.0.0.1", server.port());
    agent_link.connect("127.0.0.1", server.port());
    const wire::Welcome welcome = teacher_link.hello(wire::ROLE_TEACHER, "test-teacher");
    agent_link.hello(wire::ROLE_AGENT, "still-dog");
    teacher = welcome.avatar();
    for (const auto& a : welcome.world().avatars()) {
      if (a.role() == wire::ROLE_AGENT) dog = a.name();
    }
  }
};

double secondsUntilHidden(double yaw) {
  Session session(twoCratesWithDogYaw(yaw));
  Client& teacher_link = session.teacher_link;
  Client& agent_link = session.agent_link;
  const std::string& dog = session.dog;
  teacher::TeacherBot bot(teacher::Curriculum::load(FETCHWORLD_CURRICULA_DIR "/a-not-b.json"),
                          session.teacher, dog);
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

namespace {

// Episodes of `curriculum_json` in two-crates.json with an agent that only
// waits; `watch` sees each frame's percepts, the teacher's and the agent's.
// Returns the bot.
using Watch =
    std::function<void(const wire::Percept& teacher_view, const wire::Percept& agent_view)>;
std::unique_ptr<teacher::TeacherBot> runStill(const std::string& curriculum_json, int episodes,
                                              const Watch& watch) {
  Session session(FETCHWORLD_WORLDS_DIR "/two-crates.json");
  Client& teacher_link = session.teacher_link;
  Client& agent_link = session.agent_link;
  auto bot = std::make_unique<teacher::TeacherBot>(
      teacher::Curriculum::parse(curriculum_json, "setup-test.json"), session.teacher, session.dog);
  bot->setStopAtCriterion(false);
  for (int frame = 0; frame < 20000 && static_cast<int>(bot->episodes().size()) < episodes;
       ++frame) {
    auto env = teacher_link.receive(30000ms);
    REQUIRE(env);
    if (!env->has_percept()) continue;
    bot->onPercept(env->percept(), teacher_link);
    for (;;) {
      auto a = agent_link.receive(30000ms);
      REQUIRE(a);
      if (!a->has_percept()) continue;
      watch(env->percept(), a->percept());
      break;
    }
    agent_link.send(waitCommand());
  }
  REQUIRE(static_cast<int>(bot->episodes().size()) >= episodes);
  return bot;
}

}  // namespace

TEST_CASE("a set-up's order: say the word, wait, then throw, cues balanced in rounds",
          "[integration][teacher]") {
  const std::string curriculum = R"J({
    "episode_timeout": 1,
    "setup": {"throw": {"objects": ["ball"]}, "order": ["say", "wait 2", "throw"],
              "cues": ["fetch", "stay", "sit"], "cue_schedule": "balanced"},
    "stages": [{"name": "s", "episodes": 6, "rewards": [{"when": ["holding ball"]}]}]})J";
  std::vector<double> heard_at;
  std::vector<std::pair<double, double>> ball_speed;  // time, as the teacher sees it
  auto bot = runStill(curriculum, 6, [&](const wire::Percept& seen, const wire::Percept& p) {
    if (p.heard_size() > 0) heard_at.push_back(p.time());
    for (const auto& o : seen.objects()) {
      if (o.id() == "ball") ball_speed.emplace_back(seen.time(), toEigen(o.velocity()).norm());
    }
  });
  REQUIRE(heard_at.size() >= 6);
  for (std::size_t i = 0; i < 6; ++i) {
    // The throw: the first frame after the word with the ball flying, it at rest before.
    double thrown = -1;
    for (std::size_t k = 1; k < ball_speed.size() && thrown < 0; ++k) {
      if (ball_speed[k].first > heard_at[i] && ball_speed[k].second > 1.0 &&
          ball_speed[k - 1].second < 0.5) {
        thrown = ball_speed[k].first;
      }
    }
    INFO("episode " << i + 1 << ": heard at " << heard_at[i] << ", thrown at " << thrown);
    CHECK(thrown - heard_at[i] >= 1.9);
    CHECK(thrown - heard_at[i] <= 2.3);
  }
  // Every round of three episodes says each cue once.
  for (std::size_t round = 0; round < 2; ++round) {
    std::set<std::string> said;
    for (std::size_t i = 0; i < 3; ++i) said.insert(bot->episodes()[round * 3 + i].cue);
    CHECK(said == std::set<std::string>{"fetch", "stay", "sit"});
  }
}

TEST_CASE("an object is hidden behind one of several hiders, a different one across episodes",
          "[integration][teacher]") {
  const std::string curriculum = R"J({
    "episode_timeout": 0.5,
    "setup": {"place": [{"object": "ball", "behind": ["crate_a", "crate_b"], "seen": false}]},
    "stages": [{"name": "s", "episodes": 8, "rewards": [{"when": ["holding ball"]}]}]})J";
  const teacher::Curriculum c = teacher::Curriculum::parse(curriculum, "hide.json");
  REQUIRE(c.stages[0].setup.placements[0].behind == std::vector<std::string>{"crate_a", "crate_b"});
  // Where the ball lies, as the teacher sees it: by one crate or the other.
  std::set<std::string> hidden_by;
  runStill(curriculum, 8, [&](const wire::Percept& p, const wire::Percept&) {
    Eigen::Vector3d ball = Eigen::Vector3d::Constant(1e9);
    for (const auto& o : p.objects()) {
      if (o.id() == "ball") ball = toEigen(o.position());
    }
    for (const auto& o : p.objects()) {
      if (o.id().rfind("crate_", 0) == 0 && (toEigen(o.position()) - ball).head<2>().norm() < 0.8)
        hidden_by.insert(o.id());
    }
  });
  CHECK(hidden_by == std::set<std::string>{"crate_a", "crate_b"});
}

TEST_CASE("a word said before a wait is heard by the rules, a criterion per cue",
          "[integration][teacher]") {
  // Only 'fetch' is rewarded, by its being heard: half of the episodes succeed.
  auto curriculum = [](bool per_cue) {
    return std::string(R"J({
      "episode_timeout": 1,
      "setup": {"order": ["say", "wait 1"], "cues": ["fetch", "stay"], "cue_schedule": "balanced"},
      "stages": [{"name": "s", "episodes": 4, "rewards": [{"when": ["heard fetch"]}]}],
      "criterion": {"successes": 1, "of_last": 2, "per_cue": )J") +
           (per_cue ? "true" : "false") + "}}";
  };
  auto any = runStill(curriculum(false), 4, [](const wire::Percept&, const wire::Percept&) {});
  int successes = 0;
  for (const auto& e : any->episodes()) {
    CHECK(e.success == (e.cue == "fetch"));
    successes += e.success;
  }
  CHECK(successes == 2);
  CHECK(any->criterionMet());
  // Each cue at the criterion's rate: 'stay' never succeeds, so it is never met.
  auto each = runStill(curriculum(true), 4, [](const wire::Percept&, const wire::Percept&) {});
  CHECK_FALSE(each->criterionMet());
}
