// Tests AgentMind's choice of plans: a proof that owes its strength to modus
// ponens' default (a strong implication on a weak premise) is not followed;
// a step near but out of reach is preceded by a goto, and so, exploring, is a
// retry of a try refused as out of reach (on the world library).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>

#include "TestPaths.h"
#include "TestWorlds.h"
#include "WordedCases.h"
#include "agent/control/AgentMind.h"
#include "agent/control/MindReport.h"
#include "common/WireGeometry.h"
#include "simserver/world/PerceptBuilder.h"
#include "simserver/world/WireConversion.h"
#include "simserver/world/World.h"

using namespace fetchworld;
using namespace fetchworld::agent;

namespace {

// The plan AgentMind adopts from `knowledge` on one empty percept.
pln::Schema planFrom(const std::string& knowledge) {
  AgentConfig config = AgentConfig::load(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
  config.planning.weak_plan_chance = 0;  // no exploring on weak plans here
  AgentMind mind(config, 1);
  const std::string kb = "/tmp/fetchworld-planning-" + std::to_string(getpid()) + ".scm";
  std::ofstream(kb) << knowledge;
  mind.load(kb);
  std::remove(kb.c_str());
  wire::Percept p;
  p.set_time(1.0);
  (void)mind.onPercept(p);
  return mind.lastPlan();
}

std::string sitKnowledge(double heard_strength) {
  return R"((PredictiveImplicationLink (stv 0.9 0.5)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "TeacherSay") (ConceptNode "sit"))
    (EvaluationLink (PredicateNode "try") (ExecutionLink (GroundedSchemaNode "sit"))))
  (EvaluationLink (PredicateNode "Reward")))
(EvaluationLink (stv )" +
         std::to_string(heard_strength) + R"( 0.9) (PredicateNode "TeacherSay") (ConceptNode "sit"))
)";
}

// What the mind sent, on the world library: each goto begun, each lift and
// drop, with the world's reason when it refused it.
struct Sent {
  std::string command;
  sim::Reject refused = sim::Reject::kNone;
  int held = -1;   // what the dog held as it was sent
  int aimed = -1;  // a lift's: the object whose centre is nearest its point
};

// Runs `mind` as the dog of `world` (goto, lift and drop carried out,
// anything else refused) until `done` or `frames` percepts have passed.
std::vector<Sent> act(sim::World& world, AgentMind& mind, int frames,
                      const std::function<bool()>& done) {
  const sim::PerceptBuilder builder(world);
  const int dog = world.findAvatar("dog");
  std::vector<Sent> sent;
  std::uint64_t id = 0;
  for (int frame = 0; frame < frames && !done(); ++frame) {
    world.advancePercept();
    wire::Percept p;
    p.set_time(world.time());
    builder.addPolygonVision(dog, p);
    builder.addProprioception(dog, p);
    for (const auto& s : world.takeInbox(dog).statuses) *p.add_statuses() = sim::toWire(s);
    const auto intent = mind.onPercept(p);
    if (!intent) continue;
    const wire::Command& c = intent->command;
    mind.sent(++id, *intent, world.time());
    sim::CommandResult r = sim::CommandResult::reject(sim::Reject::kNotAllowed, "not in this test");
    if (c.has_goto_()) {
      r = world.goTo(dog, toEigen(c.goto_().target()), 0, id);
      if (!intent->continues) sent.push_back({"goto"});
    } else if (c.has_lift()) {
      const Eigen::Vector3d point = toEigen(c.lift().point());
      int aimed = -1;
      for (int o = 0; o < static_cast<int>(world.objectCount()); ++o) {
        const double d = (world.objectState(o).position - point).norm();
        if (aimed < 0 || d < (world.objectState(aimed).position - point).norm()) aimed = o;
      }
      const int held = world.holding(dog);
      r = world.lift(dog, point, id);
      sent.push_back({"lift", r.code, held, aimed});
    } else if (c.has_drop()) {
      r = world.drop(dog, id);
      sent.push_back({"drop", r.code});
    }
    if (!r.accepted()) mind.rejected(id, world.time(), sim::toWire(r.code));
  }
  return sent;
}

// The configured agent with only the actions of these commands.
AgentConfig withCommands(const std::vector<std::string>& commands) {
  AgentConfig config = AgentConfig::load(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
  std::erase_if(config.body.actions.all(), [&](const ActionDefinition& a) {
    return std::find(commands.begin(), commands.end(), a.command) == commands.end();
  });
  REQUIRE(config.body.actions.all().size() == commands.size());
  config.exploration.salience = 0;
  return config;
}

}  // namespace

TEST_CASE("a proof resting on a weak premise is no plan, whatever modus ponens' default") {
  // 0.9 x 0.01 + 0.2 x 0.99 = 0.207: over min_strength (0.2) by the default alone.
  CHECK(planFrom(sitKnowledge(0.01)).steps.empty());
  // The same implication on a premise that holds: the plan is to sit.
  const pln::Schema plan = planFrom(sitKnowledge(0.95));
  REQUIRE(plan.steps.size() == 1);
  CHECK(plan.steps[0].action == "sit");
}

TEST_CASE("a plan's step near its object but out of reach goes to the object first") {
  // The ball 1.1 m ahead: near (1.2 m) but beyond the dog's reach (0.8 m).
  sim::World world(test::roomWith(test::kBallAt(1.1, 0, 0.1)), 1);
  AgentConfig config = AgentConfig::load(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
  config.planning.weak_plan_chance = 0;
  config.exploration.action_period = 1000;  // no exploring: only the plan acts
  AgentMind mind(config, 1);
  const std::string kb = "/tmp/fetchworld-reach-" + std::to_string(getpid()) + ".scm";
  std::ofstream(kb) << R"((PredictiveImplicationLink (stv 0.95 0.9)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "near") (ListLink (ConceptNode "me") (ConceptNode "ball-1")))
    (EvaluationLink (PredicateNode "try") (ExecutionLink (GroundedSchemaNode "lift") (ConceptNode "ball-1"))))
  (EvaluationLink (PredicateNode "Reward")))
)";
  mind.load(kb);
  std::remove(kb.c_str());
  const int dog = world.findAvatar("dog");
  const std::vector<Sent> sent = act(world, mind, 200, [&] { return world.holding(dog) >= 0; });
  // The lift from where the plan began was out of reach; a goto, then the lift.
  REQUIRE(sent.size() >= 3);
  CHECK(sent[0].command == "lift");
  CHECK(sent[1].command == "goto");
  CHECK(sent[2].command == "lift");
  CHECK(world.holding(world.findAvatar("dog")) == world.findObject("ball"));
}

TEST_CASE("exploring, a lift refused as out of reach is taken again after a goto to its object") {
  const AgentConfig config = withCommands({"goto", "lift"});
  int refused = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    CAPTURE(seed);
    // The ball 3 m ahead: neither near nor within reach.
    sim::World world(test::roomWith(test::kBallAt(3, 0, 0.1)), 1);
    const int dog = world.findAvatar("dog");
    AgentMind mind(config, seed);
    const auto sent = act(world, mind, 600, [&] { return world.holding(dog) >= 0; });
    for (std::size_t i = 0; i < sent.size(); ++i) {
      if (sent[i].refused != sim::Reject::kOutOfReach) continue;
      ++refused;
      // (Drawn at random, goto then lift would follow one time in four.)
      REQUIRE(i + 2 < sent.size());
      CHECK(sent[i + 1].command == "goto");
      CHECK(sent[i + 2].command == "lift");
    }
    CHECK(world.holding(dog) == world.findObject("ball"));
  }
  CHECK(refused >= 3);
}

TEST_CASE("exploring, a lift refused for full hands is taken again after a drop") {
  const AgentConfig config = withCommands({"lift", "drop", "bark", "sit"});
  int refused = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    CAPTURE(seed);
    // The block in the dog's mouth, the ball within reach beside it.
    sim::World world(
        test::roomWith(std::string(test::kBallAt(0.6, 0.3, 0.1)) +
                       R"(, {"name": "block", "shape": "box", "size": [0.2, 0.2, 0.2], "mass": 0.5,
                             "position": [0.6, -0.3, 0.1]})"),
        1);
    const int dog = world.findAvatar("dog");
    const int ball = world.findObject("ball");
    REQUIRE(world.lift(dog, Eigen::Vector3d(0.6, -0.3, 0.1), 1).accepted());
    for (int i = 0; i < 100; ++i) world.advancePercept();  // the lift done
    REQUIRE(world.holding(dog) == world.findObject("block"));
    (void)world.takeInbox(dog);
    AgentMind mind(config, seed);
    const auto sent = act(world, mind, 600, [&] { return world.holding(dog) == ball; });
    for (std::size_t i = 0; i < sent.size(); ++i) {
      // (A lift at what is in hand has no remedy.)
      if (sent[i].refused != sim::Reject::kHandsFull || sent[i].aimed == sent[i].held) continue;
      ++refused;
      // (Drawn at random, drop then lift would follow one time in sixteen.)
      REQUIRE(i + 2 < sent.size());
      CHECK(sent[i + 1].command == "drop");
      CHECK(sent[i + 2].command == "lift");
    }
  }
  CHECK(refused >= 3);
}

namespace {

// Under "block", near the block, its lift was rewarded; under "ball", the
// ball's, seldom (a pair parallel under block -> ball, block-1 -> ball-1);
// under "block", bringing the block to the teacher is.
const std::string kTwoWords =
    test::liftUnder("block", "block-1", "0.9 0.2") + test::bringUnder("block", "block-1", "1 0.2");
const std::string kBallLift = test::liftUnder("ball", "ball-1", "0.05 0.2");

// What goto and lift bring about, and that what is held stays held on a goto.
std::string bodyKnowledge() {
  const auto holding = [](const std::string& x) {
    return R"((EvaluationLink (PredicateNode "holding") (ConceptNode ")" + x + R"(")))";
  };
  const auto implication = [](const std::string& a, const std::string& b) {
    return "(PredictiveImplicationLink (stv 0.95 0.5) " + a + " " + b + ")\n";
  };
  std::string out;
  for (const std::string x : {"ball-1", "block-1", "person-1"}) {
    out += implication(test::tried("goto", x), test::nearMe(x));
  }
  for (const std::string x : {"ball-1", "block-1"}) {
    out += implication("(SequentialAndLink " + test::nearMe(x) + test::tried("lift", x) + ")",
                       holding(x));
    out += implication("(SequentialAndLink " + holding(x) + test::tried("goto", "person-1") + ")",
                       holding(x));
  }
  return out;
}

// The first plan AgentMind adopts from `knowledge` in a room with the ball,
// the block and the teacher, having heard the teacher say `word`; and its explanation.
struct Adopted {
  pln::Schema plan;
  std::string explanation;
};
Adopted firstPlanAfterHearing(const std::string& knowledge, const std::string& word) {
  // The teacher ahead of the dog, in view, the ball and the block either side.
  sim::World world(sim::WorldSpec::parse(R"({"name": "two-words", "room": {"size": [10, 10]},
      "objects": [)" + std::string(test::kBallAt(2, 1.5, 0.1)) +
                                             R"(, {"name": "block", "shape": "box",
          "size": [0.2, 0.2, 0.2], "mass": 0.5, "position": [2, -1.5, 0.1]}],
      "avatars": [{"name": "dog", "role": "agent", "position": [0, 0, 0.25], "yaw": 0,
          "size": [0.8, 0.35, 0.5], "mass": 25, "speed": 1.5, "turn_rate": 3, "reach": 0.8},
        {"name": "teacher", "role": "teacher", "position": [3.5, 0, 0.9],
          "size": [0.4, 0.5, 1.8], "mass": 70}]})",
                                         "two-words.json"),
                   1);
  AgentConfig config = AgentConfig::load(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
  config.planning.weak_plan_chance = 1;  // the weak plan's variation at the first action slot
  config.variation.chance = 1;
  AgentMind mind(config, 1);
  const std::string kb = "/tmp/fetchworld-analogy-" + std::to_string(getpid()) + ".scm";
  std::ofstream(kb) << knowledge << bodyKnowledge();
  mind.load(kb);
  std::remove(kb.c_str());
  const sim::PerceptBuilder builder(world);
  const int dog = world.findAvatar("dog");
  for (int frame = 0; frame < 40 && !mind.following(); ++frame) {
    world.advancePercept();
    wire::Percept p;
    p.set_time(world.time());
    builder.addPolygonVision(dog, p);
    builder.addProprioception(dog, p);
    if (frame == 1) {
      auto* heard = p.add_heard();
      heard->set_text(word);
      setVec3(heard->mutable_speaker_position(), Eigen::Vector3d(3.5, 0, 1.6));
    }
    (void)mind.onPercept(p);
  }
  std::ostringstream explanation;
  explain(mind, explanation);
  return {mind.lastPlan(), explanation.str()};
}

}  // namespace

TEST_CASE("under another word, knowledge of one word is carried by the analogy the two show") {
  // Bringing the block under "block", renamed by the pair of lifts: the ball
  // and "ball" together, the teacher as it was.
  const auto [plan, explanation] = firstPlanAfterHearing(kTwoWords + kBallLift, "ball");
  REQUIRE_FALSE(plan.steps.empty());
  CHECK(plan.steps.back().toString() == "try drop ball-1");
  const bool to_teacher = std::any_of(plan.steps.begin(), plan.steps.end(), [](const auto& s) {
    return s.toString() == "try goto person-1";
  });
  CHECK(to_teacher);
  // What it carried, and why, can be read.
  CHECK_THAT(explanation, Catch::Contains("Analogies between cases") &&
                              Catch::Contains("  ball in the place of block, ball-1 in the place "
                                              "of block-1 1\n"));
  // Without a pair to show the analogy, what was learned under "block" says
  // nothing of "ball": nothing to plan under it, the ball's lift aside.
  const pln::Schema without = firstPlanAfterHearing(kTwoWords, "ball").plan;
  const bool drops = std::any_of(without.steps.begin(), without.steps.end(),
                                 [](const auto& s) { return s.action == "drop"; });
  CHECK_FALSE(drops);
}

TEST_CASE("what the body's own motion brings is avoided through every goto, whatever its object") {
  // Moving is punished (learned of one goto, say): a goto to anything moves
  // the body (the body schema of action-axioms.scm), so none is tried, nor a
  // lift out of reach that would need one; without that knowledge gotos are.
  const AgentConfig config = withCommands({"goto", "lift", "bark", "sit"});
  auto gotos = [&](bool motion_punished, std::uint64_t seed) {
    sim::World world(test::roomWith(std::string(test::kBallAt(3, 0, 0.1)) +
                                    R"(, {"name": "block", "shape": "box", "size": [0.2, 0.2, 0.2],
                                          "mass": 0.5, "position": [0, 3, 0.1]})"),
                     1);
    AgentMind mind(config, seed);
    if (motion_punished) {
      const std::string kb = "/tmp/fetchworld-motion-" + std::to_string(getpid()) + ".scm";
      std::ofstream(kb) << R"((PredictiveImplicationLink (stv 1 0.9)
  (EvaluationLink (PredicateNode "walking") (ConceptNode "me"))
  (EvaluationLink (PredicateNode "Punishment")))
)";
      mind.load(kb);
      std::remove(kb.c_str());
    }
    const auto sent = act(world, mind, 300, [] { return false; });
    return std::count_if(sent.begin(), sent.end(),
                         [](const Sent& s) { return s.command == "goto"; });
  };
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    CAPTURE(seed);
    CHECK(gotos(true, seed) == 0);
    CHECK(gotos(false, seed) > 0);
  }
}
