#pragma once
// A baseline learner's configuration (agent/data/q-learning.json,
// agent/data/random.json): which learner, the agent configuration whose
// perception (prototypes, predicates) and action vocabulary it shares with
// agentd, and its parameters. Every parameter is written in the data file
// and nowhere else: a missing one is an error naming the file and field.

#include <string>

#include "agent/baselines/QLearner.h"
#include "agent/control/AgentConfig.h"

namespace fetchworld::agent {

struct BaselineConfig {
  enum class Learner { kQLearning, kRandom };
  Learner learner = Learner::kRandom;
  AgentConfig agent;           // perception and actions; its planning settings are unused
  double decision_period = 0;  // simulated seconds between decisions, at least
  double action_timeout = 0;   // seconds after which a running action no longer holds a decision
  double word_memory = 0;      // seconds a heard word stays part of the state (until a reset)
  QLearnerOptions q_learning;  // for Learner::kQLearning

  // Throws ConfigError naming the file and field.
  static BaselineConfig load(const std::string& path);
};

}  // namespace fetchworld::agent
