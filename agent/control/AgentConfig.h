#pragma once
// The agent daemon's configuration (agent/data/agent.json): its data files,
// the actions it may take, the goal, and one section for each part of the
// mind, which reads only its own (the JSON sections mirror these structs).
// The defaults below are the tuned values, and the only place they are
// written (the chainer's own from pln::ChainerOptions): a configuration file
// names only what it changes.

#include <iosfwd>
#include <string>
#include <vector>

#include "agent/actions/Body.h"
#include "agent/mining/MinerOptions.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/KindAbstraction.h"

namespace fetchworld::agent {

// "planning": Planner.
struct PlanningOptions {
  double period = 0.5;        // simulated seconds between planning attempts
  double min_strength = 0.2;  // a plan is followed when its goal strength reaches this
  // ...that strength weighed by its evidence, s n / (n + evidence_prior), so
  // that a plan on a single case is a weak plan (see Planner::plan).
  bool weigh_evidence = true;
  double weak_premise = 0.1;  // ...unless it rests on a premise this weak (see pln::restsOnDefault)
  // Imagined failures when proofs are compared.
  double evidence_prior = pln::ChainerOptions{}.evidence_prior;
  std::size_t max_steps = pln::ChainerOptions{}.max_steps;  // chainer budget
  std::size_t avoid_paths = 3;  // ways to what is to be avoided looked for, each planning
  double instant_memory =
      3.0;  // seconds a heard word (an instant of a context predicate) is a fact
  double weak_plan_chance = 0.3;  // chance, per exploratory action, to follow a weak plan instead
};

// "variation": Variations, knowledge varied or carried by an analogy.
struct VariationOptions {
  // The chance to follow a variation instead of a weak plan: knowledge learned
  // under other words, carried by an analogy (pln/Analogy.h), or, when the weak
  // plan's implication has disappointed, it with another object in one's place
  // (PlanVariation).
  double chance = 0.5;
  std::size_t tries = 2;   // times each variation is tried, at most
  std::size_t proofs = 4;  // variations proved per planning, at most: the rest wait for the next
  // Seconds a variation that could not be planned waits before it is proved again.
  double unplannable_wait = 10.0;
};

// "expectation": Expectations, what plans promised and what failed.
struct ExpectationOptions {
  double goal_wait = 3.0;  // seconds after a plan's last step within which the goal must come
  double disappointment_memory = 20.0;  // seconds a plan that did not bring the goal counts against
  double failure_memory = 10.0;  // seconds an action that failed in a plan is left out of plans
};

// "exploration": Explorer.
struct ExplorationOptions {
  double action_period = 1.0;   // seconds between exploratory actions
  double salience = 0.6;        // chance to aim at the object that moved last
  double salience_memory = 30;  // seconds after it moved or spoke that it holds attention
  // An exploratory action's object, when not the salient one, is drawn with
  // weight (1 + its tries in the present context)^-novelty (0: uniformly).
  double novelty = 0.0;
};

// "execution": StepExecutor.
struct ExecutionOptions {
  // Chance that an exploratory try the world refused for want of a remedy it
  // names (out of reach: a goto to the object; hands full: a drop) is taken
  // again after the remedy.
  double remedy_chance = 1.0;
  // Simulated seconds after its latest command within which a running step's
  // status must come (beyond the world's own goto timeout, 30 s by default):
  // one that never comes (a lost frame, a world that forgot it) fails the
  // step, so that the agent goes on acting.
  double step_timeout = 40.0;
};

struct AgentConfig {
  Body body;  // perception and the action vocabulary
  MinerOptions miner;
  std::string axioms_path;  // Atomese loaded at start: the action semantics
  std::string goal;         // Atomese: what the agent acts for (required)
  // What to keep from happening (Atomese; empty: nothing): the first action of
  // each of the likeliest ways to it is left out of plans and exploration.
  std::string avoid;
  PlanningOptions planning;
  VariationOptions variation;
  ExpectationOptions expectation;
  ExplorationOptions exploration;
  ExecutionOptions execution;
  pln::AbstractionParameters kinds;  // "kinds": KindAbstraction (its defaults are its own)
  double save_period = 30.0;         // wall seconds between saves of the knowledge

  std::string source;               // the file it was read from
  std::vector<std::string> stated;  // the values the file names ("planning.period", ...)

  // Throws ConfigError naming the file and field.
  static AgentConfig load(const std::string& path);
  // Every value in force, a line each, with where it comes from (the file or the default).
  void print(std::ostream& out) const;
};

}  // namespace fetchworld::agent
