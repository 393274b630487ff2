// Tests AgentMind's choice of plans: a proof that owes its strength to modus
// ponens' default (a strong implication on a weak premise) is not followed;
// a step near but out of reach is preceded by a goto (on the world library).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <fstream>

#include "TestPaths.h"
#include "TestWorlds.h"
#include "agent/control/AgentMind.h"
#include "common/WireGeometry.h"
#include "simserver/PerceptBuilder.h"
#include "simserver/WireConversion.h"
#include "simserver/World.h"

using namespace fetchworld;
using namespace fetchworld::agent;

namespace {

// The plan AgentMind adopts from `knowledge` on one empty percept.
pln::Schema planFrom(const std::string& knowledge) {
  AgentConfig config = AgentConfig::load(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
  config.weak_plan_chance = 0;  // no exploring on weak plans here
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
  const sim::PerceptBuilder builder(world);
  const int dog = world.findAvatar("dog");
  AgentConfig config = AgentConfig::load(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
  config.weak_plan_chance = 0;
  config.action_period = 1000;  // no exploring: only the plan acts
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
  std::vector<std::string> sent;
  std::uint64_t id = 0;
  for (int frame = 0; frame < 200 && world.holding(dog) < 0; ++frame) {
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
      if (!intent->continues) sent.push_back("goto");
    } else if (c.has_lift()) {
      r = world.lift(dog, toEigen(c.lift().point()), id);
      sent.push_back("lift");
    }
    if (!r.accepted()) mind.rejected(id, world.time(), sim::toWire(r.code));
  }
  // The lift from where the plan began was out of reach; a goto, then the lift.
  REQUIRE(sent.size() >= 3);
  CHECK(sent[0] == "lift");
  CHECK(sent[1] == "goto");
  CHECK(sent[2] == "lift");
  CHECK(world.holding(dog) == world.findObject("ball"));
}
