#pragma once
// Variations on knowledge, for the planner: an implication that disappointed
// with another object in one's place (PlanVariation), and knowledge learned
// under other words carried to the words heard now by an analogy
// (pln/Analogy.h). It proves each variation's antecedent and returns the plan
// to it; following one is the caller's. It keeps what was tried, what came
// of it, and what could not be planned.

#include <deque>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "agent/actions/ActionVocabulary.h"
#include "agent/atoms/AtomSpace.h"
#include "agent/control/AgentConfig.h"
#include "agent/control/Expectations.h"
#include "agent/control/PlanVariation.h"
#include "agent/control/Present.h"
#include "agent/pln/Analogy.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/ImplicationIndex.h"
#include "agent/pln/ProofTree.h"
#include "agent/pln/Schematizer.h"

namespace fetchworld::agent {

// A variation that can be planned now: the plan to the varied antecedent.
struct VariedPlan {
  PlanVariation::Variant variant;
  Handle implication;
  pln::Schema schema;
  pln::ProofTree proof;
};

class Variations {
 public:
  // The parts it reads are the caller's, and outlive it.
  struct Reads {
    AtomSpace& space;
    pln::ImplicationIndex& index;
    const ActionVocabulary& actions;
    const Present& present;
    const Expectations& expectations;
  };
  Variations(VariationOptions options, Reads reads, std::uint64_t seed);
  void setGoal(Handle goal) { goal_ = goal; }

  // The first variation on `implication` that has a plan now, least tried first.
  std::optional<VariedPlan> vary(Handle implication, const pln::ChainerOptions& options,
                                 const std::vector<Handle>& at_hand);
  // The strongest implication to the goal whose cues do not all hold now
  // (`facts`) and which an analogy renames into cues that do, as a variation
  // on it; least tried first, each at most `tries` times.
  std::optional<VariedPlan> analogize(const pln::ChainerOptions& options, double now,
                                      const std::vector<Handle>& facts,
                                      const std::vector<Handle>& at_hand);
  // A variation carried by an analogy that brought the goal under `given`, if
  // one has not failed since.
  std::optional<VariedPlan> confirmedAnalogy(const pln::ChainerOptions& options,
                                             const std::vector<Handle>& given);
  // The variation on `implication` that brought the goal under `given`, if it can be planned now.
  std::optional<VariedPlan> confirmed(Handle implication, const pln::ChainerOptions& options,
                                      const std::vector<Handle>& given);

  // Whether to follow a variation rather than the weak plan, at `chance`.
  bool drawFollow();
  void tried(const FollowedVariation& v, double weight);
  void outcome(const FollowedVariation& v, bool brought);

  // Implications to the goal with a truth value, in the order they were learned.
  std::vector<Handle> goalImplications();
  const std::vector<pln::AnalogyFinder::Analogy>& analogies() const { return analogies_.found(); }
  const std::map<PlanVariation::Key, double>& triesOfAll() const { return variation_.all(); }

 private:
  struct Candidate {
    Handle implication;
    double strength;
    const pln::AnalogyFinder::Analogy* analogy;
    double tries;
  };
  // The plan to `variant`'s antecedent, if it has one now through actions this body has.
  std::optional<VariedPlan> planned(Handle implication, const PlanVariation::Variant& variant,
                                    const pln::ChainerOptions& options);
  // Every (implication, analogy) that carries knowledge to the cues that hold now.
  std::vector<Candidate> candidates(const std::vector<Handle>& cues,
                                    const std::vector<Handle>& at_hand, double evidence_prior);

  VariationOptions options_;
  Reads reads_;
  // Its own draws, so that where no variation is followed the agent acts as it would without.
  std::mt19937_64 rng_;
  Handle goal_;
  PlanVariation variation_;
  pln::AnalogyFinder analogies_;
  std::deque<pln::AnalogyFinder::Analogy> exclusive_;  // mutual exclusivity's (stable addresses)
  std::map<PlanVariation::Key, double> unplannable_;   // variations whose proof failed, and when
  std::vector<Handle> goal_links_;  // every PredictiveImplication to the goal, with a value or not
  std::size_t goal_links_seen_ = 0;
};

}  // namespace fetchworld::agent
