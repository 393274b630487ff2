#pragma once
// The agent's per-frame loop: perception, the event timeline and the miner on
// every percept; then, when due, backward chaining to the goal,
// schematization and schema execution; otherwise exploration. It holds no
// knowledge of any game: objects, predicates and actions come from perception
// and the data files, everything else from experience.

#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/control/AgentConfig.h"
#include "agent/control/PlanVariation.h"
#include "agent/control/TryCounts.h"
#include "agent/events/EventStore.h"
#include "agent/mining/SchematicMiner.h"
#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/ObjectSearch.h"
#include "agent/perception/PerceptualPredicates.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/ImplicationIndex.h"
#include "agent/pln/KindAbstraction.h"
#include "agent/pln/Overlay.h"
#include "agent/pln/ProofTree.h"
#include "agent/pln/Schematizer.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

// A command to send, and the action it is, (ExecutionLink (GroundedSchemaNode a) X).
struct Intent {
  wire::Command command;
  Handle execution;
  bool continues = false;  // re-aims the running action rather than starting another
};

class AgentMind {
 public:
  AgentMind(AgentConfig config, std::uint64_t seed);

  // Adds knowledge from an Atomese file (a saved AtomSpace).
  void load(const std::string& path);
  // Writes what was learned as Atomese (atomically): the AtomSpace as it is,
  // which holds no momentary facts (those live in the planner's Overlay).
  void save(const std::string& path);
  AtomSpace& space() { return space_; }
  const AtomSpace& space() const { return space_; }

  // One percept frame; the command to send now, if any.
  std::optional<Intent> onPercept(const wire::Percept& percept);
  // The command of `intent` went out under `request_id`.
  void sent(std::uint64_t request_id, const Intent& intent, double time);
  // The server refused it: the running step failed; a plan's step on an
  // object that was out of reach is first preceded by a goto to the object.
  void rejected(std::uint64_t request_id, double time,
                wire::RejectCode code = wire::REJECT_UNSPECIFIED);

  bool following() const { return !plan_.steps.empty(); }
  const pln::Schema& plan() const { return plan_; }
  const pln::Schema& lastPlan() const { return last_plan_; }
  // Learned implications with truth values, the current plan and the last
  // plan's inference trajectory, as text; the trajectory also as DOT.
  void explain(std::ostream& text, std::ostream* dot = nullptr) const;
  // What it plans, why, what it believes most and attends to, for those who
  // watch (wire::Mind): the same knowledge as explain(), in brief.
  wire::Mind publicMind() const;

 private:
  std::optional<Intent> next(double now);
  // (ExecutionLink (GroundedSchemaNode action) (ConceptNode argument)...)
  Handle executionLink(const std::string& action, const std::vector<std::string>& arguments);
  std::optional<Intent> intentFor(const ActionDefinition& action, const PerceivedObject* object);
  std::optional<Intent> explore(double now);
  // The running goto, on to another point (its target moved, or is searched for).
  std::optional<Intent> gotoOn(const Eigen::Vector3d& point);
  // What a status of the running goto means for its search: go on to the
  // next place, fail (nowhere left to look), or nothing (as usual).
  struct SearchStep {
    std::optional<Intent> leg;
    bool not_found = false;
  };
  SearchStep searchOn(const wire::ActionStatus& status);
  // One random applicable action, aimed as exploration aims.
  std::optional<Intent> exploratoryIntent(const std::vector<const ActionDefinition*>& applicable,
                                          const std::vector<const PerceivedObject*>& candidates,
                                          double now);
  void planIfDue(double now);
  void adopt(pln::Schema schema, pln::ProofTree proof, double now);
  // The best plan of the last planning when it fell short of min_strength
  // (or, with no proof at all, none, with a variation carried by an analogy).
  struct WeakPlan {
    pln::Schema schema;
    pln::ProofTree proof;
    // When its implication has disappointed: a variation on it that can be
    // planned now (the plan to the varied antecedent), to follow instead at
    // variation_chance.
    struct Varied {
      PlanVariation::Variant variant;
      Handle implication;
      pln::Schema schema;
      pln::ProofTree proof;
    };
    std::optional<Varied> varied;  // (with no schema: no proof, only this)
    double chance = 0;             // of being followed, at each action slot
  };
  std::optional<WeakPlan> weak_plan_;
  PlanVariation variation_;
  // The first variation on `implication` that has a plan now, least tried first.
  std::optional<WeakPlan::Varied> vary(Handle implication, const pln::ChainerOptions& options);
  // The plan to `variant`'s antecedent, if it has one now through actions this body has.
  std::optional<WeakPlan::Varied> variedPlan(Handle implication,
                                             const PlanVariation::Variant& variant,
                                             const pln::ChainerOptions& options);
  void followVariation(WeakPlan::Varied varied, double now);
  // Knowledge learned under other words, carried to the words heard now by an
  // analogy (pln/Analogy.h): the strongest implication to the goal whose cues
  // do not all hold now and which an analogy renames into cues that do, as a
  // variation on it; least tried first, each at most variation_tries times.
  std::optional<WeakPlan::Varied> analogize(const pln::ChainerOptions& options, double now);
  // Such variations whose proof failed, and when.
  std::map<PlanVariation::Key, double> unplannable_;
  // Follows such a variation that brought the goal under the words heard now,
  // if there is one that has not failed since; whether it did.
  bool followConfirmedAnalogy(const pln::ChainerOptions& options, double now);
  pln::AnalogyFinder analogies_;
  // Implications to the goal with a truth value, in the order they were learned.
  std::vector<Handle> goalImplications();
  std::vector<Handle> goal_links_;  // every PredictiveImplication to the goal, with a value or not
  std::size_t goal_links_seen_ = 0;
  // An atom that marks a case rather than being brought about: of a context
  // predicate that is neither a target nor an action of the miner's (a word heard).
  bool isCue(Handle atom) const;
  // The variation being followed, on which implication: its proof is of the
  // varied antecedent, and no implication to the goal is awaited.
  struct Varying {
    Handle implication;
    PlanVariation::Variant variant;
    std::vector<Handle> given;  // givenFacts() as it was adopted
  };
  std::optional<Varying> varying_;
  // The planner's momentary context: current facts (less the distrusted, with words just heard),
  // unavailable tries and recent disappointments.
  pln::Overlay currentContext(double now);
  // An instantaneous event of a predicate the miner takes as context (a word
  // heard) within instant_memory seconds: a current fact too.
  bool recentInstant(const Event& e, double now) const;
  // Whether `atom`'s predicate may be in the miner's antecedents (all may, when none are named).
  bool isContextPredicate(Handle atom) const;
  const ActionDefinition* actionNamed(const std::string& name) const;
  // The predicate of tried actions in the agent's knowledge (the paper's "try").
  const std::string& actionPredicate() const;

  AgentConfig config_;
  std::mt19937_64 rng_;
  // PlanVariation's own draws, so that where no variation is followed the
  // agent acts as it would without.
  std::mt19937_64 variation_rng_;
  AtomSpace space_;
  // What every planning's searches look up about the implications, kept between them.
  pln::ImplicationIndex implication_index_{space_};
  EventStore events_;
  ObjectRecognizer objects_;
  PredicateEvaluator predicates_;
  SchematicMiner miner_;
  // What is known of instances, generalised to their kinds and applied to the objects at hand.
  pln::KindAbstraction kinds_;
  Handle goal_;
  Handle avoid_;  // none when the configuration names nothing to avoid
  // Tried actions, (EvaluationLink try X), that begin the likeliest ways to
  // `avoid_` from the last planning: left out of plans and exploration.
  std::unordered_set<Handle> avoided_;
  void findAvoided(pln::ChainerOptions& options);
  // Most of the proof's strength is modus ponens' default d.
  bool restsOnDefault(const pln::ProofTree& proof, double d) const;
  bool avoided(const Intent& intent);
  std::vector<Handle> current_facts_;  // of the last planning

  pln::Schema plan_;       // what remains to do
  pln::Schema last_plan_;  // the whole plan last adopted
  pln::ProofTree last_proof_;
  double last_plan_time_ = -1e9;
  double last_action_time_ = -1e9;
  struct Running {
    std::uint64_t request_id = 0;
    std::string object;  // the goto target being followed
    Eigen::Vector3d sent_at = Eigen::Vector3d::Zero();
    bool from_plan = false;
    Handle execution;
    double started = 0;  // when the action was first sent
  };
  bool goalSince(double time) const;  // the goal came at or after `time`
  std::optional<Running> running_;
  // Actions that failed in a plan, (EvaluationLink try X), and when.
  std::vector<std::pair<Handle, double>> failed_;
  // Facts that a failed step relied on (it was tried in their context), and when.
  std::vector<std::pair<Handle, double>> distrusted_;
  void planStepFailed(Handle execution, double now);
  // After a plan's last step: the implication it rested on, and since when
  // its consequent is awaited; when it does not come, that is evidence against.
  struct Expectation {
    Handle implication;
    double since = 0;
  };
  std::optional<Expectation> expecting_;
  // A variation followed to its end awaits the goal too: whether it came
  // decides whether it is the one to follow next (PlanVariation::confirmed).
  struct VariationExpectation {
    Varying varying;
    double since = 0;
  };
  // The facts of the last planning that the agent does not learn to bring
  // about (of context predicates that are none of the miner's targets: the
  // words heard, and the try running, if one is: leaving it out was measured
  // and not kept, see CHANGELOG.md), sorted.
  std::vector<Handle> givenFacts() const;
  std::optional<VariationExpectation> expecting_variation_;
  // Each (implication, when). They stand in, for disappointment_memory
  // seconds, for the miner's own verdict on the case, which comes later.
  std::vector<std::pair<Handle, double>> disappointments_;
  std::unordered_map<Handle, double> recentDisappointments() const;
  std::unordered_map<Handle, double> disappointment_totals_;  // since start, for explain
  // When each implication followed last disappointed, and last brought the goal.
  std::unordered_map<Handle, double> last_disappointed_, last_fulfilled_;
  // It disappointed since it last brought the goal: in doubt where it was learned.
  bool inDoubt(Handle implication) const;
  void checkExpectation(double now);
  void awaitGoal(double now);
  // The implication the last plan's goal was concluded through, if any.
  Handle planImplication() const;
  static Handle implicationOf(const AtomSpace& space, const pln::ProofTree& proof);
  void disappointed(Handle implication, double now, const char* why);
  bool running_failed_ = false;
  // What the world's refusal of a try says to do first: out of reach, a goto
  // to its object; hands full, a drop of what is held. The action (by its
  // command in the configuration) and its argument; none for other refusals.
  struct Remedy {
    const ActionDefinition* action = nullptr;
    std::string object;
  };
  std::optional<Remedy> remedyFor(wire::RejectCode code, Handle execution) const;
  const ActionDefinition* actionWithCommand(const std::string& command) const;
  // The plan step that was refused and got a remedy before it, once per step.
  Handle remedied_;
  // An exploratory try that was refused, to take again after its remedy.
  struct Retry {
    Remedy remedy;
    Handle execution;       // the try, to take again
    bool remedied = false;  // the remedy has been sent
  };
  std::optional<Retry> retry_;
  // The last try retried, and when: one refused again at once (its remedy
  // did not get there) is not retried again.
  std::pair<Handle, double> last_retry_{Handle(), -1e9};
  std::optional<Intent> retryStep(double now);
  const ActionDefinition* gotoAction() const;
  // A goto's target that was not where it was believed, being looked for.
  ObjectSearch search_;
  Eigen::Vector3d self_ = Eigen::Vector3d::Zero();  // the avatar's position, latest percept
  // What was tried where, for exploration to favour the untried.
  TryCounts tries_;
  // The open states of the miner's context predicates (not the actions'): where the agent is now.
  std::vector<Handle> tryContext(double now) const;
  // The ExecutionLink of this action on these arguments if it is in the space; none otherwise.
  Handle findExecution(const std::string& action, const std::vector<std::string>& arguments) const;
  // Objects that caught attention (moved, or were where a sound came from), latest last.
  // Each with when it last did: attention fades salience_memory seconds after.
  std::vector<std::pair<std::string, double>> salient_;
  void noticed(const std::string& name, double now);
};

}  // namespace fetchworld::agent
