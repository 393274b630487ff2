#pragma once
// What the agent's plans promised and what came of it: after a plan's last
// step the goal is awaited, and when it does not come that is evidence
// against the implication the plan rested on (a disappointment, which stands
// in for the miner's own verdict on the case until that comes); a failed step
// blames the implications that promised something of it and leaves the
// action, or the facts it relied on, out of planning for a while. It returns
// what follows for the other parts rather than telling them.

#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/control/AgentConfig.h"
#include "agent/control/PlanVariation.h"
#include "agent/pln/ProofTree.h"

namespace fetchworld::agent {

// A variation being followed, on which implication: its proof is of the
// varied antecedent, and no implication to the goal is awaited.
struct FollowedVariation {
  Handle implication;
  PlanVariation::Variant variant;
  std::vector<Handle> given;  // the given facts as it was adopted
};

class Expectations {
 public:
  explicit Expectations(ExpectationOptions options) : options_(options) {}

  // Forgets failures and disappointments older than their memory.
  void forget(double now);
  // A plan on `implication` ran to its end: the goal is awaited from now
  // (plans that end at once, over and over, are still one wait).
  void awaitGoal(Handle implication, double now);
  void awaitVariation(const FollowedVariation& variation, double now);
  bool awaitingVariation() const { return variation_.has_value(); }

  struct Outcome {
    // A variation followed to its end, and whether the goal came.
    std::optional<std::pair<FollowedVariation, bool>> variation;
    Handle disappointed;  // the implication whose plan did not bring the goal
  };
  // `goal_since(t)`: the goal came at or after t.
  template <class GoalSince>
  Outcome check(double now, const GoalSince& goal_since);

  // A plan's step failed: the implications of `proof` that promised
  // something of `tried` are disappointed (returned); the current facts the
  // try relied on are distrusted, or else the try is left out, for failure_memory.
  std::vector<Handle> stepFailed(const AtomSpace& space, const pln::ProofTree& proof, Handle tried,
                                 const std::vector<Handle>& current_facts, double now);

  void disappointed(const AtomSpace& space, Handle implication, double now, const char* why);
  // It disappointed since it last brought the goal: in doubt where it was learned.
  bool inDoubt(Handle implication) const;
  bool everDisappointed(Handle implication) const { return totals_.count(implication) > 0; }
  bool distrusted(Handle fact) const;
  // Tries that failed in a plan lately.
  std::vector<Handle> failedTries() const;
  // Each implication's disappointments within disappointment_memory.
  std::unordered_map<Handle, double> recent() const;
  // Since start, for the report.
  const std::unordered_map<Handle, double>& totals() const { return totals_; }

 private:
  struct Awaited {
    Handle implication;
    double since = 0;
  };
  struct AwaitedVariation {
    FollowedVariation variation;
    double since = 0;
  };
  ExpectationOptions options_;
  std::optional<Awaited> plan_;
  std::optional<AwaitedVariation> variation_;
  std::vector<std::pair<Handle, double>> failed_;      // tries, (EvaluationLink try X), and when
  std::vector<std::pair<Handle, double>> distrusted_;  // facts a failed step relied on, and when
  std::vector<std::pair<Handle, double>> disappointments_;  // (implication, when)
  std::unordered_map<Handle, double> totals_;
  // When each implication followed last disappointed, and last brought the goal.
  std::unordered_map<Handle, double> last_disappointed_, last_fulfilled_;
};

template <class GoalSince>
Expectations::Outcome Expectations::check(double now, const GoalSince& goal_since) {
  Outcome out;
  const bool brought = variation_ && goal_since(variation_->since);
  if (brought || (variation_ && now - variation_->since > options_.goal_wait)) {
    out.variation = std::make_pair(variation_->variation, brought);
    variation_.reset();
  }
  if (!plan_) return out;
  if (goal_since(plan_->since)) {
    last_fulfilled_[plan_->implication] = now;
    plan_.reset();
  } else if (now - plan_->since > options_.goal_wait) {
    out.disappointed = plan_->implication;
    plan_.reset();
  }
  return out;
}

}  // namespace fetchworld::agent
