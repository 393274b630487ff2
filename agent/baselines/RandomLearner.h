#pragma once
// The floor of any comparison: every choice uniformly at random, nothing learned.

#include <cstdint>
#include <random>

#include "agent/baselines/Learner.h"

namespace fetchworld::agent {

class RandomLearner : public Learner {
 public:
  explicit RandomLearner(std::uint64_t seed) : rng_(seed) {}
  std::size_t choose(const std::string& state, const std::vector<std::string>& actions) override;
  void learn(const std::string&, const std::string&, double, const std::string&,
             const std::vector<std::string>&, bool) override {}
  std::size_t tableSize() const override { return 0; }
  void describe(std::ostream& out) const override;

 private:
  std::mt19937_64 rng_;
};

}  // namespace fetchworld::agent
