#include "agent/control/StepExecutor.h"

#include <algorithm>
#include <cassert>

#include "agent/actions/ActionCommand.h"
#include "common/Log.h"
#include "common/WireGeometry.h"

namespace fetchworld::agent {
namespace {

constexpr double kReaimDistance = 0.5;  // m the target moves before a goto is re-aimed
constexpr double kRetryAgain = 10;      // s: a try refused again within this is not retried

}  // namespace

void StepExecutor::started(std::uint64_t request_id, const Intent& intent, double time,
                           bool from_plan) {
  Running r;
  const bool continues = intent.continues && running_;
  if (!continues) search_.end();
  r.from_plan = from_plan;
  r.request_id = request_id;
  r.execution = intent.execution;
  r.started = continues ? running_->started : time;
  r.sent = time;
  // Every accepted action reports done or failed, at once or later: wait for it.
  const auto& exec = reads_.space.outgoing(intent.execution);
  if (intent.command.has_goto_() && exec.size() > 1) {
    r.object = reads_.space.name(exec[1]);
    r.sent_at = toEigen(intent.command.goto_().target());
  }
  running_ = r;
}

std::optional<Intent> StepExecutor::followTarget() {
  // A goto follows its moving target; one searched for, once it is in view again.
  if (!running_ || running_->object.empty()) return std::nullopt;
  const PerceivedObject* target = reads_.objects.find(running_->object);
  if (!target) return std::nullopt;
  if (search_.searching(target->name)) {
    if (!target->visible) return std::nullopt;
    search_.end();
  }
  if ((target->position - running_->sent_at).norm() > kReaimDistance) {
    return gotoOn(target->position);
  }
  return std::nullopt;
}

bool StepExecutor::awaits(const wire::ActionStatus& s) const {
  return running_ && s.request_id() == running_->request_id && s.state() != wire::ACTION_STARTED;
}

std::optional<Intent> StepExecutor::gotoOn(const Eigen::Vector3d& point) {
  assert(running_);
  const ActionDefinition* go = gotoAction();
  if (!go) return std::nullopt;
  auto command = actionCommand(*go, point, reads_.rng);
  if (!command) return std::nullopt;
  Intent intent;
  intent.command = std::move(*command);
  intent.execution = running_->execution;
  intent.continues = true;
  return intent;
}

StepExecutor::SearchStep StepExecutor::searchOn(const wire::ActionStatus& status,
                                                const Eigen::Vector3d& self) {
  const ObjectRecognizer& objects = reads_.objects;
  const PerceivedObject* target =
      running_->object.empty() ? nullptr : objects.find(running_->object);
  if (!target || target == objects.held()) return {};
  const bool searching = search_.searching(target->name);
  // A goto that failed on its own way fails as before; a search's leg that
  // was blocked goes on to the next place.
  if (status.state() != wire::ACTION_DONE && !searching) return {};
  if (target->visible) {
    if (!searching) return {};
    search_.end();
    return {gotoOn(target->position), false};
  }
  const auto point = search_.next(*target, objects.objects(), objects.held(), self);
  if (!point) return {std::nullopt, true};
  FW_LOG(kDebug, "agent") << "t=" << status.time() << " looking for " << target->name << " behind "
                          << search_.hider() << " at " << point->transpose();
  return {gotoOn(*point), false};
}

std::optional<StepExecutor::Running> StepExecutor::finish() {
  std::optional<Running> done = std::move(running_);
  running_.reset();
  return done;
}

bool StepExecutor::takeRefusal() {
  return std::exchange(refused_, false);
}

std::optional<StepExecutor::Remedy> StepExecutor::remedyFor(wire::RejectCode code,
                                                            Handle execution) const {
  const AtomSpace& space = reads_.space;
  const PerceivedObject* held = reads_.objects.held();
  const auto& exec = space.outgoing(execution);
  const std::string action = space.name(exec.front());
  Remedy remedy;
  if (code == wire::REJECT_OUT_OF_REACH && exec.size() == 2) {
    remedy = {gotoAction(), space.name(exec[1])};
  } else if (code == wire::REJECT_HANDS_FULL && held &&
             (exec.size() < 2 || space.name(exec[1]) != held->name)) {
    remedy = {reads_.actions.withCommand("drop"), held->name};
  }
  if (!remedy.action || remedy.action->name == action) return std::nullopt;
  return remedy;
}

std::optional<StepExecutor::Remedy> StepExecutor::rejected(std::uint64_t request_id, double time,
                                                           wire::RejectCode code,
                                                           const pln::Schema& plan,
                                                           const pln::Schema& last_plan) {
  if (!running_ || running_->request_id != request_id) return std::nullopt;
  const Handle execution = running_->execution;
  const auto remedy = remedyFor(code, execution);
  // Near is not within reach, and a mouth holds one thing: a plan's step,
  // taken to be possible from here, needs its remedy first, unless the plan
  // already took a step of the remedy's action (a second goto would take the
  // agent from where the first brought it). The try still ended without its
  // outcome, for the miner to weigh.
  const auto taken = last_plan.steps.size() - std::min(plan.steps.size(), last_plan.steps.size());
  const bool undoes =
      remedy &&
      std::any_of(last_plan.steps.begin(),
                  last_plan.steps.begin() + static_cast<std::ptrdiff_t>(taken),
                  [&](const pln::SchemaStep& s) { return s.action == remedy->action->name; });
  if (remedy && !undoes && running_->from_plan && !plan.steps.empty() &&
      plan.steps.front().execution == execution && remedied_ != execution) {
    FW_LOG(kDebug, "agent") << "t=" << time << " refused (" << wire::RejectCode_Name(code)
                            << "): " << remedy->action->name << " " << remedy->object << " first";
    remedied_ = execution;
    running_.reset();
    return remedy;
  }
  // Exploring, so is a try: what an action does to a thing is learned where
  // and when it can be done.
  const bool again = last_retry_.first == execution && time - last_retry_.second < kRetryAgain;
  if (remedy && !running_->from_plan && !retry_ && !again &&
      (options_.remedy_chance >= 1 ||
       std::uniform_real_distribution<double>(0, 1)(reads_.rng) < options_.remedy_chance)) {
    retry_ = Retry{*remedy, execution};
    last_retry_ = {execution, time};
    running_.reset();
    return std::nullopt;
  }
  refused_ = true;
  return std::nullopt;
}

std::optional<Intent> StepExecutor::retry(const std::function<bool(const Intent&)>& avoided,
                                          bool& explore) {
  assert(retry_);
  Retry& r = *retry_;
  const AtomSpace& space = reads_.space;
  const auto& exec = space.outgoing(r.execution);
  const ActionDefinition* action =
      r.remedied ? reads_.actions.named(space.name(exec.front())) : r.remedy.action;
  const std::string object_name =
      r.remedied ? (exec.size() > 1 ? space.name(exec[1]) : std::string()) : r.remedy.object;
  const PerceivedObject* object = reads_.objects.find(object_name);
  const bool last = r.remedied;
  r.remedied = true;
  std::optional<Intent> intent;
  if (action && (object || action->argument == ActionDefinition::Argument::kNone)) {
    intent = intentFor(*action, object, reads_.space, reads_.predicates, reads_.rng);
  }
  // What leads to what is to be avoided is not tried, on the way either.
  const bool usable = intent && !avoided(*intent);
  if (last || !usable) retry_.reset();
  explore = !usable;
  return usable ? intent : std::nullopt;
}

void StepExecutor::planAdopted() {
  remedied_ = Handle();
  retry_.reset();
}

}  // namespace fetchworld::agent
