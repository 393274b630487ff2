#include "agent/control/Planner.h"

#include <algorithm>

#include "agent/pln/BackwardChainer.h"
#include "agent/pln/TrajectoryPrinter.h"
#include "common/Log.h"

namespace fetchworld::agent {

Handle implicationOf(const AtomSpace& space, const pln::ProofTree& proof) {
  if (!proof.found) return Handle();
  const pln::ProofNode& root = proof.rootNode();
  if (root.premises.empty()) return Handle();
  const Handle implication = proof.nodes[root.premises.front()].atom;
  return isImplication(space.type(implication)) ? implication : Handle();
}

Planner::Planner(PlanningOptions options, Reads reads, std::string action_predicate)
    : options_(options), reads_(reads), action_predicate_(std::move(action_predicate)) {}

void Planner::setOutcomes(Handle goal, Handle avoid) {
  goal_ = goal;
  avoid_ = avoid;
}

std::vector<Handle> Planner::atHand() {
  std::vector<Handle> at_hand;
  for (const auto& o : reads_.objects.objects()) {
    at_hand.push_back(reads_.predicates.objectNode(o.name));
  }
  return at_hand;
}

bool Planner::canDo(const pln::Schema& schema) const {
  return std::all_of(schema.steps.begin(), schema.steps.end(),
                     [&](const auto& step) { return reads_.actions.named(step.action); });
}

pln::Overlay Planner::currentContext(double now) {
  // What holds now is a fact for planning: a plan need not bring it about.
  pln::Overlay context;
  current_facts_.clear();
  for (const Event& e : reads_.events.events()) {
    if ((e.open || reads_.present.recentInstant(e, now)) &&
        !reads_.expectations.distrusted(e.atom)) {
      context.facts.insert_or_assign(e.atom, TruthValue(1.0, 0.9));
      current_facts_.push_back(e.atom);
    }
  }
  for (Handle f : reads_.expectations.failedTries()) context.unavailable.insert(f);
  context.disappointments = reads_.expectations.recent();
  // Kind-level knowledge, for the objects remembered now.
  AtomSpace& space = reads_.space;
  reads_.kinds.update(space);
  const std::vector<Handle> instances = atHand();
  std::vector<Handle> outcomes = {goal_};
  if (avoid_) outcomes.push_back(avoid_);
  const ObjectRecognizer& objects = reads_.objects;
  reads_.kinds.instantiate(space, instances, outcomes, context, [&](Handle a, Handle b) {
    const PerceivedObject* x = objects.find(space.name(a));
    const PerceivedObject* y = objects.find(space.name(b));
    return !x || !y || objects.lookAlike(*x, *y);
  });
  // What is known only from before (a loaded AtomSpace) and not seen since
  // cannot be acted on: where is it, if it is here at all?
  reads_.kinds.leaveOutAbsent(space, instances, action_predicate_, context);
  return context;
}

pln::ChainerOptions Planner::chainerOptions(double now) {
  pln::ChainerOptions o;
  o.max_steps = options_.max_steps;
  o.evidence_prior = options_.evidence_prior;
  // A step budget only: the same seed then gives the same plans on any machine.
  o.max_seconds = 1e9;
  o.require_action = true;
  o.action_predicate = action_predicate_;
  o.context = currentContext(now);
  findAvoided(o);
  return o;
}

PlanDecision Planner::plan(double now) {
  last_plan_time_ = now;
  const pln::ChainerOptions o = chainerOptions(now);
  pln::BackwardChainer chainer(reads_.space, o, &reads_.index);
  pln::ProofTree proof = chainer.prove(goal_);
  Variations& variations = reads_.variations;
  const bool awaiting = reads_.expectations.awaitingVariation();
  PlanDecision decision;
  if (!proof.found) {
    // Nothing known leads to the goal here; what is known of a parallel case may.
    if (!awaiting) {
      if (auto varied = variations.confirmedAnalogy(o, givenFacts())) {
        decision.kind = PlanDecision::Kind::kFollowVariation;
        decision.varied = std::move(varied);
        return decision;
      }
    }
    if (auto varied = variations.analogize(o, now, current_facts_, atHand())) {
      decision.kind = PlanDecision::Kind::kWeak;
      decision.weak = WeakPlan{{}, {}, std::move(varied), options_.weak_plan_chance};
    }
    return decision;
  }
  pln::Schema schema = pln::schematize(reads_.space, proof, action_predicate_);
  // No action needed now, or a plan through actions this body lacks: nothing to plan.
  if (schema.steps.empty() || !canDo(schema)) return decision;
  // Knowledge that disappointed, for which a variation brought the goal
  // since: the variation is followed in its place, until it fails once
  // (not again while it awaits the goal: its outcome decides).
  if (const Handle implication = implicationOf(reads_.space, proof);
      implication && reads_.expectations.everDisappointed(implication) && !awaiting) {
    if (auto varied = variations.confirmed(implication, o, givenFacts())) {
      decision.kind = PlanDecision::Kind::kFollowVariation;
      decision.varied = std::move(varied);
      return decision;
    }
  }
  // Weighed by its evidence (as the chainer scored it), a plan that rests on a
  // single case is tried now and then (a weak plan), not followed as knowledge.
  // On a premise that is almost surely false, a proof that owes most of its
  // strength to modus ponens' default is no plan, however it compares with min_strength.
  const TruthValue& tv = proof.rootNode().tv;
  const double strength = options_.weigh_evidence ? chainer.score(tv) : tv.strength();
  if (strength < options_.min_strength ||
      pln::restsOnDefault(proof, o.rules.modus_ponens_default, options_.weak_premise)) {
    return weak(std::move(schema), std::move(proof), o, now);
  }
  decision.kind = PlanDecision::Kind::kAdopt;
  decision.schema = std::move(schema);
  decision.proof = std::move(proof);
  return decision;
}

PlanDecision Planner::weak(pln::Schema schema, pln::ProofTree proof, const pln::ChainerOptions& o,
                           double now) {
  // An implication that disappointed and, as it applies now, no longer
  // holds (its strength under min_strength) is varied. One merely unsure
  // (a single case, a kind it was not learned on) is not.
  const Handle implication = implicationOf(reads_.space, proof);
  const bool refuted =
      implication && reads_.expectations.everDisappointed(implication) &&
      proof.nodes[proof.rootNode().premises.front()].tv.strength() < options_.min_strength;
  Variations& variations = reads_.variations;
  PlanDecision decision;
  if (!reads_.expectations.awaitingVariation()) {
    if (auto varied = variations.confirmedAnalogy(o, givenFacts())) {
      decision.kind = PlanDecision::Kind::kFollowVariation;
      decision.varied = std::move(varied);
      return decision;
    }
  }
  WeakPlan weak{std::move(schema), std::move(proof), std::nullopt, options_.weak_plan_chance};
  // Knowledge carried from a parallel case is likelier than a blind variation.
  weak.varied = variations.analogize(o, now, current_facts_, atHand());
  if (refuted && !weak.varied) weak.varied = variations.vary(implication, o, atHand());
  // With no variation that can be planned now, it loses its pull the more
  // it disappointed lately: its chance is divided by 1 + its recent disappointments.
  if (refuted && !weak.varied) {
    const auto d = o.context.disappointments.find(implication);
    if (d != o.context.disappointments.end()) weak.chance /= 1.0 + d->second;
  }
  decision.kind = PlanDecision::Kind::kWeak;
  decision.weak = std::move(weak);
  return decision;
}

void Planner::findAvoided(pln::ChainerOptions& o) {
  avoided_.clear();
  avoided_actions_.clear();
  if (!avoid_) return;
  findBodyAvoided(o);
  // The likeliest way to what is to be avoided, then the next without its
  // first action, and so on: each first action is what not to do now.
  for (std::size_t i = 0; i < options_.avoid_paths; ++i) {
    pln::BackwardChainer chainer(reads_.space, o, &reads_.index);
    const pln::ProofTree proof = chainer.prove(avoid_);
    // Thin evidence is no reason to avoid anything: a single coincidence
    // would rule out an action for good.
    if (!proof.found || chainer.score(proof.rootNode().tv) < options_.min_strength) {
      return;
    }
    const pln::Schema schema = pln::schematize(reads_.space, proof, action_predicate_);
    if (schema.steps.empty()) return;
    const auto& first = schema.steps.front();
    const Handle tried = reads_.predicates.evaluation(
        action_predicate_,
        {executionLink(reads_.space, reads_.predicates, first.action, first.arguments)});
    if (!avoided_.insert(tried).second) return;
    o.context.unavailable.insert(tried);
    FW_LOG(kDebug, "agent") << "avoiding " << pln::shorthand(reads_.space, tried) << " "
                            << proof.rootNode().tv.toString();
  }
}

bool Planner::bodyState(Handle h) const {
  // (EvaluationLink (PredicateNode P) (ConceptNode me)): no object, no try.
  const AtomSpace& space = reads_.space;
  if (space.type(h) != AtomType::kEvaluationLink) return false;
  const auto& out = space.outgoing(h);
  return out.size() == 2 && space.name(out[0]) != action_predicate_ &&
         out[1] == reads_.predicates.selfNode();
}

void Planner::findBodyAvoided(pln::ChainerOptions& o) {
  // A state of the agent's own body (that it moves) that leads to what is
  // avoided here and now, with whatever else that needs holding now: every
  // action known to bring it about is avoided on any object.
  const AtomSpace& space = reads_.space;
  pln::BackwardChainer chainer(reads_.space, o, &reads_.index);
  const auto strong = [&](Handle l) {
    const TruthValue& tv = chainer.tvOf(l);
    return !tv.isUnknown() && chainer.score(tv) >= options_.min_strength;
  };
  const auto holdsNow = [&](Handle h) { return o.context.facts.count(h) > 0; };
  for (const Handle l : reads_.index.implicationsTo(avoid_)) {
    const Handle antecedent = space.outgoing(l, 0);
    std::vector<Handle> parts = {antecedent};
    if (isConjunction(space.type(antecedent))) parts = space.outgoing(antecedent);
    const auto body =
        std::find_if(parts.begin(), parts.end(), [&](Handle h) { return bodyState(h); });
    if (body == parts.end() || !strong(l)) continue;
    if (!std::all_of(parts.begin(), parts.end(),
                     [&](Handle h) { return h == *body || holdsNow(h); })) {
      continue;
    }
    for (const Handle m : reads_.index.implicationsTo(*body)) {
      const Handle cause = space.outgoing(m, 0);
      std::vector<Handle> steps = {cause};
      if (isConjunction(space.type(cause))) steps = space.outgoing(cause);
      for (const Handle step : steps) {
        const auto& out = space.outgoing(step);
        if (space.type(step) != AtomType::kEvaluationLink || out.size() != 2 ||
            space.name(out[0]) != action_predicate_ ||
            space.type(out[1]) != AtomType::kExecutionLink || !strong(m)) {
          continue;
        }
        avoidOnAnything(space.name(space.outgoing(out[1], 0)), o);
      }
    }
  }
}

void Planner::avoidOnAnything(const std::string& action, pln::ChainerOptions& o) {
  // What an action does to the agent's own body (that it moves) is the same
  // whatever it is aimed at: a way to what is avoided through such a state
  // rules the action out on every object, not only on the one it was learned on.
  if (!avoided_actions_.insert(action).second) return;
  for (const Handle object : atHand()) {
    const std::vector<std::string> arguments = {reads_.space.name(object)};
    const Handle execution = executionLink(reads_.space, reads_.predicates, action, arguments);
    o.context.unavailable.insert(reads_.predicates.evaluation(action_predicate_, {execution}));
  }
  FW_LOG(kDebug, "agent") << "avoiding try " << action << " on anything (through the body)";
}

bool Planner::avoids(Handle execution) {
  if (avoided_.empty() && avoided_actions_.empty()) return false;
  const AtomSpace& space = reads_.space;
  if (!avoided_actions_.empty() && space.type(execution) == AtomType::kExecutionLink &&
      avoided_actions_.count(space.name(space.outgoing(execution, 0)))) {
    return true;
  }
  return avoided_.count(reads_.predicates.evaluation(action_predicate_, {execution})) > 0;
}

}  // namespace fetchworld::agent
