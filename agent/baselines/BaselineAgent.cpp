#include "agent/baselines/BaselineAgent.h"

#include "agent/actions/ActionCommand.h"
#include "agent/baselines/QLearner.h"
#include "agent/baselines/RandomLearner.h"
#include "common/Commands.h"
#include "common/Log.h"

namespace fetchworld::agent {
namespace {
// A target that moved this far since the goto was aimed is aimed at again.
constexpr double kReaimDistance = 0.5;

std::unique_ptr<Learner> makeLearner(const BaselineConfig& config, std::uint64_t seed) {
  if (config.learner == BaselineConfig::Learner::kQLearning) {
    return std::make_unique<QLearner>(config.q_learning, seed);
  }
  return std::make_unique<RandomLearner>(seed);
}
}  // namespace

BaselineAgent::BaselineAgent(BaselineConfig config, std::uint64_t seed)
    : config_(std::move(config)),
      rng_(seed ^ 0x9e3779b97f4a7c15ull),
      objects_(config_.agent.prototypes),
      states_(config_.agent.predicates, config_.word_memory),
      learner_(makeLearner(config_, seed)) {}

std::vector<BaselineAgent::Choice> BaselineAgent::applicable() const {
  std::vector<Choice> out;
  for (const auto& action : config_.agent.actions.all()) {
    switch (action.argument) {
      case ActionDefinition::Argument::kNone:
        out.push_back({action.name, &action, nullptr});
        break;
      case ActionDefinition::Argument::kHeld:
        if (const auto* held = objects_.held()) {
          out.push_back({action.name + " " + held->name, &action, held});
        }
        break;
      case ActionDefinition::Argument::kObject:
        for (const auto& o : objects_.objects()) {
          out.push_back({action.name + " " + o.name, &action, &o});
        }
        break;
    }
  }
  return out;
}

std::vector<std::string> BaselineAgent::keys(const std::vector<Choice>& choices) const {
  std::vector<std::string> out;
  out.reserve(choices.size());
  for (const auto& c : choices) out.push_back(c.key);
  return out;
}

std::optional<wire::Command> BaselineAgent::commandFor(const Choice& choice) {
  return actionCommand(*choice.action,
                       choice.object ? choice.object->position : Eigen::Vector3d::Zero(), rng_);
}

std::optional<wire::Command> BaselineAgent::onPercept(const wire::Percept& p) {
  const double now = p.time();
  objects_.update(p);
  for (const auto& r : p.rewards()) reward_ += r.value();
  for (const auto& s : p.statuses()) {
    if (running_ && s.request_id() == running_->request_id && s.state() != wire::ACTION_STARTED) {
      running_.reset();
    }
  }
  if (p.episode_reset()) {
    ++episodes_;
    if (last_) learner_->learn(last_->state, last_->action, reward_, "", {}, true);
    last_.reset();
    reward_ = 0;
    running_.reset();
    states_.forgetWord();
  }
  states_.hear(p);
  if (running_ && now - running_->started > config_.action_timeout) running_.reset();
  if (running_) {
    if (running_->object.empty() || running_->request_id == 0) return std::nullopt;
    const PerceivedObject* target = objects_.find(running_->object);
    if (!target || (target->position - running_->aimed_at).norm() <= kReaimDistance) {
      return std::nullopt;
    }
    running_->aimed_at = target->position;
    running_->request_id = 0;  // the re-aimed goto's, once sent
    const CommandInfo* go = findCommand("goto");
    return go ? makeCommand(*go, target->position, 0) : std::nullopt;
  }
  if (now - last_decision_time_ < config_.decision_period) return std::nullopt;
  const std::string state = states_.observe(p, objects_);
  const std::vector<Choice> choices = applicable();
  if (choices.empty()) return std::nullopt;
  const std::vector<std::string> names = keys(choices);
  if (last_) learner_->learn(last_->state, last_->action, reward_, state, names, false);
  const Choice& choice = choices[learner_->choose(state, names)];
  FW_LOG(kDebug, "baseline") << "t=" << now << " [" << state << "] " << choice.key
                             << " (reward before: " << reward_ << ")";
  last_ = Decision{state, choice.key};
  reward_ = 0;
  last_decision_time_ = now;
  ++decisions_;
  auto command = commandFor(choice);
  if (!command) return std::nullopt;
  Running running;
  running.started = now;
  if (choice.action->command == "goto" && choice.object) {
    running.object = choice.object->name;
    running.aimed_at = choice.object->position;
  }
  running_ = running;
  return command;
}

void BaselineAgent::sent(std::uint64_t request_id) {
  if (running_ && running_->request_id == 0) running_->request_id = request_id;
}

void BaselineAgent::rejected(std::uint64_t request_id) {
  if (running_ && running_->request_id == request_id) running_.reset();
}

}  // namespace fetchworld::agent
