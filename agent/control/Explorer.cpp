#include "agent/control/Explorer.h"

namespace fetchworld::agent {

Explorer::Explorer(ExplorationOptions options, Reads reads, std::string action_predicate)
    : options_(options), reads_(reads), action_predicate_(std::move(action_predicate)) {}

std::optional<Intent> Explorer::explore(double now,
                                        const std::function<bool(const Intent&)>& avoided) {
  if (!due(now)) return std::nullopt;
  const ObjectRecognizer& objects = reads_.objects;
  std::vector<const PerceivedObject*> candidates;
  for (const auto& o : objects.objects()) candidates.push_back(&o);
  std::vector<const ActionDefinition*> applicable;
  for (const auto& a : reads_.actions.all()) {
    if (a.argument == ActionDefinition::Argument::kObject && candidates.empty()) continue;
    if (a.argument == ActionDefinition::Argument::kHeld && !objects.held()) continue;
    applicable.push_back(&a);
  }
  if (applicable.empty()) return std::nullopt;
  // What leads to what is to be avoided is not tried; a few draws find another.
  for (int attempt = 0; attempt < 8; ++attempt) {
    auto intent = draw(applicable, candidates, now);
    if (!intent || !avoided(*intent)) return intent;
  }
  return std::nullopt;
}

const PerceivedObject* Explorer::salientObject(double now) const {
  const auto& salient = reads_.attention.salient();
  for (auto it = salient.rbegin(); it != salient.rend(); ++it) {
    if (now - it->second > options_.salience_memory) break;
    const PerceivedObject* m = reads_.objects.find(it->first);
    if (m && m != reads_.objects.held()) return m;
  }
  return nullptr;
}

std::optional<Intent> Explorer::draw(const std::vector<const ActionDefinition*>& applicable,
                                     const std::vector<const PerceivedObject*>& candidates,
                                     double now) {
  std::mt19937_64& rng = reads_.rng;
  const ActionDefinition& action = *applicable[rng() % applicable.size()];
  const PerceivedObject* object = nullptr;
  if (action.argument == ActionDefinition::Argument::kHeld) {
    object = reads_.objects.held();
  } else if (action.argument == ActionDefinition::Argument::kObject) {
    if (options_.novelty == 0) {
      object = candidates[rng() % candidates.size()];
    } else {
      // What was tried least here weighs most.
      const std::vector<Handle> context = reads_.present.tryContext(now, action_predicate_);
      std::vector<double> weights;
      for (const PerceivedObject* o : candidates) {
        const Handle h = findExecution(reads_.space, action.name, {o->name});
        weights.push_back(h ? tries_.novelty(context, h, options_.novelty) : 1.0);
      }
      object =
          candidates[std::discrete_distribution<std::size_t>(weights.begin(), weights.end())(rng)];
    }
    // Attention goes to what moved or made a sound last, unless it is in hand.
    if (std::uniform_real_distribution<double>(0, 1)(rng) < options_.salience) {
      if (const PerceivedObject* m = salientObject(now)) object = m;
    }
  }
  return intentFor(action, object, reads_.space, reads_.predicates, rng);
}

void Explorer::acted(double time, Handle execution, bool started) {
  if (started && options_.novelty > 0) {
    tries_.tried(reads_.present.tryContext(time, action_predicate_), execution);
  }
  last_action_time_ = time;
}

}  // namespace fetchworld::agent
