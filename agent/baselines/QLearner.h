#pragma once
// Tabular Q-learning (Watkins and Dayan 1992; Sutton and Barto, "Reinforcement
// Learning", 2nd ed., section 6.5): after action a in state s, reward r and
// next state s',
//   Q(s,a) <- Q(s,a) + alpha (r + gamma max_a' Q(s',a') - Q(s,a)),
// with max over the actions applicable in s' (0 at the end of an episode);
// choices are epsilon-greedy, ties broken uniformly at random, and a pair
// never updated is worth initial_value.

#include <cstdint>
#include <map>
#include <random>

#include "agent/baselines/Learner.h"

namespace fetchworld::agent {

// The defaults of agent/data/q-learning.json (BaselineConfig), written only here.
struct QLearnerOptions {
  double alpha = 0.1;    // learning rate
  double gamma = 0.9;    // discount
  double epsilon = 0.1;  // chance of a random action
  double initial_value = 0.0;
};

class QLearner : public Learner {
 public:
  QLearner(QLearnerOptions options, std::uint64_t seed) : options_(options), rng_(seed) {}
  std::size_t choose(const std::string& state, const std::vector<std::string>& actions) override;
  void learn(const std::string& state, const std::string& action, double reward,
             const std::string& next, const std::vector<std::string>& next_actions,
             bool terminal) override;
  std::size_t tableSize() const override;
  void describe(std::ostream& out) const override;

  double value(const std::string& state, const std::string& action) const;

 private:
  QLearnerOptions options_;
  std::mt19937_64 rng_;
  // Ordered, so that describe() and a run's choices do not depend on hashing.
  std::map<std::string, std::map<std::string, double>> q_;
};

}  // namespace fetchworld::agent
