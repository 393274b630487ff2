#include "agent/perception/PerceptualPredicates.h"

#include <algorithm>

#include "common/ConfigReader.h"
#include "common/WireGeometry.h"

namespace fetchworld::agent {
namespace {

struct SourceName {
  const char* name;
  PredicateSource source;
};
constexpr SourceName kSources[] = {
    {"near_self", PredicateSource::kNearSelf},
    {"near_objects", PredicateSource::kNearObjects},
    {"carried", PredicateSource::kCarried},
    {"holding", PredicateSource::kHolding},
    {"moving", PredicateSource::kMoving},
    {"self_moving", PredicateSource::kSelfMoving},
    {"heard", PredicateSource::kHeard},
    {"heard_last", PredicateSource::kHeardLast},
    {"reward", PredicateSource::kReward},
    {"punishment", PredicateSource::kPunishment},
    {"action_tried", PredicateSource::kActionTried},
    {"action_done", PredicateSource::kActionDone},
    {"action_running", PredicateSource::kActionRunning},
};

}  // namespace

const PredicateDefinition* PredicateSet::bySource(PredicateSource s) const {
  for (const auto& p : predicates) {
    if (p.source == s) return &p;
  }
  return nullptr;
}

PredicateSet PredicateSet::parse(const std::string& json_text, const std::string& source) {
  const nlohmann::json doc = ConfigReader::parseObject(json_text, source);
  const ConfigReader r(doc, source);
  r.allowOnly({"comment", "self", "predicates"});
  PredicateSet set;
  set.self = r.string("self", set.self);
  std::vector<std::string> names;
  for (const auto& s : kSources) names.push_back(s.name);
  for (const ConfigReader& p : r.array("predicates")) {
    p.allowOnly({"name", "source", "distance", "speed", "attention"});
    PredicateDefinition d;
    d.name = p.string("name");
    if (d.name.empty()) p.fail("name", "expected a non-empty name");
    const std::string src = p.choice("source", names);
    for (const auto& s : kSources) {
      if (src == s.name) d.source = s.source;
    }
    // Nearness comes at several distances (within reach, near); every other
    // sensor grounds one predicate.
    const bool distances =
        d.source == PredicateSource::kNearSelf || d.source == PredicateSource::kNearObjects;
    if (!distances && set.bySource(d.source))
      p.fail("source", "'" + src + "' is already grounded by another predicate");
    for (const auto& other : set.predicates) {
      if (other.name == d.name) p.fail("name", "'" + d.name + "' is defined twice");
    }
    // A threshold is part of what the predicate means: each definition states its own.
    if (distances) d.threshold = p.number("distance");
    if (d.source == PredicateSource::kMoving || d.source == PredicateSource::kSelfMoving) {
      d.threshold = p.number("speed");
    }
    if (d.source == PredicateSource::kNearObjects) {
      d.relation.distance = d.threshold;
      d.relation.attention_seconds = p.number("attention", d.relation.attention_seconds);
      if (!(d.relation.attention_seconds > 0)) p.fail("attention", "expected seconds > 0");
    } else if (p.has("attention")) {
      p.fail("attention", "only a near_objects predicate has an attention time");
    }
    if (distances && !(d.threshold > 0)) p.fail("distance", "expected metres > 0");
    set.predicates.push_back(std::move(d));
  }
  return set;
}

PredicateSet PredicateSet::load(const std::string& path) {
  return parse(ConfigReader::readFile(path), path);
}

PredicateEvaluator::PredicateEvaluator(PredicateSet predicates, AtomSpace& space,
                                       EventStore& events)
    : predicates_(std::move(predicates)), space_(space), events_(events) {
  self_ = space_.addNode(AtomType::kConceptNode, predicates_.self);
  for (std::size_t i = 0; i < predicates_.predicates.size(); ++i) {
    const PredicateDefinition& d = predicates_.predicates[i];
    if (d.source == PredicateSource::kNearObjects) {
      relations_.push_back({i, ObjectRelations(d.relation), {}});
    }
  }
}

Handle PredicateEvaluator::objectNode(const std::string& name) {
  return space_.addNode(AtomType::kConceptNode, name);
}

Handle PredicateEvaluator::evaluation(const std::string& predicate, std::vector<Handle> arguments) {
  std::vector<Handle> out = {space_.addNode(AtomType::kPredicateNode, predicate)};
  if (arguments.size() > 1) {
    out.push_back(space_.addLink(AtomType::kListLink, std::move(arguments)));
  } else if (arguments.size() == 1) {
    out.push_back(arguments[0]);
  }
  return space_.addLink(AtomType::kEvaluationLink, std::move(out));
}

void PredicateEvaluator::settle(const PredicateDefinition& predicate,
                                const std::unordered_set<Handle>& now_true, double time) {
  auto& was = true_[predicate.name];
  for (Handle h : was) {
    if (!now_true.count(h)) events_.end(h, time);
  }
  for (Handle h : now_true) {
    if (!was.count(h)) events_.begin(h, time);
  }
  was = now_true;
}

void PredicateEvaluator::updateRelations(const wire::Percept& p, const ObjectRecognizer& objects) {
  const double t = p.time();
  for (Relation& relation : relations_) {
    if (p.episode_reset()) {
      relation.source.forget();
      relation.now.clear();
    }
    relation.now = relation.source.update(objects, t, relation.now);
    const PredicateDefinition& d = predicates_.predicates[relation.predicate];
    std::unordered_set<Handle> now;
    for (const auto& [a, b] : relation.now)
      now.insert(evaluation(d.name, {objectNode(a), objectNode(b)}));
    settle(d, now, t);
  }
  if (const auto* d = predicates_.bySource(PredicateSource::kCarried)) {
    std::unordered_set<Handle> now;
    for (const auto& [carrier, thing] : carriedObjects(objects, CarryingOptions{})) {
      now.insert(evaluation(d->name, {objectNode(carrier), objectNode(thing)}));
    }
    settle(*d, now, t);
  }
}

void PredicateEvaluator::update(const wire::Percept& p, const ObjectRecognizer& objects) {
  const double t = p.time();
  // Each object is a ConceptNode; its kind is knowledge about it.
  for (const auto* o : objects.visible()) {
    const Handle kind = space_.addNode(AtomType::kConceptNode, o->kind);
    const Handle is = space_.addLink(AtomType::kInheritanceLink, {objectNode(o->name), kind});
    if (space_.truthValue(is).isUnknown()) space_.setTruthValue(is, {1.0, 0.9});
  }
  const Eigen::Vector3d me = toEigen(p.self().position());
  // With something in hand, near is also measured from the hand: what I carry
  // before me comes first, and a goto ends with it, not my body, by the target.
  const bool carrying = objects.held() && p.self().has_hand();
  const Eigen::Vector3d hand = carrying ? toEigen(p.self().hand()) : me;
  for (const auto& d : predicates_.predicates) {
    if (d.source != PredicateSource::kNearSelf) continue;
    std::unordered_set<Handle> now;
    for (const auto* o : objects.visible()) {
      // What is in hand is held, not near: being near it says nothing then.
      if (o == objects.held()) continue;
      const double distance =
          std::min((o->position - me).head<2>().norm(), (o->position - hand).head<2>().norm());
      if (distance <= d.threshold) now.insert(evaluation(d.name, {self_, objectNode(o->name)}));
    }
    settle(d, now, t);
  }
  updateRelations(p, objects);
  if (const auto* d = predicates_.bySource(PredicateSource::kHolding)) {
    std::unordered_set<Handle> now;
    if (const auto* held = objects.held())
      now.insert(evaluation(d->name, {objectNode(held->name)}));
    settle(*d, now, t);
  }
  if (const auto* d = predicates_.bySource(PredicateSource::kMoving)) {
    std::unordered_set<Handle> now;
    for (const auto* o : objects.visible()) {
      if (o->velocity.norm() > d->threshold) now.insert(evaluation(d->name, {objectNode(o->name)}));
    }
    settle(*d, now, t);
  }
  if (const auto* d = predicates_.bySource(PredicateSource::kSelfMoving)) {
    std::unordered_set<Handle> now;
    if (toEigen(p.self().velocity()).norm() > d->threshold)
      now.insert(evaluation(d->name, {self_}));
    settle(*d, now, t);
  }
  if (const auto* d = predicates_.bySource(PredicateSource::kHeard)) {
    for (const auto& h : p.heard()) events_.instant(evaluation(d->name, {objectNode(h.text())}), t);
  }
  if (const auto* d = predicates_.bySource(PredicateSource::kHeardLast)) {
    // What was said stays the context of what follows, as a command does,
    // until something else is said or the episode is over.
    if (p.episode_reset()) last_heard_ = Handle();
    for (const auto& h : p.heard()) last_heard_ = evaluation(d->name, {objectNode(h.text())});
    std::unordered_set<Handle> now;
    if (last_heard_) now.insert(last_heard_);
    settle(*d, now, t);
  }
  if (const auto* d = predicates_.bySource(PredicateSource::kReward)) {
    for (const auto& r : p.rewards()) {
      if (r.value() > 0) events_.instant(evaluation(d->name, {}), t);
    }
  }
  if (const auto* d = predicates_.bySource(PredicateSource::kPunishment)) {
    for (const auto& r : p.rewards()) {
      if (r.value() < 0) events_.instant(evaluation(d->name, {}), t);
    }
  }
  for (const auto& s : p.statuses()) {
    if (s.state() == wire::ACTION_STARTED) continue;
    auto it = sent_.find(s.request_id());
    if (it == sent_.end()) continue;
    if (it->second.running) events_.end(it->second.running, t);
    if (s.state() == wire::ACTION_DONE) {
      if (const auto* d = predicates_.bySource(PredicateSource::kActionDone)) {
        events_.instant(evaluation(d->name, {it->second.execution}), t);
      }
    }
    sent_.erase(it);
  }
}

void PredicateEvaluator::actionRejected(std::uint64_t request_id, double time) {
  auto it = sent_.find(request_id);
  if (it == sent_.end()) return;
  if (it->second.running) events_.end(it->second.running, time);
  sent_.erase(it);
}

void PredicateEvaluator::actionContinued(std::uint64_t earlier, std::uint64_t request_id) {
  auto it = sent_.find(earlier);
  if (it == sent_.end()) return;
  sent_[request_id] = it->second;
  sent_.erase(earlier);
}

void PredicateEvaluator::actionSent(std::uint64_t request_id, Handle execution, double time) {
  if (const auto* d = predicates_.bySource(PredicateSource::kActionTried)) {
    events_.instant(evaluation(d->name, {execution}), time);
  }
  Sent sent{execution, Handle()};
  if (const auto* d = predicates_.bySource(PredicateSource::kActionRunning)) {
    sent.running = evaluation(d->name, {execution});
    events_.begin(sent.running, time);
  }
  sent_[request_id] = sent;
}

}  // namespace fetchworld::agent
