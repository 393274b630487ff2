#pragma once
// The momentary context of one search, kept apart from the learned knowledge
// (as OpenCog would put it in a child AtomSpace): what holds now, which tried
// actions failed just now, and which implications were followed and
// disappointed lately. The chainer reads a fact's truth value here first and
// in the AtomSpace otherwise; the AtomSpace itself is never written with
// momentary truth, so that it can be saved as it is.

#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent::pln {

struct Overlay {
  // What holds now, with the truth value perception gives it. A fact the
  // agent distrusts (a failed step relied on it) is left out, so that a plan
  // brings it about anew.
  std::unordered_map<Handle, TruthValue> facts;
  // Tried actions, (EvaluationLink try X), that no proof may use.
  std::unordered_set<Handle> unavailable;
  // Implications followed without their consequent coming, and how often:
  // failed observations revised into the implication's truth value.
  std::unordered_map<Handle, double> disappointments;

  // Kind-level knowledge applied to the instances at hand: for each ground
  // implication so derived (its truth value is in `facts`), the kind-level
  // implication with its truth value and the InheritanceLinks of the bound
  // instances, which the proof shows as its premises.
  struct Instantiation {
    Handle kind_level;
    TruthValue kind_tv;
    std::vector<Handle> instances;  // the instance implications it generalises
    std::vector<Handle> memberships;
  };
  std::unordered_map<Handle, Instantiation> instantiations;

  // The truth value of `h` in this context: the overlay's fact, else the space's.
  const TruthValue& truthValue(const AtomSpace& space, Handle h) const {
    if (facts.empty()) return space.truthValue(h);
    if (auto it = facts.find(h); it != facts.end()) return it->second;
    return space.truthValue(h);
  }
};

}  // namespace fetchworld::agent::pln
