// Integration test of the learning agent with real processes: simserver and
// agentd run as separate processes, the teacher runs the paper's stage-1
// curriculum in this process, all over loopback sockets.
#include <catch2/catch.hpp>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "ChildProcess.h"
#include "ServerProcess.h"
#include "TestPaths.h"
#include "agent/atoms/Atomese.h"
#include "agent/pln/TrajectoryPrinter.h"
#include "common/Client.h"
#include "teacher/TeacherBot.h"

using namespace fetchworld;
using namespace std::chrono_literals;

TEST_CASE("from an empty AtomSpace the agent learns what stage 1 rewards",
          "[integration][learning]") {
  test::ServerProcess server(
      {"--lockstep", "--speed", "max", "--wait-clients", "2", "--seed", "1"});
  const std::string kb = "/tmp/fetchworld-test-agent-" + std::to_string(getpid()) + ".scm";
  const std::string explain = kb + ".explain";
  test::ChildProcess agent({FETCHWORLD_AGENTD_EXE, "--port", std::to_string(server.port()),
                            "--seed", "1", "--save", kb, "--explain", explain});
  teacher::Curriculum c = teacher::Curriculum::load(FETCHWORLD_CURRICULA_DIR "/fetch.json");
  c.stages.resize(1);  // stage 1 only: lifting the ball is rewarded
  c.stages[0].episodes = 10;
  Client link;
  link.connect("127.0.0.1", server.port());
  const wire::Welcome welcome = link.hello(wire::ROLE_TEACHER, "test-teacher");
  std::string dog;
  for (const auto& a : welcome.world().avatars()) {
    if (a.role() == wire::ROLE_AGENT) dog = a.name();
  }
  teacher::TeacherBot bot(c, welcome.avatar(), dog);
  while (!bot.finished()) {
    auto env = link.receive(30000ms);
    REQUIRE(env);
    if (env->has_percept()) bot.onPercept(env->percept(), link);
  }
  // A second more: the agent perceives the last reward.
  for (int frames = 0; frames < 10;) {
    auto env = link.receive(30000ms);
    REQUIRE(env);
    if (!env->has_percept()) continue;
    bot.onPercept(env->percept(), link);
    ++frames;
  }
  int successes = 0;
  for (const auto& e : bot.episodes()) successes += e.success;
  CHECK(successes >= 6);       // measured: 10 of 10 for seed 1
  REQUIRE(agent.stop() == 0);  // SIGTERM: saves and explains, exit 0

  agent::AtomSpace space;
  agent::loadAtomeseFile(space, kb);
  bool holding_to_reward = false;
  double lift_alone = -1, lift_in_context = -1;
  std::string learned;
  for (agent::Handle h : space.ofType(agent::AtomType::kPredictiveImplicationLink)) {
    const std::string text = agent::pln::shorthand(space, h);
    const double s = space.truthValue(h).strength();
    if (text.find("holding ball") != std::string::npos) {
      learned += text + " " + space.truthValue(h).toString() + "\n";
    }
    // How to come to hold the ball: a lift, and what makes it work (being near).
    if (text == "PredImp(try lift ball-1, holding ball-1)") lift_alone = s;
    if (text == "PredImp(SeqAnd(near(me, ball-1), try lift ball-1), holding ball-1)") {
      lift_in_context = s;
    }
    if (text.find("PredImp(holding ball-") == 0 && text.find(", Reward)") != std::string::npos &&
        s > 0.8) {
      holding_to_reward = true;
    }
  }
  INFO("learned about holding:\n" << learned);
  // Measured for seed 1: 0.46 alone, 0.59 near the ball. 'near' (1.2 m) is not
  // always within reach (0.8 m): a planned lift from near but out of reach is
  // refused, and counts against the implication, before the agent goes closer
  // and lifts (0.45 near the ball and 0.39 alone before exploratory lifts from
  // afar were taken again after a goto; 0.59 near before a plan's lift went
  // closer, when such a plan failed instead; 0.21 alone before a goto looked
  // for a ball not in view).
  CHECK(lift_alone >= 0);
  CHECK(lift_in_context > lift_alone);
  CHECK(holding_to_reward);
  std::ifstream in(explain);
  std::stringstream text;
  text << in.rdbuf();
  CHECK_THAT(text.str(), Catch::Contains("Learned implications") &&
                             Catch::Contains("Inference trajectory of the last plan") &&
                             Catch::Contains("by ModusPonensRule from") &&
                             Catch::Contains("Strongest candidates for the goal") &&
                             Catch::Contains("(an implication)"));
  std::ifstream dot(explain + ".dot");
  CHECK(dot.good());
  std::remove(kb.c_str());
  std::remove(explain.c_str());
  std::remove((explain + ".dot").c_str());
}
