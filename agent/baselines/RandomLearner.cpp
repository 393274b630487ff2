#include "agent/baselines/RandomLearner.h"

#include <cassert>
#include <ostream>

namespace fetchworld::agent {

std::size_t RandomLearner::choose(const std::string&, const std::vector<std::string>& actions) {
  assert(!actions.empty());
  return std::uniform_int_distribution<std::size_t>(0, actions.size() - 1)(rng_);
}

void RandomLearner::describe(std::ostream& out) const {
  out << "A random learner: it chooses uniformly and learns nothing.\n";
}

}  // namespace fetchworld::agent
