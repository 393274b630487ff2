#pragma once
// The state a tabular learner sees, from object vision: what is held, what
// is near (by the near predicate of the agent's predicates file, measured as
// agentd's PredicateEvaluator measures it) and the word heard last, for
// word_memory seconds or until the episode ends. Its name lists them in a
// fixed order, e.g. "holding ball-1; near person-1; heard fetch".

#include <string>

#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/PerceptualPredicates.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

class StateAbstraction {
 public:
  StateAbstraction(const PredicateSet& predicates, double word_memory);

  // Every frame: the words heard, which the state remembers for word_memory seconds.
  void hear(const wire::Percept& percept);
  // The state now, when a decision is due (after hear() and the objects saw this frame).
  std::string observe(const wire::Percept& percept, const ObjectRecognizer& objects);
  // A new episode: the last word no longer holds.
  void forgetWord() { word_.clear(); }

 private:
  double near_distance_ = -1;  // no near predicate: nothing is ever near
  double word_memory_;
  std::string word_;
  double word_time_ = 0;
};

}  // namespace fetchworld::agent
