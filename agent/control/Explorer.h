#pragma once
// Exploration: with no plan to follow, every action_period a random action
// of the body's that applies now, aimed at what caught attention (at
// `salience`) or else at an object drawn uniformly, or, with `novelty`, by
// how little it was tried where the agent is now. What leads to what is to
// be avoided is not tried.

#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "agent/actions/ActionVocabulary.h"
#include "agent/actions/Intent.h"
#include "agent/atoms/AtomSpace.h"
#include "agent/control/AgentConfig.h"
#include "agent/control/Present.h"
#include "agent/control/TryCounts.h"
#include "agent/perception/Attention.h"
#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/PerceptualPredicates.h"

namespace fetchworld::agent {

class Explorer {
 public:
  // The parts it reads are the caller's, and outlive it.
  struct Reads {
    AtomSpace& space;
    const ObjectRecognizer& objects;
    PredicateEvaluator& predicates;
    const Attention& attention;
    const ActionVocabulary& actions;
    const Present& present;
    std::mt19937_64& rng;
  };
  Explorer(ExplorationOptions options, Reads reads, std::string action_predicate);

  // An action slot is due: action_period since the last action.
  bool due(double now) const { return now - last_action_time_ >= options_.action_period; }
  // An exploratory action now, if one is due and applies; `avoided` rules some out.
  std::optional<Intent> explore(double now, const std::function<bool(const Intent&)>& avoided);
  // An action went out at `time` (`started`: a new one, not a re-aimed one).
  void acted(double time, Handle execution, bool started);

 private:
  // One random applicable action, aimed as exploration aims.
  std::optional<Intent> draw(const std::vector<const ActionDefinition*>& applicable,
                             const std::vector<const PerceivedObject*>& candidates, double now);
  const PerceivedObject* salientObject(double now) const;

  ExplorationOptions options_;
  Reads reads_;
  std::string action_predicate_;
  double last_action_time_ = -1e9;
  TryCounts tries_;  // what was tried where, for exploration to favour the untried
};

}  // namespace fetchworld::agent
