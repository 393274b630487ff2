#pragma once
// What holds now, as the parts of the mind take it: the open states of the
// miner's context predicates and the words heard a moment ago; and which of
// those predicates are cues (marks of a case, such as a word heard) rather
// than states the agent learns to bring about.

#include <string>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/events/EventStore.h"
#include "agent/mining/MinerOptions.h"

namespace fetchworld::agent {

class Present {
 public:
  // `instant_memory`: seconds an instant (a word heard) stays a fact.
  Present(const AtomSpace& space, const EventStore& events, const MinerOptions& miner,
          double instant_memory);
  // The goal and what to avoid are not facts of the present however recent.
  void setOutcomes(Handle goal, Handle avoid);

  // Whether `atom`'s predicate may be in the miner's antecedents (all may, when none are named).
  bool isContextPredicate(Handle atom) const;
  // Of a context predicate that is neither a target nor an action of the miner's.
  bool isCue(Handle atom) const;
  // An instantaneous event of a context predicate within instant_memory seconds.
  bool recentInstant(const Event& e, double now) const;
  // The open states of the context predicates and recent instants, less
  // those of `action_predicate`: where the agent is now, for its tries.
  std::vector<Handle> tryContext(double now, const std::string& action_predicate) const;
  // Of `facts`, those the agent does not learn to bring about (of context
  // predicates that are none of the miner's targets), sorted.
  std::vector<Handle> given(const std::vector<Handle>& facts) const;

 private:
  const AtomSpace& space_;
  const EventStore& events_;
  const MinerOptions& miner_;
  double instant_memory_;
  Handle goal_, avoid_;
};

}  // namespace fetchworld::agent
