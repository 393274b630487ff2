#pragma once
// How often each action was tried in each context: the states (of the
// predicates the miner takes as context) that held as it began. Exploration
// can weigh each object by (1 + tries here)^-e (AgentConfig's novelty), so
// what was tried least where the agent is now gets its turn: a target that
// neither moves nor speaks, or a reversal's new place to drop.

#include <map>
#include <utility>
#include <vector>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent {

class TryCounts {
 public:
  // The context's atoms, in any order.
  void tried(std::vector<Handle> context, Handle execution);
  double count(std::vector<Handle> context, Handle execution) const;
  // (1 + count)^-exponent.
  double novelty(std::vector<Handle> context, Handle execution, double exponent) const;

 private:
  std::map<std::pair<std::vector<Handle>, Handle>, double> counts_;
};

}  // namespace fetchworld::agent
