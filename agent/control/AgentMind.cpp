#include "agent/control/AgentMind.h"

#include "agent/atoms/Atomese.h"
#include "agent/pln/TrajectoryPrinter.h"
#include "common/Log.h"
#include "common/WireGeometry.h"

namespace fetchworld::agent {
namespace {

// The predicate of tried actions in the agent's knowledge (the paper's "try").
std::string actionPredicateOf(const PredicateSet& predicates) {
  const auto* d = predicates.bySource(PredicateSource::kActionRunning);
  return d ? d->name : pln::ChainerOptions{}.action_predicate;
}

}  // namespace

AgentMind::AgentMind(AgentConfig config, std::uint64_t seed)
    : config_(std::move(config)),
      rng_(seed),
      objects_(config_.body.prototypes),
      predicates_(config_.body.predicates, space_, events_),
      miner_(space_, events_, config_.miner),
      kinds_(config_.body.prototypes.kinds(), config_.kinds),
      present_(space_, events_, config_.miner, config_.planning.instant_memory),
      expectations_(config_.expectation),
      variations_(config_.variation,
                  {space_, implication_index_, config_.body.actions, present_, expectations_},
                  seed ^ 0x9e3779b97f4a7c15ULL),
      planner_(config_.planning,
               {space_, implication_index_, events_, objects_, predicates_, kinds_,
                config_.body.actions, present_, expectations_, variations_},
               actionPredicateOf(config_.body.predicates)),
      explorer_(config_.exploration,
                {space_, objects_, predicates_, attention_, config_.body.actions, present_, rng_},
                actionPredicateOf(config_.body.predicates)),
      executor_(config_.execution, {space_, objects_, predicates_, config_.body.actions, rng_}) {
  loadAtomeseFile(space_, config_.axioms_path);
  objects_.setNameTaken([this](const std::string& name) {
    const Handle node = space_.findNode(AtomType::kConceptNode, name);
    return node && kinds_.kindOf(space_, node);
  });
  addKindProperties(space_, config_.body.prototypes);
  // (A mistake in them names the configuration's file and field.)
  const std::string in = config_.source.empty() ? "" : config_.source + ": ";
  goal_ = readAtomese(space_, config_.goal, in + "goal").at(0);
  if (!config_.avoid.empty()) avoid_ = readAtomese(space_, config_.avoid, in + "avoid").at(0);
  present_.setOutcomes(goal_, avoid_);
  planner_.setOutcomes(goal_, avoid_);
  variations_.setGoal(goal_);
}

void AgentMind::load(const std::string& path) {
  loadAtomeseFile(space_, path);
}

void AgentMind::save(const std::string& path) {
  saveAtomeseFile(space_, path);
}

std::optional<Intent> AgentMind::onPercept(const wire::Percept& p) {
  const double now = p.time();
  objects_.update(p);
  self_ = toEigen(p.self().position());
  attention_.update(p, objects_);
  if (p.episode_reset()) {
    FW_LOG(kDebug, "agent") << "t=" << now << " a new episode";
  }
  for (const auto& h : p.heard()) {
    FW_LOG(kDebug, "agent") << "t=" << now << " heard " << h.text();
  }
  predicates_.update(p, objects_);
  checkExpectations(now);
  miner_.advance(now);
  events_.forget(now);
  std::optional<Intent> search_leg;
  const bool finished = finishSteps(p, search_leg);
  if (search_leg && executor_.running()) return search_leg;
  // A reaction time of one frame: what an action brought about is perceived
  // before the next action starts, so that it is not taken for the next one's.
  if (finished) return std::nullopt;
  return next(now);
}

bool AgentMind::finishSteps(const wire::Percept& p, std::optional<Intent>& search_leg) {
  const double now = p.time();
  bool finished = false;
  for (const auto& s : p.statuses()) {
    if (!executor_.awaits(s)) continue;
    StepExecutor::SearchStep search = executor_.searchOn(s, self_);
    if (search.leg) {
      search_leg = std::move(search.leg);
      continue;
    }
    const StepExecutor::Running done = *executor_.finish();
    finished = true;
    if (s.state() == wire::ACTION_DONE && !search.not_found) {
      if (done.from_plan && !plan_.steps.empty()) {
        plan_.steps.erase(plan_.steps.begin());
        if (plan_.steps.empty()) awaitGoal(now);
      }
    } else if (done.from_plan && !p.episode_reset() && !goalSince(done.started)) {
      // (Cut short by a new episode, or by the goal itself coming, is no failure.)
      planStepFailed(done.execution, now);
    } else if (done.from_plan) {
      plan_.steps.clear();
    }
  }
  if (executor_.takeRefusal()) {
    const auto refused = executor_.finish();
    if (refused && refused->from_plan) planStepFailed(refused->execution, now);
    finished = true;
  }
  if (executor_.overdue(now)) {
    const auto lost = executor_.finish();
    FW_LOG(kWarn, "agent") << "t=" << now << " no status of "
                           << pln::shorthand(space_, lost->execution) << " (request "
                           << lost->request_id << ") within " << config_.execution.step_timeout
                           << " s: given up";
    if (lost->from_plan) planStepFailed(lost->execution, now);
    finished = true;
  }
  return finished;
}

std::optional<Intent> AgentMind::next(double now) {
  if (executor_.running()) return executor_.followTarget();
  if (plan_.steps.empty() && planner_.due(now)) {
    expectations_.forget(now);
    apply(planner_.plan(now), now);
  }
  // Exploring, sometimes try what the knowledge suggests, however weakly: what
  // was rewarded once, then random actions from where it leads.
  if (plan_.steps.empty() && weak_plan_ && explorer_.due(now) &&
      std::uniform_real_distribution<double>(0, 1)(rng_) < weak_plan_->chance) {
    auto& varied = weak_plan_->varied;
    if (varied && variations_.drawFollow()) {
      followVariation(std::move(*varied), now);
    } else if (!weak_plan_->schema.steps.empty()) {
      adopt(std::move(weak_plan_->schema), std::move(weak_plan_->proof), now);
    }
    weak_plan_.reset();
  }
  if (!plan_.steps.empty()) return planStep(now);
  const auto avoid = [this](const Intent& i) { return avoided(i); };
  auto intent = executor_.retrying() ? retryStep(now) : explorer_.explore(now, avoid);
  if (intent) {
    FW_LOG(kDebug, "agent") << "t=" << now << " explore "
                            << pln::shorthand(space_, intent->execution);
  }
  return intent;
}

std::optional<Intent> AgentMind::planStep(double now) {
  const pln::SchemaStep step = plan_.steps.front();
  const ActionDefinition* action = config_.body.actions.named(step.action);
  const PerceivedObject* object =
      step.arguments.empty() ? nullptr : objects_.find(step.arguments.front());
  auto intent = action ? intentFor(*action, object, space_, predicates_, rng_) : std::nullopt;
  if (!intent) {
    // The object is gone, or not seen yet: this step cannot be taken now.
    planStepFailed(executionLink(space_, predicates_, step.action, step.arguments), now);
    return std::nullopt;
  }
  return intent;
}

std::optional<Intent> AgentMind::retryStep(double now) {
  if (!explorer_.due(now)) return std::nullopt;
  const auto avoid = [this](const Intent& i) { return avoided(i); };
  bool explore = false;
  auto intent = executor_.retry(avoid, explore);
  if (explore) return explorer_.explore(now, avoid);
  return intent;
}

void AgentMind::apply(PlanDecision decision, double now) {
  weak_plan_.reset();
  switch (decision.kind) {
    case PlanDecision::Kind::kAdopt:
      adopt(std::move(decision.schema), std::move(decision.proof), now);
      break;
    case PlanDecision::Kind::kFollowVariation:
      followVariation(std::move(*decision.varied), now);
      break;
    case PlanDecision::Kind::kWeak:
      weak_plan_ = std::move(decision.weak);
      break;
    case PlanDecision::Kind::kNothing:
      break;
  }
}

void AgentMind::adopt(pln::Schema schema, pln::ProofTree proof, double now) {
  FW_LOG(kDebug, "agent") << "t=" << now << " plan " << proof.rootNode().tv.toString() << ": "
                          << schema.toString();
  plan_ = schema;
  executor_.planAdopted();
  varying_.reset();
  last_plan_ = std::move(schema);
  last_proof_ = std::move(proof);
}

void AgentMind::followVariation(VariedPlan varied, double now) {
  FW_LOG(kDebug, "agent") << "t=" << now << " varying "
                          << pln::shorthand(space_, varied.implication) << ": "
                          << PlanVariation::describe(space_, varied.variant);
  adopt(std::move(varied.schema), std::move(varied.proof), now);
  varying_ = FollowedVariation{varied.implication, varied.variant, planner_.givenFacts()};
}

bool AgentMind::goalSince(double time) const {
  const Event* e = events_.latest(goal_);
  return e && e->start >= time;
}

Handle AgentMind::planImplication() const {
  return varying_ ? Handle() : implicationOf(space_, last_proof_);
}

void AgentMind::disappointed(Handle implication, double now, const char* why) {
  expectations_.disappointed(space_, implication, now, why);
  kinds_.disappointed(implication);
}

void AgentMind::awaitGoal(double now) {
  // A variation followed to its end was tried; one cut short by a failed
  // step (a lift that slipped) only half, so that it gets another turn.
  if (varying_) {
    variations_.tried(*varying_, 1.0);
    expectations_.awaitVariation(*varying_, now);
    return;
  }
  if (const Handle h = planImplication()) expectations_.awaitGoal(h, now);
}

void AgentMind::checkExpectations(double now) {
  const auto outcome = expectations_.check(now, [this](double t) { return goalSince(t); });
  if (outcome.variation) {
    const auto& [v, brought] = *outcome.variation;
    FW_LOG(kDebug, "agent") << "t=" << now << " the variation "
                            << (brought ? "brought" : "did not bring")
                            << " the goal: " << PlanVariation::describe(space_, v.variant) << " in "
                            << pln::shorthand(space_, v.implication);
    variations_.outcome(v, brought);
  }
  if (outcome.disappointed)
    disappointed(outcome.disappointed, now, "the plan did not bring the goal");
}

void AgentMind::planStepFailed(Handle execution, double now) {
  plan_.steps.clear();
  if (varying_) variations_.tried(*varying_, 0.5);
  const Handle tried = predicates_.evaluation(planner_.actionPredicate(), {execution});
  const auto blamed =
      expectations_.stepFailed(space_, last_proof_, tried, planner_.currentFacts(), now);
  for (Handle h : blamed) kinds_.disappointed(h);
}

void AgentMind::sent(std::uint64_t request_id, const Intent& intent, double time) {
  const auto& running = executor_.running();
  const bool continues = intent.continues && running;
  const bool from_plan = continues ? running->from_plan : !plan_.steps.empty();
  // (What was tried where is counted before the try itself is an event.)
  explorer_.acted(time, intent.execution, !continues);
  if (continues) {
    predicates_.actionContinued(running->request_id, request_id);
  } else {
    predicates_.actionSent(request_id, intent.execution, time);
  }
  executor_.started(request_id, intent, time, from_plan);
}

void AgentMind::rejected(std::uint64_t request_id, double time, wire::RejectCode code) {
  predicates_.actionRejected(request_id, time);
  const auto remedy = executor_.rejected(request_id, time, code, plan_, last_plan_);
  if (!remedy) return;
  const std::vector<std::string> arguments = {remedy->object};
  const Handle execution = executionLink(space_, predicates_, remedy->action->name, arguments);
  // A remedy that leads to what is avoided is not taken: the step cannot be.
  if (planner_.avoids(execution)) {
    planStepFailed(plan_.steps.front().execution, time);
    return;
  }
  plan_.steps.insert(plan_.steps.begin(),
                     pln::SchemaStep{execution, remedy->action->name, arguments});
}

}  // namespace fetchworld::agent
