#include "agent/control/AgentMind.h"

#include <algorithm>
#include <cassert>
#include <deque>
#include <ostream>
#include <sstream>

#include "agent/atoms/Atomese.h"
#include "agent/control/ActionCommand.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/Formulas.h"
#include "agent/pln/TrajectoryPrinter.h"
#include "common/Log.h"
#include "common/WireGeometry.h"

namespace fetchworld::agent {
namespace {

// m/s: an object seen faster than this moves (it catches attention).
constexpr double kMovingSpeed = 0.3;

}  // namespace

AgentMind::AgentMind(AgentConfig config, std::uint64_t seed)
    : config_(std::move(config)),
      rng_(seed),
      variation_rng_(seed ^ 0x9e3779b97f4a7c15ULL),
      objects_(config_.prototypes),
      predicates_(config_.predicates, space_, events_),
      miner_(space_, events_, config_.miner),
      kinds_(config_.prototypes.kinds()) {
  loadAtomeseFile(space_, config_.axioms_path);
  objects_.setNameTaken([this](const std::string& name) {
    const Handle node = space_.findNode(AtomType::kConceptNode, name);
    return node && kinds_.kindOf(space_, node);
  });
  addKindProperties(space_, config_.prototypes);
  const auto goal = readAtomese(space_, config_.goal, "goal");
  goal_ = goal.at(0);
  if (!config_.avoid.empty()) avoid_ = readAtomese(space_, config_.avoid, "avoid").at(0);
}

void AgentMind::load(const std::string& path) {
  loadAtomeseFile(space_, path);
}

void AgentMind::save(const std::string& path) {
  saveAtomeseFile(space_, path);
}

void AgentMind::noticed(const std::string& name, double now) {
  salient_.erase(std::remove_if(salient_.begin(), salient_.end(),
                                [&](const auto& s) { return s.first == name; }),
                 salient_.end());
  salient_.emplace_back(name, now);
  if (salient_.size() > 8) salient_.erase(salient_.begin());
}

const std::string& AgentMind::actionPredicate() const {
  static const std::string fallback = pln::ChainerOptions{}.action_predicate;
  const auto* d = config_.predicates.bySource(PredicateSource::kActionRunning);
  return d ? d->name : fallback;
}

const ActionDefinition* AgentMind::actionNamed(const std::string& name) const {
  for (const auto& a : config_.actions) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

Handle AgentMind::executionLink(const std::string& action,
                                const std::vector<std::string>& arguments) {
  std::vector<Handle> out = {space_.addNode(AtomType::kGroundedSchemaNode, action)};
  for (const auto& a : arguments) out.push_back(predicates_.objectNode(a));
  return space_.addLink(AtomType::kExecutionLink, std::move(out));
}

std::optional<Intent> AgentMind::intentFor(const ActionDefinition& action,
                                           const PerceivedObject* object) {
  Intent intent;
  std::vector<std::string> arguments;
  if (action.argument != ActionDefinition::Argument::kNone) {
    if (!object) return std::nullopt;
    arguments.push_back(object->name);
  }
  intent.execution = executionLink(action.name, arguments);
  auto command = actionCommand(action, object ? object->position : Eigen::Vector3d::Zero(), rng_);
  if (!command) return std::nullopt;
  intent.command = std::move(*command);
  return intent;
}

bool AgentMind::recentInstant(const Event& e, double now) const {
  // A word heard a moment ago is still the context of what to do now.
  if (e.open || e.start != e.end || now - e.start > config_.instant_memory) return false;
  if (e.atom == goal_ || e.atom == avoid_) return false;
  return isContextPredicate(e.atom);
}

bool AgentMind::isContextPredicate(Handle atom) const {
  const auto& antecedents = config_.miner.antecedents;
  const auto& outgoing = space_.outgoing(atom);
  if (outgoing.empty()) return false;
  return antecedents.empty() || std::find(antecedents.begin(), antecedents.end(),
                                          space_.name(outgoing.front())) != antecedents.end();
}

std::vector<Handle> AgentMind::givenFacts() const {
  const auto& targets = config_.miner.targets;
  std::vector<Handle> given;
  for (Handle f : current_facts_) {
    const std::string& predicate = space_.name(space_.outgoing(f).front());
    if (isContextPredicate(f) &&
        std::find(targets.begin(), targets.end(), predicate) == targets.end()) {
      given.push_back(f);
    }
  }
  std::sort(given.begin(), given.end());
  return given;
}

pln::Overlay AgentMind::currentContext(double now) {
  // What holds now is a fact for planning: a plan need not bring it about.
  pln::Overlay context;
  current_facts_.clear();
  for (const Event& e : events_.events()) {
    const bool distrusted = std::any_of(distrusted_.begin(), distrusted_.end(),
                                        [&](const auto& d) { return d.first == e.atom; });
    if ((e.open || recentInstant(e, now)) && !distrusted) {
      context.facts.insert_or_assign(e.atom, TruthValue(1.0, 0.9));
      current_facts_.push_back(e.atom);
    }
  }
  for (const auto& f : failed_) context.unavailable.insert(f.first);
  context.disappointments = recentDisappointments();
  // Kind-level knowledge, for the objects remembered now.
  kinds_.update(space_);
  std::vector<Handle> instances;
  for (const auto& o : objects_.objects()) instances.push_back(predicates_.objectNode(o.name));
  std::vector<Handle> outcomes = {goal_};
  if (avoid_) outcomes.push_back(avoid_);
  kinds_.instantiate(space_, instances, outcomes, context, [this](Handle a, Handle b) {
    const PerceivedObject* x = objects_.find(space_.name(a));
    const PerceivedObject* y = objects_.find(space_.name(b));
    return !x || !y || objects_.lookAlike(*x, *y);
  });
  // What is known only from before (a loaded AtomSpace) and not seen since
  // cannot be acted on: where is it, if it is here at all?
  kinds_.leaveOutAbsent(space_, instances, actionPredicate(), context);
  return context;
}

void AgentMind::planIfDue(double now) {
  if (now - last_plan_time_ < config_.plan_period) return;
  last_plan_time_ = now;
  std::erase_if(failed_, [&](const auto& f) { return now - f.second > config_.failure_memory; });
  std::erase_if(distrusted_,
                [&](const auto& f) { return now - f.second > config_.failure_memory; });
  std::erase_if(disappointments_,
                [&](const auto& d) { return now - d.second > config_.disappointment_memory; });
  pln::ChainerOptions o;
  o.max_steps = config_.max_steps;
  o.evidence_prior = config_.evidence_prior;
  // A step budget only: the same seed then gives the same plans on any machine.
  o.max_seconds = 1e9;
  o.require_action = true;
  o.action_predicate = actionPredicate();
  o.context = currentContext(now);
  findAvoided(o);
  pln::BackwardChainer chainer(space_, o, &implication_index_);
  pln::ProofTree proof = chainer.prove(goal_);
  weak_plan_.reset();
  if (!proof.found) {
    // Nothing known leads to the goal here; what is known of a parallel case may.
    if (followConfirmedAnalogy(o, now)) return;
    if (auto varied = analogize(o, now)) {
      weak_plan_ = WeakPlan{{}, {}, std::move(varied), config_.weak_plan_chance};
    }
    return;
  }
  pln::Schema schema = pln::schematize(space_, proof, actionPredicate());
  if (schema.steps.empty()) return;  // the goal needs no action now: nothing to plan
  for (const auto& step : schema.steps) {
    if (!actionNamed(step.action)) return;  // a plan through actions this body lacks
  }
  // Knowledge that disappointed, for which a variation brought the goal
  // since: the variation is followed in its place, until it fails once
  // (not again while it awaits the goal: its outcome decides).
  if (const Handle implication = implicationOf(space_, proof);
      implication && disappointment_totals_.count(implication) && !expecting_variation_) {
    if (auto v = variation_.confirmed(space_, implication, givenFacts())) {
      if (auto varied = variedPlan(implication, *v, o)) {
        followVariation(std::move(*varied), now);
        return;
      }
    }
  }
  // Weighed by its evidence, a plan that rests on a single case is tried now
  // and then (a weak plan), not followed as knowledge.
  const TruthValue& tv = proof.rootNode().tv;
  const double strength =
      config_.weigh_evidence ? pln::evidenceWeighted(tv, config_.evidence_prior) : tv.strength();
  if (strength < config_.min_strength || restsOnDefault(proof, o.rules.modus_ponens_default)) {
    // An implication that disappointed and, as it applies now, no longer
    // holds (its strength under min_strength) is varied. One merely unsure
    // (a single case, a kind it was not learned on) is not.
    const Handle implication = implicationOf(space_, proof);
    const bool refuted =
        implication && disappointment_totals_.count(implication) &&
        proof.nodes[proof.rootNode().premises.front()].tv.strength() < config_.min_strength;
    if (followConfirmedAnalogy(o, now)) return;
    weak_plan_ =
        WeakPlan{std::move(schema), std::move(proof), std::nullopt, config_.weak_plan_chance};
    // Knowledge carried from a parallel case is likelier than a blind variation.
    weak_plan_->varied = analogize(o, now);
    if (refuted && !weak_plan_->varied) weak_plan_->varied = vary(implication, o);
    // With no variation that can be planned now, it loses its pull the more
    // it disappointed lately: its chance is divided by 1 + its recent disappointments.
    if (refuted && !weak_plan_->varied) {
      const auto d = o.context.disappointments.find(implication);
      if (d != o.context.disappointments.end()) weak_plan_->chance /= 1.0 + d->second;
    }
    return;
  }
  adopt(std::move(schema), std::move(proof), now);
}

std::optional<AgentMind::WeakPlan::Varied> AgentMind::vary(Handle implication,
                                                           const pln::ChainerOptions& o) {
  std::vector<Handle> at_hand;
  for (const auto& obj : objects_.objects()) at_hand.push_back(predicates_.objectNode(obj.name));
  // A few proofs per planning at most: the rest wait for the next.
  constexpr std::size_t kProofs = 4;
  std::size_t proofs = 0;
  for (const auto& v :
       variation_.variants(space_, implication, at_hand, config_.variation_tries, variation_rng_)) {
    if (proofs++ == kProofs) break;
    if (auto varied = variedPlan(implication, v, o)) return varied;
  }
  return std::nullopt;
}

std::optional<AgentMind::WeakPlan::Varied> AgentMind::variedPlan(Handle implication,
                                                                 const PlanVariation::Variant& v,
                                                                 const pln::ChainerOptions& o) {
  pln::BackwardChainer chainer(space_, o, &implication_index_);
  pln::ProofTree proof = chainer.prove(v.antecedent);
  if (!proof.found) return std::nullopt;
  pln::Schema schema = pln::schematize(space_, proof, actionPredicate());
  const bool can = !schema.steps.empty() &&
                   std::all_of(schema.steps.begin(), schema.steps.end(),
                               [&](const auto& step) { return actionNamed(step.action); });
  if (!can) return std::nullopt;
  return WeakPlan::Varied{v, implication, std::move(schema), std::move(proof)};
}

bool AgentMind::isCue(Handle atom) const {
  if (!isContextPredicate(atom)) return false;
  const std::string& predicate = space_.name(space_.outgoing(atom).front());
  const auto named = [&](const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), predicate) != names.end();
  };
  return !named(config_.miner.targets) && !named(config_.miner.actions);
}

std::vector<Handle> AgentMind::goalImplications() {
  // Links are never removed: only those added since the last call are new.
  const auto& all = space_.ofType(AtomType::kPredictiveImplicationLink);
  for (; goal_links_seen_ < all.size(); ++goal_links_seen_) {
    const Handle h = all[goal_links_seen_];
    const auto& parts = space_.outgoing(h);
    if (parts.size() == 2 && parts[1] == goal_ && !space_.hasVariables(h)) goal_links_.push_back(h);
  }
  std::vector<Handle> out;
  for (Handle h : goal_links_) {
    if (!space_.truthValue(h).isUnknown()) out.push_back(h);
  }
  return out;
}

std::optional<AgentMind::WeakPlan::Varied> AgentMind::analogize(const pln::ChainerOptions& o,
                                                                double now) {
  std::vector<Handle> cues;
  for (Handle f : current_facts_) {
    if (isCue(f)) cues.push_back(f);
  }
  if (cues.empty()) return std::nullopt;
  std::sort(cues.begin(), cues.end());
  const auto holds = [&](Handle c) { return std::binary_search(cues.begin(), cues.end(), c); };
  const std::vector<Handle> implications = goalImplications();
  const auto& analogies =
      analogies_.analogies(space_, implications, [this](Handle a) { return isCue(a); });
  if (analogies.empty()) return std::nullopt;
  struct Candidate {
    Handle implication;
    double strength;
    const pln::AnalogyFinder::Analogy* analogy;
    double tries;
  };
  std::vector<Candidate> candidates;
  std::vector<Handle> at_hand;
  for (const auto& obj : objects_.objects()) at_hand.push_back(predicates_.objectNode(obj.name));
  std::deque<pln::AnalogyFinder::Analogy> exclusive;  // (stable addresses)
  for (Handle h : implications) {
    // What holds where it was learned (not in doubt there) is carried, the strongest first.
    const double s = pln::evidenceWeighted(space_.truthValue(h), config_.evidence_prior);
    if (inDoubt(h)) continue;
    std::vector<Handle> own;
    for (Handle e : pln::antecedentElements(space_, space_.outgoing(h).front())) {
      if (isCue(e)) own.push_back(e);
    }
    // (One whose cues all hold applies as it is.)
    if (own.empty() || std::all_of(own.begin(), own.end(), holds)) continue;
    for (const auto& a : analogies) {
      const bool carried = std::all_of(own.begin(), own.end(), [&](Handle c) {
        const Handle r = pln::findRenamed(space_, c, a.renaming);
        return r && holds(r);
      });
      if (!carried) continue;
      const double t = variation_.tries(h, {Handle(), a.renaming});
      if (t >= static_cast<double>(config_.variation_tries)) continue;
      candidates.push_back({h, s, &a, t});
    }
    // A word heard now that no analogy pairs with anything yet: mutual exclusivity.
    if (own.size() != 1) continue;
    for (Handle cue : cues) {
      for (auto& r : pln::exclusiveRenamings(space_, own.front(), cue, analogies, at_hand,
                                             space_.outgoing(h).front())) {
        const double t = variation_.tries(h, {Handle(), r});
        if (t >= static_cast<double>(config_.variation_tries)) continue;
        exclusive.push_back({std::move(r), 0});
        candidates.push_back({h, s, &exclusive.back(), t});
      }
    }
  }
  // The strongest knowledge first, by the analogy most pairs show, least tried first.
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) {
    if (x.strength != y.strength) return x.strength > y.strength;
    if (x.analogy->pairs != y.analogy->pairs) return x.analogy->pairs > y.analogy->pairs;
    return x.tries < y.tries;
  });
  constexpr std::size_t kProofs = 4;  // as vary(): the rest wait for the next planning
  std::size_t proofs = 0;
  for (const Candidate& c : candidates) {
    if (proofs == kProofs) break;
    // What could not be planned waits as long as a failed action is left out
    // of plans (most often, what could not be planned needs one).
    const PlanVariation::Key key{c.implication, c.analogy->renaming};
    if (const auto f = unplannable_.find(key);
        f != unplannable_.end() && now - f->second < config_.failure_memory) {
      continue;
    }
    // (Nor is one worth a proof whose own try is left out now.)
    const auto elements = pln::antecedentElements(space_, space_.outgoing(c.implication).front());
    const bool left_out = std::any_of(elements.begin(), elements.end(), [&](Handle e) {
      const Handle r = pln::findRenamed(space_, e, c.analogy->renaming);
      return r && o.context.unavailable.count(r);
    });
    if (left_out) continue;
    ++proofs;
    const auto v = PlanVariation::of(space_, c.implication, c.analogy->renaming);
    if (auto varied = variedPlan(c.implication, v, o)) return varied;
    unplannable_[key] = now;
  }
  return std::nullopt;
}

bool AgentMind::followConfirmedAnalogy(const pln::ChainerOptions& o, double now) {
  if (expecting_variation_) return false;
  const std::vector<Handle> given = givenFacts();
  for (Handle h : goalImplications()) {
    // Only an analogy's: a variation on an implication whose cues hold now is vary()'s.
    bool cues_hold = true;
    for (Handle e : pln::antecedentElements(space_, space_.outgoing(h).front())) {
      if (isCue(e) && !std::binary_search(given.begin(), given.end(), e)) cues_hold = false;
    }
    if (cues_hold) continue;
    if (auto v = variation_.confirmed(space_, h, given)) {
      if (auto varied = variedPlan(h, *v, o)) {
        followVariation(std::move(*varied), now);
        return true;
      }
    }
  }
  return false;
}

void AgentMind::followVariation(WeakPlan::Varied varied, double now) {
  FW_LOG(kDebug, "agent") << "t=" << now << " varying "
                          << pln::shorthand(space_, varied.implication) << ": "
                          << PlanVariation::describe(space_, varied.variant);
  adopt(std::move(varied.schema), std::move(varied.proof), now);
  varying_ = Varying{varied.implication, varied.variant, givenFacts()};
}

bool AgentMind::restsOnDefault(const pln::ProofTree& proof, double d) const {
  // Modus ponens gives sAB sA + d (1 - sA): the second term is the goal
  // coming without the antecedent, which favours no plan. On a premise that
  // is almost surely false (weaker than weak_premise), a proof that owes
  // most of its strength to that term is no plan, however it compares with
  // min_strength.
  const pln::ProofNode& root = proof.rootNode();
  if (root.rule != pln::Rule::kModusPonens || root.premises.size() != 2) return false;
  const double sAB = proof.nodes[root.premises[0]].tv.strength();
  const double sA = proof.nodes[root.premises[1]].tv.strength();
  return sA < config_.weak_premise && d * (1.0 - sA) > sAB * sA;
}

void AgentMind::findAvoided(pln::ChainerOptions& o) {
  avoided_.clear();
  if (!avoid_) return;
  // The likeliest way to what is to be avoided, then the next without its
  // first action, and so on: each first action is what not to do now.
  for (std::size_t i = 0; i < config_.avoid_paths; ++i) {
    pln::BackwardChainer chainer(space_, o, &implication_index_);
    const pln::ProofTree proof = chainer.prove(avoid_);
    // Thin evidence is no reason to avoid anything: a single coincidence
    // would rule out an action for good.
    if (!proof.found ||
        pln::evidenceWeighted(proof.rootNode().tv, config_.evidence_prior) < config_.min_strength) {
      return;
    }
    const pln::Schema schema = pln::schematize(space_, proof, actionPredicate());
    if (schema.steps.empty()) return;
    const auto& first = schema.steps.front();
    const Handle tried =
        predicates_.evaluation(actionPredicate(), {executionLink(first.action, first.arguments)});
    if (!avoided_.insert(tried).second) return;
    o.context.unavailable.insert(tried);
    FW_LOG(kDebug, "agent") << "avoiding " << pln::shorthand(space_, tried) << " "
                            << proof.rootNode().tv.toString();
  }
}

bool AgentMind::avoided(const Intent& intent) {
  return !avoided_.empty() &&
         avoided_.count(predicates_.evaluation(actionPredicate(), {intent.execution}));
}

void AgentMind::adopt(pln::Schema schema, pln::ProofTree proof, double now) {
  FW_LOG(kDebug, "agent") << "t=" << now << " plan " << proof.rootNode().tv.toString() << ": "
                          << schema.toString();
  plan_ = schema;
  remedied_ = Handle();
  retry_.reset();
  varying_.reset();
  last_plan_ = std::move(schema);
  last_proof_ = std::move(proof);
}

std::optional<Intent> AgentMind::explore(double now) {
  if (now - last_action_time_ < config_.action_period) return std::nullopt;
  std::vector<const PerceivedObject*> candidates;
  for (const auto& o : objects_.objects()) candidates.push_back(&o);
  std::vector<const ActionDefinition*> applicable;
  for (const auto& a : config_.actions) {
    if (a.argument == ActionDefinition::Argument::kObject && candidates.empty()) continue;
    if (a.argument == ActionDefinition::Argument::kHeld && !objects_.held()) continue;
    applicable.push_back(&a);
  }
  if (applicable.empty()) return std::nullopt;
  // What leads to what is to be avoided is not tried; a few draws find another.
  for (int draw = 0; draw < 8; ++draw) {
    auto intent = exploratoryIntent(applicable, candidates, now);
    if (!intent || !avoided(*intent)) return intent;
  }
  return std::nullopt;
}

std::vector<Handle> AgentMind::tryContext(double now) const {
  const std::string& action = actionPredicate();
  std::vector<Handle> context;
  for (const Event& e : events_.events()) {
    if (!(e.open || recentInstant(e, now)) || !isContextPredicate(e.atom)) continue;
    if (space_.name(space_.outgoing(e.atom).front()) != action) context.push_back(e.atom);
  }
  return context;
}

Handle AgentMind::findExecution(const std::string& action,
                                const std::vector<std::string>& arguments) const {
  std::vector<Handle> out = {space_.findNode(AtomType::kGroundedSchemaNode, action)};
  for (const auto& a : arguments) out.push_back(space_.findNode(AtomType::kConceptNode, a));
  for (Handle h : out) {
    if (!h) return Handle();
  }
  return space_.findLink(AtomType::kExecutionLink, out);
}

std::optional<Intent> AgentMind::exploratoryIntent(
    const std::vector<const ActionDefinition*>& applicable,
    const std::vector<const PerceivedObject*>& candidates, double now) {
  const ActionDefinition& action = *applicable[rng_() % applicable.size()];
  const PerceivedObject* object = nullptr;
  if (action.argument == ActionDefinition::Argument::kHeld) {
    object = objects_.held();
  } else if (action.argument == ActionDefinition::Argument::kObject) {
    if (config_.novelty == 0) {
      object = candidates[rng_() % candidates.size()];
    } else {
      // What was tried least here weighs most.
      const std::vector<Handle> context = tryContext(now);
      std::vector<double> weights;
      for (const PerceivedObject* o : candidates) {
        const Handle h = findExecution(action.name, {o->name});
        weights.push_back(h ? tries_.novelty(context, h, config_.novelty) : 1.0);
      }
      object =
          candidates[std::discrete_distribution<std::size_t>(weights.begin(), weights.end())(rng_)];
    }
    // Attention goes to what moved or made a sound last, unless it is in hand.
    if (std::uniform_real_distribution<double>(0, 1)(rng_) < config_.salience) {
      for (auto it = salient_.rbegin(); it != salient_.rend(); ++it) {
        if (now - it->second > config_.salience_memory) break;
        const PerceivedObject* m = objects_.find(it->first);
        if (m && m != objects_.held()) {
          object = m;
          break;
        }
      }
    }
  }
  return intentFor(action, object);
}

std::optional<Intent> AgentMind::next(double now) {
  if (running_) {
    // A goto follows its moving target; one searched for, once it is in view again.
    if (!running_->object.empty()) {
      const PerceivedObject* target = objects_.find(running_->object);
      if (!target) return std::nullopt;
      if (search_.searching(target->name)) {
        if (!target->visible) return std::nullopt;
        search_.end();
      }
      if ((target->position - running_->sent_at).norm() > 0.5) return gotoOn(target->position);
    }
    return std::nullopt;
  }
  if (plan_.steps.empty()) planIfDue(now);
  // Exploring, sometimes try what the knowledge suggests, however weakly: what
  // was rewarded once, then random actions from where it leads.
  if (plan_.steps.empty() && weak_plan_ && now - last_action_time_ >= config_.action_period &&
      std::uniform_real_distribution<double>(0, 1)(rng_) < weak_plan_->chance) {
    auto& varied = weak_plan_->varied;
    if (varied &&
        std::uniform_real_distribution<double>(0, 1)(variation_rng_) < config_.variation_chance) {
      followVariation(std::move(*varied), now);
    } else if (!weak_plan_->schema.steps.empty()) {
      adopt(std::move(weak_plan_->schema), std::move(weak_plan_->proof), now);
    }
    weak_plan_.reset();
  }
  if (!plan_.steps.empty()) {
    const pln::SchemaStep step = plan_.steps.front();
    const ActionDefinition* action = actionNamed(step.action);
    const PerceivedObject* object =
        step.arguments.empty() ? nullptr : objects_.find(step.arguments.front());
    auto intent = action ? intentFor(*action, object) : std::nullopt;
    if (!intent) {
      // The object is gone, or not seen yet: this step cannot be taken now.
      planStepFailed(executionLink(step.action, step.arguments), now);
      return std::nullopt;
    }
    return intent;
  }
  auto intent = retry_ ? retryStep(now) : explore(now);
  if (intent) {
    FW_LOG(kDebug, "agent") << "t=" << now << " explore "
                            << pln::shorthand(space_, intent->execution);
  }
  return intent;
}

std::optional<Intent> AgentMind::retryStep(double now) {
  if (now - last_action_time_ < config_.action_period) return std::nullopt;
  Retry& r = *retry_;
  const auto& exec = space_.outgoing(r.execution);
  const ActionDefinition* action =
      r.remedied ? actionNamed(space_.name(exec.front())) : r.remedy.action;
  const std::string object_name =
      r.remedied ? (exec.size() > 1 ? space_.name(exec[1]) : std::string()) : r.remedy.object;
  const PerceivedObject* object = objects_.find(object_name);
  const bool last = r.remedied;
  r.remedied = true;
  std::optional<Intent> intent;
  if (action && (object || action->argument == ActionDefinition::Argument::kNone)) {
    intent = intentFor(*action, object);
  }
  // What leads to what is to be avoided is not tried, on the way either.
  const bool usable = intent && !avoided(*intent);
  if (last || !usable) retry_.reset();
  if (!usable) return explore(now);
  return intent;
}

const ActionDefinition* AgentMind::actionWithCommand(const std::string& command) const {
  for (const auto& a : config_.actions) {
    if (a.command == command) return &a;
  }
  return nullptr;
}

const ActionDefinition* AgentMind::gotoAction() const {
  return actionWithCommand("goto");
}

std::optional<AgentMind::Remedy> AgentMind::remedyFor(wire::RejectCode code,
                                                      Handle execution) const {
  const auto& exec = space_.outgoing(execution);
  const std::string action = space_.name(exec.front());
  Remedy remedy;
  if (code == wire::REJECT_OUT_OF_REACH && exec.size() == 2) {
    remedy = {gotoAction(), space_.name(exec[1])};
  } else if (code == wire::REJECT_HANDS_FULL && objects_.held() &&
             (exec.size() < 2 || space_.name(exec[1]) != objects_.held()->name)) {
    remedy = {actionWithCommand("drop"), objects_.held()->name};
  }
  if (!remedy.action || remedy.action->name == action) return std::nullopt;
  return remedy;
}

std::optional<Intent> AgentMind::gotoOn(const Eigen::Vector3d& point) {
  assert(running_);
  const ActionDefinition* go = gotoAction();
  if (!go) return std::nullopt;
  auto command = actionCommand(*go, point, rng_);
  if (!command) return std::nullopt;
  Intent intent;
  intent.command = std::move(*command);
  intent.execution = running_->execution;
  intent.continues = true;
  return intent;
}

AgentMind::SearchStep AgentMind::searchOn(const wire::ActionStatus& status) {
  const PerceivedObject* target =
      running_->object.empty() ? nullptr : objects_.find(running_->object);
  if (!target || target == objects_.held()) return {};
  const bool searching = search_.searching(target->name);
  // A goto that failed on its own way fails as before; a search's leg that
  // was blocked goes on to the next place.
  if (status.state() != wire::ACTION_DONE && !searching) return {};
  if (target->visible) {
    if (!searching) return {};
    search_.end();
    return {gotoOn(target->position), false};
  }
  const auto point = search_.next(*target, objects_.objects(), objects_.held(), self_);
  if (!point) return {std::nullopt, true};
  FW_LOG(kDebug, "agent") << "t=" << status.time() << " looking for " << target->name << " behind "
                          << search_.hider() << " at " << point->transpose();
  return {gotoOn(*point), false};
}

std::optional<Intent> AgentMind::onPercept(const wire::Percept& p) {
  const double now = p.time();
  objects_.update(p);
  self_ = toEigen(p.self().position());
  for (const auto* o : objects_.visible()) {
    if (o->velocity.norm() > kMovingSpeed && o != objects_.held()) noticed(o->name, now);
  }
  for (const auto& h : p.heard()) {
    // The sound's source: the remembered object nearest to where it came from.
    const Eigen::Vector3d from = toEigen(h.speaker_position());
    const PerceivedObject* source = nullptr;
    double best = 1.5;
    for (const auto& o : objects_.objects()) {
      const double d = (o.position - from).head<2>().norm();
      if (d < best) {
        best = d;
        source = &o;
      }
    }
    if (source) noticed(source->name, now);
  }
  if (p.episode_reset()) {
    FW_LOG(kDebug, "agent") << "t=" << now << " a new episode";
  }
  for (const auto& h : p.heard()) {
    FW_LOG(kDebug, "agent") << "t=" << now << " heard " << h.text();
  }
  predicates_.update(p, objects_);
  checkExpectation(now);
  miner_.advance(now);
  events_.forget(now);
  bool finished = false;
  std::optional<Intent> search_leg;
  for (const auto& s : p.statuses()) {
    if (!running_ || s.request_id() != running_->request_id || s.state() == wire::ACTION_STARTED) {
      continue;
    }
    SearchStep search = searchOn(s);
    if (search.leg) {
      search_leg = std::move(search.leg);
      continue;
    }
    const Running done = *running_;
    running_.reset();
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
  if (running_failed_) {
    running_failed_ = false;
    if (running_ && running_->from_plan) planStepFailed(running_->execution, now);
    running_.reset();
    finished = true;
  }
  if (search_leg && running_) return search_leg;
  // A reaction time of one frame: what an action brought about is perceived
  // before the next action starts, so that it is not taken for the next one's.
  if (finished) return std::nullopt;
  return next(now);
}

bool AgentMind::goalSince(double time) const {
  const Event* e = events_.latest(goal_);
  return e && e->start >= time;
}

Handle AgentMind::planImplication() const {
  return varying_ ? Handle() : implicationOf(space_, last_proof_);
}

Handle AgentMind::implicationOf(const AtomSpace& space, const pln::ProofTree& proof) {
  if (!proof.found) return Handle();
  const pln::ProofNode& root = proof.rootNode();
  if (root.premises.empty()) return Handle();
  const Handle implication = proof.nodes[root.premises.front()].atom;
  return isImplication(space.type(implication)) ? implication : Handle();
}

void AgentMind::disappointed(Handle implication, double now, const char* why) {
  FW_LOG(kDebug, "agent") << "t=" << now << " " << why << ": "
                          << pln::shorthand(space_, implication) << " "
                          << space_.truthValue(implication).toString();
  disappointments_.emplace_back(implication, now);
  disappointment_totals_[implication] += 1.0;
  last_disappointed_[implication] = now;
  kinds_.disappointed(implication);
}

bool AgentMind::inDoubt(Handle implication) const {
  const auto d = last_disappointed_.find(implication);
  if (d == last_disappointed_.end()) return false;
  const auto f = last_fulfilled_.find(implication);
  return f == last_fulfilled_.end() || f->second < d->second;
}

std::unordered_map<Handle, double> AgentMind::recentDisappointments() const {
  std::unordered_map<Handle, double> out;
  for (const auto& [h, t] : disappointments_) out[h] += 1.0;
  return out;
}

void AgentMind::awaitGoal(double now) {
  // A variation followed to its end was tried; one cut short by a failed
  // step (a lift that slipped) only half, so that it gets another turn.
  if (varying_) {
    variation_.tried(varying_->implication, varying_->variant, 1.0);
    // (One that ends at once, over and over, is still one wait for the goal.)
    if (!expecting_variation_) expecting_variation_ = VariationExpectation{*varying_, now};
    return;
  }
  const Handle h = planImplication();
  if (!h) return;
  // Plans that end at once, over and over, are still one wait for the goal.
  if (!expecting_ || expecting_->implication != h) expecting_ = Expectation{h, now};
}

void AgentMind::checkExpectation(double now) {
  const bool brought = expecting_variation_ && goalSince(expecting_variation_->since);
  if (brought || (expecting_variation_ && now - expecting_variation_->since > config_.goal_wait)) {
    const Varying& v = expecting_variation_->varying;
    FW_LOG(kDebug, "agent") << "t=" << now << " the variation "
                            << (brought ? "brought" : "did not bring")
                            << " the goal: " << PlanVariation::describe(space_, v.variant) << " in "
                            << pln::shorthand(space_, v.implication);
    variation_.outcome(v.implication, v.variant, v.given, brought);
    expecting_variation_.reset();
  }
  if (!expecting_) return;
  const Event* e = events_.latest(goal_);
  if (e && e->start >= expecting_->since) {
    last_fulfilled_[expecting_->implication] = now;
    expecting_.reset();
  } else if (now - expecting_->since > config_.goal_wait) {
    disappointed(expecting_->implication, now, "the plan did not bring the goal");
    expecting_.reset();
  }
}

void AgentMind::planStepFailed(Handle execution, double now) {
  plan_.steps.clear();
  if (varying_) variation_.tried(varying_->implication, varying_->variant, 0.5);
  const Handle tried = predicates_.evaluation(actionPredicate(), {execution});
  bool relied_on_facts = false;
  if (last_proof_.found) {
    // The implications that promised something of this very try are wrong this time.
    const auto& nodes = last_proof_.nodes;
    std::vector<Handle> blamed;
    for (const pln::ProofNode& n : nodes) {
      if (n.rule != pln::Rule::kModusPonens || n.premises.size() != 2) continue;
      const pln::ProofNode& antecedent = nodes[n.premises[1]];
      bool uses = antecedent.atom == tried;
      if (antecedent.rule == pln::Rule::kSimpleAnd ||
          antecedent.rule == pln::Rule::kSequentialAnd) {
        for (std::size_t c : antecedent.premises) uses = uses || nodes[c].atom == tried;
        // What the try's context was taken to be, from what seemed to hold,
        // was not so: for a while, plan to bring it about instead.
        for (std::size_t c : antecedent.premises) {
          const Handle fact = nodes[c].atom;
          if (!uses || nodes[c].rule != pln::Rule::kAxiom || fact == tried ||
              std::find(current_facts_.begin(), current_facts_.end(), fact) ==
                  current_facts_.end()) {
            continue;
          }
          distrusted_.emplace_back(fact, now);
          relied_on_facts = true;
        }
      }
      const Handle h = nodes[n.premises[0]].atom;
      if (uses && std::find(blamed.begin(), blamed.end(), h) == blamed.end()) {
        blamed.push_back(h);
        disappointed(h, now, "a step of the plan failed");
      }
    }
  }
  // Otherwise plan again without what just failed, for a while.
  if (!relied_on_facts) failed_.emplace_back(tried, now);
}

void AgentMind::sent(std::uint64_t request_id, const Intent& intent, double time) {
  Running r;
  if (intent.continues && running_) {
    predicates_.actionContinued(running_->request_id, request_id);
    r.from_plan = running_->from_plan;
  } else {
    search_.end();
    if (config_.novelty > 0) tries_.tried(tryContext(time), intent.execution);
    predicates_.actionSent(request_id, intent.execution, time);
    r.from_plan = !plan_.steps.empty();
  }
  r.request_id = request_id;
  r.execution = intent.execution;
  r.started = intent.continues && running_ ? running_->started : time;
  // Every accepted action reports done or failed, at once or later: wait for it.
  const auto& exec = space_.outgoing(intent.execution);
  if (intent.command.has_goto_() && exec.size() > 1) {
    r.object = space_.name(exec[1]);
    r.sent_at = toEigen(intent.command.goto_().target());
  }
  last_action_time_ = time;
  running_ = r;
}

void AgentMind::rejected(std::uint64_t request_id, double time, wire::RejectCode code) {
  predicates_.actionRejected(request_id, time);
  if (!running_ || running_->request_id != request_id) return;
  const Handle execution = running_->execution;
  const auto remedy = remedyFor(code, execution);
  // Near is not within reach, and a mouth holds one thing: a plan's step,
  // taken to be possible from here, needs its remedy first, unless the plan
  // already took a step of the remedy's action (a second goto would take the
  // agent from where the first brought it). The try still ended without its
  // outcome, for the miner to weigh.
  const auto taken =
      last_plan_.steps.size() - std::min(plan_.steps.size(), last_plan_.steps.size());
  const bool undoes =
      remedy &&
      std::any_of(last_plan_.steps.begin(),
                  last_plan_.steps.begin() + static_cast<std::ptrdiff_t>(taken),
                  [&](const pln::SchemaStep& s) { return s.action == remedy->action->name; });
  if (remedy && !undoes && running_->from_plan && !plan_.steps.empty() &&
      plan_.steps.front().execution == execution && remedied_ != execution) {
    FW_LOG(kDebug, "agent") << "t=" << time << " refused (" << wire::RejectCode_Name(code)
                            << "): " << remedy->action->name << " " << remedy->object << " first";
    remedied_ = execution;
    const std::vector<std::string> arguments = {remedy->object};
    plan_.steps.insert(plan_.steps.begin(),
                       pln::SchemaStep{executionLink(remedy->action->name, arguments),
                                       remedy->action->name, arguments});
    running_.reset();
    return;
  }
  // Exploring, so is a try: what an action does to a thing is learned where
  // and when it can be done.
  constexpr double kRetryAgain = 10;  // s
  const bool again = last_retry_.first == execution && time - last_retry_.second < kRetryAgain;
  if (remedy && !running_->from_plan && !retry_ && !again &&
      (config_.remedy_chance >= 1 ||
       std::uniform_real_distribution<double>(0, 1)(rng_) < config_.remedy_chance)) {
    retry_ = Retry{*remedy, execution};
    last_retry_ = {execution, time};
    running_.reset();
    return;
  }
  running_failed_ = true;
}

void AgentMind::explain(std::ostream& out, std::ostream* dot) const {
  out << "Learned implications (strength, confidence):\n";
  for (Handle h : space_.ofType(AtomType::kPredictiveImplicationLink)) {
    const TruthValue& tv = space_.truthValue(h);
    if (tv.isUnknown() || space_.hasVariables(h)) continue;
    out << "  " << pln::shorthand(space_, h) << " " << tv.toString() << "\n";
  }
  if (!kinds_.implications().empty()) {
    out << "\nKind-level implications, generalised from instances (strength, confidence):\n";
    for (const auto& k : kinds_.implications()) {
      out << "  " << pln::shorthand(space_, k.atom) << " " << k.tv.toString() << " for ";
      for (std::size_t v = 0; v < k.variables.size(); ++v) {
        out << (v ? ", " : "") << space_.name(k.variables[v]) << " a " << space_.name(k.kinds[v]);
      }
      out << "; from " << k.instances.size() << " instance" << (k.instances.size() == 1 ? "" : "s");
      if (k.failures > 0) out << ", " << k.failures << " failed applications";
      out << "\n";
    }
    out << "\nThe same in OpenCog's form:\n";
    for (const auto& k : kinds_.implications()) {
      out << pln::KindAbstraction::scopedAtomese(space_, k);
    }
  }
  if (!disappointment_totals_.empty()) {
    out << "\nFollowed, and the consequent did not come (times):\n";
    for (const auto& [h, n] : disappointment_totals_) {
      out << "  " << pln::shorthand(space_, h) << " " << n << "\n";
    }
  }
  if (!analogies_.found().empty()) {
    out << "\nAnalogies between cases (pairs of implications parallel under the renaming):\n";
    for (const auto& a : analogies_.found()) {
      out << "  " << PlanVariation::describe(space_, {Handle(), a.renaming}) << " " << a.pairs
          << "\n";
    }
  }
  if (!variation_.all().empty()) {
    out << "\nVariations tried, on refuted implications or carried by an analogy (tries, a failed "
           "step counting half):\n";
    for (const auto& [key, n] : variation_.all()) {
      out << "  " << pln::shorthand(space_, key.first) << ": "
          << PlanVariation::describe(space_, {Handle(), key.second}) << " " << n << "\n";
    }
  }
  // What was followed but has not (or no longer) become knowledge: the
  // strongest candidates for the goal, with why they fall short.
  out << "\nStrongest candidates for the goal:\n";
  auto candidates = miner_.candidates(goal_);
  std::sort(candidates.begin(), candidates.end(), [](const MinedPattern* a, const MinedPattern* b) {
    return a->tv.strength() > b->tv.strength();
  });
  if (candidates.size() > 12) candidates.resize(12);
  for (const MinedPattern* m : candidates) {
    std::string text;
    for (Handle e : m->elements) text += (text.empty() ? "" : ", ") + pln::shorthand(space_, e);
    using Shortfall = MinedPattern::Shortfall;
    out << "  "
        << "SeqAnd(" << text << ") " << m->tv.toString() << " seen " << m->occurrences;
    if (m->elements.size() > 1 && m->shortfall != Shortfall::kTooFewCases &&
        m->shortfall != Shortfall::kNoGain) {
      out << ", lift " << m->lift;
    }
    out << " (" << shortfallText(m->shortfall) << ")\n";
  }
  out << "\nCurrent plan:\n" << (plan_.steps.empty() ? "  (none)\n" : plan_.toString());
  out << "\nLast plan:\n" << (last_plan_.steps.empty() ? "  (none)\n" : last_plan_.toString());
  out << "\nInference trajectory of the last plan:\n";
  pln::writeTrajectory(space_, last_proof_, out);
  if (dot) pln::writeTrajectoryDot(space_, last_proof_, *dot);
}

wire::Mind AgentMind::publicMind() const {
  constexpr std::size_t kBeliefs = 8;
  constexpr std::size_t kMaxProofChars = 16000;  // within the server's 64 KiB for a Mind
  wire::Mind mind;
  const std::string goal = pln::shorthand(space_, goal_);
  if (following()) {
    mind.set_summary("following a plan to " + goal);
  } else if (weak_plan_ && weak_plan_->schema.steps.empty()) {
    mind.set_summary("exploring; no plan to " + goal + ", but knowledge of another case, varied: " +
                     weak_plan_->varied->schema.toString());
  } else if (weak_plan_) {
    mind.set_summary("exploring; the best plan to " + goal + " is too weak (" +
                     weak_plan_->proof.rootNode().tv.toString() +
                     "): " + weak_plan_->schema.toString());
  } else {
    mind.set_summary("exploring; no plan to " + goal + " yet");
  }
  if (following()) {
    for (const auto& step : last_plan_.steps) mind.add_plan(step.toString());
    mind.set_running_step(static_cast<int>(last_plan_.steps.size() - plan_.steps.size()));
    if (const Handle implication = planImplication()) {
      // (Its value in the proof: a kind-level one applied here has none stored.)
      const auto& root = last_proof_.rootNode();
      mind.set_rests_on(pln::shorthand(space_, implication) + " " +
                        last_proof_.nodes[root.premises.front()].tv.toString());
    }
    std::ostringstream proof;
    pln::writeTrajectory(space_, last_proof_, proof);
    std::string text = proof.str();
    if (text.size() > kMaxProofChars) text = text.substr(0, kMaxProofChars) + "\n...";
    mind.set_proof(text);
  }
  // Implications to the goal first, then the others; each by strength times confidence.
  std::vector<std::pair<double, Handle>> implications;
  for (Handle h : space_.ofType(AtomType::kPredictiveImplicationLink)) {
    const TruthValue& tv = space_.truthValue(h);
    if (tv.isUnknown() || space_.hasVariables(h)) continue;
    const auto& outgoing = space_.outgoing(h);
    const bool to_goal = outgoing.size() == 2 && outgoing[1] == goal_;
    implications.emplace_back(tv.strength() * tv.confidence() + (to_goal ? 1 : 0), h);
  }
  const std::size_t shown = std::min(kBeliefs, implications.size());
  std::partial_sort(implications.begin(), implications.begin() + static_cast<std::ptrdiff_t>(shown),
                    implications.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; i < shown; ++i) {
    const Handle h = implications[i].second;
    mind.add_beliefs(pln::shorthand(space_, h) + " " + space_.truthValue(h).toString());
  }
  for (auto it = salient_.rbegin(); it != salient_.rend(); ++it) mind.add_attending(it->first);
  (*mind.mutable_counters())["atoms"] = static_cast<double>(space_.size());
  (*mind.mutable_counters())["implications"] = static_cast<double>(implications.size());
  (*mind.mutable_counters())["events"] = static_cast<double>(events_.events().size());
  return mind;
}

}  // namespace fetchworld::agent
