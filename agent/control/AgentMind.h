#pragma once
// The agent's per-frame loop, a coordinator of the frame's order over parts
// that own their state and their section of the configuration: perception
// (objects, attention, predicates), the event timeline and the miner on every
// percept; the expectations of the last plan; then the running step
// (StepExecutor), or, when due, a planning (Planner, with Variations) whose
// decision it adopts, or exploration (Explorer). It holds no knowledge of any
// game: objects, predicates and actions come from perception and the data
// files, everything else from experience. MindReport reads it for those who watch.

#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include "agent/actions/Intent.h"
#include "agent/atoms/AtomSpace.h"
#include "agent/control/AgentConfig.h"
#include "agent/control/Expectations.h"
#include "agent/control/Explorer.h"
#include "agent/control/Planner.h"
#include "agent/control/Present.h"
#include "agent/control/StepExecutor.h"
#include "agent/control/Variations.h"
#include "agent/events/EventStore.h"
#include "agent/mining/PatternMiner.h"
#include "agent/perception/Attention.h"
#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/PerceptualPredicates.h"
#include "agent/pln/ImplicationIndex.h"
#include "agent/pln/KindAbstraction.h"
#include "agent/pln/ProofTree.h"
#include "agent/pln/Schematizer.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

class AgentMind {
 public:
  AgentMind(AgentConfig config, std::uint64_t seed);
  AgentMind(const AgentMind&) = delete;  // its parts hold references into it
  AgentMind& operator=(const AgentMind&) = delete;

  // Adds knowledge from an Atomese file (a saved AtomSpace).
  void load(const std::string& path);
  // Writes what was learned as Atomese (atomically): the AtomSpace as it is,
  // which holds no momentary facts (those live in the planner's Overlay).
  void save(const std::string& path);

  // One percept frame; the command to send now, if any.
  std::optional<Intent> onPercept(const wire::Percept& percept);
  // The command of `intent` went out under `request_id`.
  void sent(std::uint64_t request_id, const Intent& intent, double time);
  // The server refused it: the running step failed; a plan's step on an
  // object that was out of reach is first preceded by a goto to the object.
  void rejected(std::uint64_t request_id, double time,
                wire::RejectCode code = wire::REJECT_UNSPECIFIED);

  // Read-only, for MindReport and tests.
  const AtomSpace& space() const { return space_; }
  AtomSpace& space() { return space_; }
  bool following() const { return !plan_.steps.empty(); }
  const pln::Schema& plan() const { return plan_; }           // what remains to do
  const pln::Schema& lastPlan() const { return last_plan_; }  // the whole plan last adopted
  const pln::ProofTree& lastProof() const { return last_proof_; }
  const std::optional<WeakPlan>& weakPlan() const { return weak_plan_; }
  // The implication the last plan's goal was concluded through, if any.
  Handle planImplication() const;
  Handle goal() const { return goal_; }
  const pln::KindAbstraction& kinds() const { return kinds_; }
  const Expectations& expectations() const { return expectations_; }
  const Variations& variations() const { return variations_; }
  const PatternMiner& miner() const { return miner_; }
  const Attention& attention() const { return attention_; }
  const EventStore& events() const { return events_; }

 private:
  std::optional<Intent> next(double now);
  std::optional<Intent> planStep(double now);
  std::optional<Intent> retryStep(double now);
  // The statuses of the running step in `percept`: whether it ended, and a
  // search's next leg if it goes on.
  bool finishSteps(const wire::Percept& percept, std::optional<Intent>& search_leg);
  void apply(PlanDecision decision, double now);
  void adopt(pln::Schema schema, pln::ProofTree proof, double now);
  void followVariation(VariedPlan varied, double now);
  void planStepFailed(Handle execution, double now);
  void awaitGoal(double now);
  void checkExpectations(double now);
  void disappointed(Handle implication, double now, const char* why);
  bool goalSince(double time) const;  // the goal came at or after `time`
  bool avoided(const Intent& intent) { return planner_.avoids(intent.execution); }

  AgentConfig config_;
  std::mt19937_64 rng_;
  AtomSpace space_;
  // What every planning's searches look up about the implications, kept between them.
  pln::ImplicationIndex implication_index_{space_};
  EventStore events_;
  ObjectRecognizer objects_;
  PredicateEvaluator predicates_;
  PatternMiner miner_;
  // What is known of instances, generalised to their kinds and applied to the objects at hand.
  pln::KindAbstraction kinds_;
  Attention attention_;
  Present present_;
  Expectations expectations_;
  Variations variations_;
  Planner planner_;
  Explorer explorer_;
  StepExecutor executor_;
  Handle goal_;
  Handle avoid_;  // none when the configuration names nothing to avoid
  Eigen::Vector3d self_ = Eigen::Vector3d::Zero();  // the avatar's position, latest percept

  pln::Schema plan_;
  pln::Schema last_plan_;
  pln::ProofTree last_proof_;
  std::optional<WeakPlan> weak_plan_;
  std::optional<FollowedVariation> varying_;  // the variation being followed
};

}  // namespace fetchworld::agent
