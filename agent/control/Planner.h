#pragma once
// Planning: backward chaining to the goal in the present context (what holds
// now, what failed lately, kind-level knowledge applied to the objects at
// hand), then schematization. It returns its decision (a plan to adopt, a
// variation to follow, a weak plan to try now and then, or nothing); adopting
// it is the caller's. Before each planning it finds the first actions of the
// likeliest ways to what is to be avoided, which are left out of plans and of
// exploration; and where what is avoided comes of a state of the body alone
// (walking me, after "stay"), every action known to bring that state about,
// on any object.

#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "agent/actions/ActionVocabulary.h"
#include "agent/actions/Intent.h"
#include "agent/atoms/AtomSpace.h"
#include "agent/control/AgentConfig.h"
#include "agent/control/Expectations.h"
#include "agent/control/Present.h"
#include "agent/control/Variations.h"
#include "agent/events/EventStore.h"
#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/PerceptualPredicates.h"
#include "agent/pln/ImplicationIndex.h"
#include "agent/pln/KindAbstraction.h"
#include "agent/pln/ProofTree.h"
#include "agent/pln/Schematizer.h"

namespace fetchworld::agent {

// The best plan of a planning that fell short of min_strength (or, with no
// proof at all, none, with a variation carried by an analogy).
struct WeakPlan {
  pln::Schema schema;
  pln::ProofTree proof;
  // When its implication has disappointed: a variation on it that can be
  // planned now, to follow instead at the variation's chance.
  std::optional<VariedPlan> varied;  // (with no schema: no proof, only this)
  double chance = 0;                 // of being followed, at each action slot
};

struct PlanDecision {
  enum class Kind { kNothing, kAdopt, kFollowVariation, kWeak };
  Kind kind = Kind::kNothing;
  pln::Schema schema;  // kAdopt
  pln::ProofTree proof;
  std::optional<VariedPlan> varied;  // kFollowVariation
  std::optional<WeakPlan> weak;      // kWeak
};

class Planner {
 public:
  // The parts it reads are the caller's, and outlive it.
  struct Reads {
    AtomSpace& space;
    pln::ImplicationIndex& index;
    const EventStore& events;
    const ObjectRecognizer& objects;
    PredicateEvaluator& predicates;
    pln::KindAbstraction& kinds;
    const ActionVocabulary& actions;
    const Present& present;
    const Expectations& expectations;
    Variations& variations;
  };
  Planner(PlanningOptions options, Reads reads, std::string action_predicate);
  void setOutcomes(Handle goal, Handle avoid);

  // Whether a planning is due at `now` (one each period).
  bool due(double now) const { return now - last_plan_time_ >= options_.period; }
  PlanDecision plan(double now);

  // The facts of the last planning.
  const std::vector<Handle>& currentFacts() const { return current_facts_; }
  // Of those, the ones the agent does not learn to bring about, sorted.
  std::vector<Handle> givenFacts() const { return reads_.present.given(current_facts_); }
  // Whether the action `execution` begins one of the likeliest ways to what is to be avoided.
  bool avoids(Handle execution);
  const std::string& actionPredicate() const { return action_predicate_; }

 private:
  pln::ChainerOptions chainerOptions(double now);
  // What holds now (less the distrusted, with words just heard), unavailable
  // tries, recent disappointments, and kind-level knowledge for the objects at hand.
  pln::Overlay currentContext(double now);
  void findAvoided(pln::ChainerOptions& options);
  // Whether `h` is a state of the agent's body alone: moving(me), not near(me, X).
  bool bodyState(Handle h) const;
  void findBodyAvoided(pln::ChainerOptions& options);
  void avoidOnAnything(const std::string& action, pln::ChainerOptions& options);
  // A proof of the goal that falls short: tried now and then, or varied.
  PlanDecision weak(pln::Schema schema, pln::ProofTree proof, const pln::ChainerOptions& options,
                    double now);
  std::vector<Handle> atHand();
  bool canDo(const pln::Schema& schema) const;

  PlanningOptions options_;
  Reads reads_;
  std::string action_predicate_;
  Handle goal_, avoid_;
  double last_plan_time_ = -1e9;
  std::vector<Handle> current_facts_;
  // Tried actions, (EvaluationLink try X), that begin the likeliest ways to
  // `avoid_` from the last planning: left out of plans and exploration.
  std::unordered_set<Handle> avoided_;
  // Actions avoided on any object: their way to `avoid_` is through the body alone.
  std::unordered_set<std::string> avoided_actions_;
};

// The implication a proof of the goal was concluded through, if any.
Handle implicationOf(const AtomSpace& space, const pln::ProofTree& proof);

}  // namespace fetchworld::agent
