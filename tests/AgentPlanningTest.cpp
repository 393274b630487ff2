// Tests AgentMind's choice of plans: a proof that owes its strength to modus
// ponens' default (a strong implication on a weak premise) is not followed.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <fstream>

#include "TestPaths.h"
#include "agent/control/AgentMind.h"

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
