#pragma once
// The PatternMiner's own records of a pattern and of its pending
// instances, shared by its two files (PatternMiner.cpp follows patterns
// through the events; PatternEvaluation.cpp proposes and weighs them).

#include <cstdint>
#include <vector>

#include "agent/mining/PatternMiner.h"

namespace fetchworld::agent {

struct PatternMiner::Instance {
  double activation = 0;  // when the antecedent became true (its last event started)
  std::uint64_t seq = 0;  // that last event
  double end = 0;
  bool open = false;
  bool acts = false;  // the last event is one of the agent's actions
};

struct PatternMiner::Pattern : MinedPattern {
  std::vector<Instance> pending;
  bool awaiting = false;  // listed in awaiting_
  // For each context element, the known pattern without it (null: none yet),
  // looked up again only when patterns were added since (patterns_seen).
  std::vector<const Pattern*> parts;
  std::size_t patterns_seen = 0;
  bool single_case = false;       // its target is one of single_case_targets
  const Pattern* base = nullptr;  // its target's random moments (the base rate)
};

}  // namespace fetchworld::agent
