#pragma once
// The running step: the command sent and the status it awaits. A goto
// follows its target as it moves, and one whose target is not where it was
// believed looks for it (ObjectSearch); a refusal by the world that names a
// remedy (out of reach: a goto to the object; hands full: a drop) returns the
// remedy to take first for a plan's step, or takes an exploratory try again
// after it. Changes to the plan are the caller's.

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "agent/actions/ActionVocabulary.h"
#include "agent/actions/Intent.h"
#include "agent/atoms/AtomSpace.h"
#include "agent/control/AgentConfig.h"
#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/ObjectSearch.h"
#include "agent/perception/PerceptualPredicates.h"
#include "agent/pln/Schematizer.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

class StepExecutor {
 public:
  struct Running {
    std::uint64_t request_id = 0;
    std::string object;  // the goto target being followed
    Eigen::Vector3d sent_at = Eigen::Vector3d::Zero();
    bool from_plan = false;
    Handle execution;
    double started = 0;  // when the action was first sent
    double sent = 0;     // when its latest command was (a re-aimed goto's)
  };
  // The parts it reads are the caller's, and outlive it.
  struct Reads {
    AtomSpace& space;
    const ObjectRecognizer& objects;
    PredicateEvaluator& predicates;
    const ActionVocabulary& actions;
    std::mt19937_64& rng;
  };
  StepExecutor(ExecutionOptions options, Reads reads) : options_(options), reads_(reads) {}

  const std::optional<Running>& running() const { return running_; }
  // `intent` went out under `request_id` at `time`; a new action ends any search.
  void started(std::uint64_t request_id, const Intent& intent, double time, bool from_plan);
  // The running goto, re-aimed at its target when it moved (or came into view again).
  std::optional<Intent> followTarget();
  // Whether `status` ends or advances the running step.
  bool awaits(const wire::ActionStatus& status) const;
  // What a status of the running goto means for its search: go on to the
  // next place, fail (nowhere left to look), or nothing (as usual).
  struct SearchStep {
    std::optional<Intent> leg;
    bool not_found = false;
  };
  SearchStep searchOn(const wire::ActionStatus& status, const Eigen::Vector3d& self);
  // No status of the running step came within step_timeout of its latest command.
  bool overdue(double now) const {
    return running_ && now - running_->sent > options_.step_timeout;
  }
  // The running step ended; it is returned.
  std::optional<Running> finish();
  // Whether the running step was refused without a remedy since last asked.
  bool takeRefusal();

  // A remedy's action and its argument.
  struct Remedy {
    const ActionDefinition* action = nullptr;
    std::string object;
  };
  // The world refused the running step: the remedy to take first when it is
  // `plan`'s next step (`last_plan` the whole plan, for the steps taken),
  // once per step; an exploratory try is taken again after its remedy, at
  // remedy_chance; otherwise the step failed (takeRefusal).
  std::optional<Remedy> rejected(std::uint64_t request_id, double time, wire::RejectCode code,
                                 const pln::Schema& plan, const pln::Schema& last_plan);
  // A refused exploratory try awaits its remedy, or its second turn.
  bool retrying() const { return retry_.has_value(); }
  // The retry's next action; `explore` when it cannot be taken (or is avoided).
  std::optional<Intent> retry(const std::function<bool(const Intent&)>& avoided, bool& explore);
  // A new plan was adopted: no remedy or retry carries over.
  void planAdopted();

 private:
  std::optional<Intent> gotoOn(const Eigen::Vector3d& point);
  std::optional<Remedy> remedyFor(wire::RejectCode code, Handle execution) const;
  const ActionDefinition* gotoAction() const { return reads_.actions.withCommand("goto"); }

  ExecutionOptions options_;
  Reads reads_;
  std::optional<Running> running_;
  bool refused_ = false;
  ObjectSearch search_;  // a goto's target that was not where it was believed, being looked for
  Handle remedied_;      // the plan step that was refused and got a remedy before it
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
};

}  // namespace fetchworld::agent
