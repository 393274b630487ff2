#pragma once
// A baseline learner's configuration (agent/data/q-learning.json,
// agent/data/random.json): which learner, the agent configuration whose
// perception (prototypes, predicates) and action vocabulary it shares with
// agentd, and its parameters. As for agentd, the defaults below are the only
// place each value is written: a file names only what it changes.

#include <string>

#include "agent/actions/Body.h"
#include "agent/baselines/QLearner.h"

namespace fetchworld::agent {

struct BaselineConfig {
  enum class Learner { kQLearning, kRandom };
  Learner learner = Learner::kRandom;
  Body agent;                    // perception and actions
  double decision_period = 1.0;  // simulated seconds between decisions, at least
  double action_timeout = 10.0;  // seconds after which a running action no longer holds a decision
  double word_memory = 60.0;     // seconds a heard word stays part of the state (until a reset)
  QLearnerOptions q_learning;    // for Learner::kQLearning

  // Throws ConfigError naming the file and field.
  static BaselineConfig load(const std::string& path);
};

}  // namespace fetchworld::agent
