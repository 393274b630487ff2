#pragma once
// The agent daemon's configuration (agent/data/agent.json): its data files,
// the actions it may take and how they map onto the world server's commands,
// and the planning and exploration settings. The defaults below are the
// tuned values, and the only place they are written: a configuration file
// names only what it changes.

#include <string>
#include <vector>

#include "agent/mining/MinerOptions.h"
#include "agent/perception/PerceptualPredicates.h"
#include "agent/perception/Prototypes.h"

namespace fetchworld::agent {

struct ActionDefinition {
  enum class Argument { kNone, kObject, kHeld };
  std::string name;  // as the agent reasons with it: (GroundedSchemaNode name)
  std::string
      command;  // the server command (common/Commands.h) that takes at most a point or a number
  Argument argument = Argument::kNone;
};

struct AgentConfig {
  PrototypeSet prototypes;
  PredicateSet predicates;
  MinerOptions miner;
  std::string axioms_path;  // Atomese loaded at start: the action semantics
  std::string goal = "(EvaluationLink (PredicateNode \"Reward\"))";
  // What to keep from happening (Atomese; empty: nothing): the first action of
  // each of the likeliest ways to it is left out of plans and exploration.
  std::string avoid;
  std::size_t avoid_paths = 3;  // ways to it looked for, each planning
  std::vector<ActionDefinition> actions;
  double plan_period = 0.5;   // simulated seconds between planning attempts
  double min_strength = 0.2;  // a plan is followed when its goal strength reaches this
  // ...that strength weighed by its evidence, s n / (n + evidence_prior), so
  // that a plan on a single case is a weak plan (see AgentMind::planIfDue).
  bool weigh_evidence = true;
  double weak_premise = 0.1;      // ...unless it rests on a premise this weak (see restsOnDefault)
  double evidence_prior = 4.0;    // imagined failures when proofs are compared (ChainerOptions)
  std::size_t max_steps = 20000;  // chainer budget
  double failure_memory = 10.0;   // seconds an action that failed in a plan is left out of plans
  double disappointment_memory = 20.0;  // seconds a plan that did not bring the goal counts against
  double instant_memory =
      3.0;                     // seconds a heard word (an instant of a context predicate) is a fact
  double goal_wait = 3.0;      // seconds after a plan's last step within which the goal must come
  double action_period = 1.0;  // seconds between exploratory actions
  double salience = 0.6;       // chance to aim at the object that moved last
  double salience_memory = 30;    // seconds after it moved or spoke that it holds attention
  double weak_plan_chance = 0.3;  // chance, per exploratory action, to follow a weak plan instead
  // ...and the chance to follow a variation instead: knowledge learned under
  // other words, carried by an analogy (pln/Analogy.h), or, when the weak plan's
  // implication has disappointed, it with another object in one's place (PlanVariation).
  double variation_chance = 0.5;
  std::size_t variation_tries = 2;  // times each variation is tried, at most
  // An exploratory action's object, when not the salient one, is drawn with
  // weight (1 + its tries in the present context)^-novelty (0: uniformly).
  double novelty = 0.0;
  // Chance that an exploratory try the world refused for want of a remedy it
  // names (out of reach: a goto to the object; hands full: a drop) is taken
  // again after the remedy.
  double remedy_chance = 1.0;
  double save_period = 30.0;  // wall seconds between saves of the knowledge

  // Throws ConfigError naming the file and field.
  static AgentConfig load(const std::string& path);
};

}  // namespace fetchworld::agent
