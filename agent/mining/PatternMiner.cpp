#include "agent/mining/PatternMiner.h"
#include "agent/mining/PatternRecords.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

#include "agent/pln/Formulas.h"
#include "agent/pln/TemporalFormulas.h"

namespace fetchworld::agent {

PatternMiner::PatternMiner(AtomSpace& space, EventStore& events, MinerOptions options)
    : space_(space), events_(events), options_(std::move(options)) {
  events_.subscribe([this](const Event& e, EventStore::Change c) { onEvent(e, c); });
}

PatternMiner::~PatternMiner() = default;

double PatternMiner::horizon() const {
  return options_.k * (1.0 / options_.min_weight - 1.0);
}

bool PatternMiner::isAction(Handle atom) const {
  const std::string& p = predicateOf(atom);
  return std::find(options_.actions.begin(), options_.actions.end(), p) != options_.actions.end();
}

PatternMiner::Key PatternMiner::keyOf(Handle target, std::vector<Handle> elements) const {
  if (elements.size() > 2) std::sort(elements.begin(), elements.end() - 1);
  return {target, std::move(elements)};
}

bool PatternMiner::inContext(const Event& e, double t) const {
  const double sim = options_.simultaneity;
  if (e.start > t + sim) return false;
  // An instant counts for a while; a state only while it holds (one that ended
  // as the action began was ended by what came before).
  if (!e.open && e.end == e.start) return e.start >= t - options_.context_gap;
  return e.open || e.end > t + sim;
}

bool PatternMiner::contextHolds(const Pattern& p, double t) const {
  for (std::size_t i = 0; i + 1 < p.elements.size(); ++i) {
    const auto events =
        events_.of(p.elements[i], t - options_.context_gap, t + options_.simultaneity);
    if (std::none_of(events.begin(), events.end(),
                     [&](const Event* e) { return inContext(*e, t); })) {
      return false;
    }
  }
  return true;
}

const std::string& PatternMiner::predicateOf(Handle atom) const {
  static const std::string none;
  // (No atom: a base-rate moment.)
  if (!atom || space_.type(atom) != AtomType::kEvaluationLink) return none;
  const Handle p = space_.outgoing(atom, 0);
  return space_.isNode(p) ? space_.name(p) : none;
}

bool PatternMiner::isTarget(Handle atom) const {
  const std::string& p = predicateOf(atom);
  return std::find(options_.targets.begin(), options_.targets.end(), p) != options_.targets.end();
}

bool PatternMiner::isAntecedent(Handle atom) const {
  if (options_.antecedents.empty()) return true;
  const std::string& p = predicateOf(atom);
  return std::find(options_.antecedents.begin(), options_.antecedents.end(), p) !=
         options_.antecedents.end();
}

bool PatternMiner::holdsAlready(Handle target, double t) const {
  for (const Event* e : events_.of(target, t, t)) {
    if (e->start < t - options_.simultaneity && (e->open || e->end > t)) return true;
  }
  return false;
}

void PatternMiner::addInstance(Pattern& p, const Event& last, double activation) {
  // A target that already holds cannot begin: the occurrence says nothing of
  // whether the antecedent brings it about.
  if (holdsAlready(p.target, activation)) return;
  ++p.occurrences;
  Instance i{activation, last.seq, last.end, last.open, isAction(last.atom)};
  // A target that started in this same instant follows at once; but not an
  // action: it was sent in answer to the percept that brought the target.
  auto t = last_target_start_.find(p.target);
  if (!i.acts && t != last_target_start_.end() &&
      std::abs(t->second - activation) <= options_.simultaneity) {
    p.weight_sum += 1.0;
    ++p.resolved;
    p.recent_weight += 1.0;
    p.recent_count += 1.0;
    return;
  }
  p.pending.push_back(i);
  // (A base-rate pattern has no elements: no action cuts its moments off.)
  if (!p.awaiting && !p.elements.empty()) {
    p.awaiting = true;
    awaiting_.push_back(&p);
  }
}

void PatternMiner::step(Pattern& p, const Event& e) {
  if (e.atom == p.elements.back() && contextHolds(p, e.start)) addInstance(p, e, e.start);
}

void PatternMiner::resolveTarget(Pattern& p, double t) {
  auto it = p.pending.begin();
  while (it != p.pending.end()) {
    if (it->activation > t + options_.simultaneity) {
      ++it;
      continue;
    }
    // What comes within a percept of the end comes at once: perception samples time.
    const double seen = t - options_.latency;
    const double w = (it->open || seen <= it->end)
                         ? 1.0
                         : pln::timeWeight({it->activation, it->end}, {seen, seen}, options_.k);
    p.weight_sum += w;
    ++p.resolved;
    p.recent_weight += w;
    p.recent_count += 1.0;
    it = p.pending.erase(it);
  }
}

void PatternMiner::expire(Pattern& p, double now) {
  auto it = p.pending.begin();
  while (it != p.pending.end()) {
    if (!it->open && now - it->end > horizon()) {
      ++p.resolved;  // the target did not follow: evidence against
      p.recent_count += 1.0;
      it = p.pending.erase(it);
    } else {
      ++it;
    }
  }
}

void PatternMiner::cutOff(Pattern& p, double action_end) {
  auto it = p.pending.begin();
  while (it != p.pending.end()) {
    // An action counts from when it ended; a state or an instant from when it began.
    const bool after = it->acts ? !it->open && it->end < action_end - options_.simultaneity
                                : it->activation < action_end - options_.simultaneity;
    if (after) {
      ++p.resolved;
      p.recent_count += 1.0;
      it = p.pending.erase(it);
    } else {
      ++it;
    }
  }
}

void PatternMiner::cutOffPending(double action_end) {
  for (Pattern* p : awaiting_) cutOff(*p, action_end);
  std::erase_if(awaiting_, [](Pattern* p) {
    if (!p->pending.empty()) return false;
    p->awaiting = false;
    return true;
  });
}

void PatternMiner::notePersistence(const Event& action) {
  const double sim = options_.simultaneity;
  for (const Event* s : events_.between(action.start, action.start)) {
    if (s->atom == action.atom || isAction(s->atom) || !isAntecedent(s->atom) ||
        onsetOnly(s->atom)) {
      continue;
    }
    if (!s->open && s->end == s->start) continue;  // an instant: nothing to keep
    if (!inContext(*s, action.start)) continue;
    Persistence& p = persistence_[{s->atom, action.atom}];
    p.held += 1;
    if (s->open || s->end >= action.end - sim) p.kept += 1;
    if (p.held < options_.min_count) continue;
    if (!p.implication) {
      const Handle seq = space_.addLink(AtomType::kSequentialAndLink, {s->atom, action.atom});
      p.implication = space_.addLink(AtomType::kPredictiveImplicationLink, {seq, s->atom});
      p.prior = space_.truthValue(p.implication);  // loaded from a save, if any
    }
    const TruthValue tv = TruthValue::fromCount(p.kept / p.held, p.held);
    space_.setTruthValue(p.implication, p.prior.isUnknown() ? tv : pln::revision(p.prior, tv, 0.0));
  }
}

void PatternMiner::onEvent(const Event& e, EventStore::Change change) {
  now_ = std::max(now_, e.start);
  if (change == EventStore::Change::kEnded) {
    if (isAction(e.atom)) {
      // A frame's reward comes before its actions' ends: what this action
      // ended in time for is settled already.
      cutOffPending(e.end);
      notePersistence(e);
    }
    auto it = by_element_.find(e.atom);
    if (it == by_element_.end()) return;
    for (Pattern* p : it->second) {
      for (Instance& i : p->pending) {
        if (i.seq == e.seq) {
          i.end = e.end;
          i.open = false;
        }
      }
    }
    return;
  }
  ++stats_.events;
  // What follows a new action is that action's to claim (a frame's
  // percepts come before the agent's next command).
  if (isAction(e.atom)) cutOffPending(e.start);
  if (isTarget(e.atom)) {
    last_target_start_[e.atom] = e.start;
    if (auto it = by_target_.find(e.atom); it != by_target_.end()) {
      for (Pattern* p : it->second) resolveTarget(*p, e.start);
    }
    if (auto b = base_.find(e.atom); b != base_.end()) resolveTarget(*b->second, e.start);
    new_targets_.emplace_back(e.atom, e.start);
  }
  if (auto it = by_element_.find(e.atom); it != by_element_.end()) {
    for (Pattern* p : it->second) {
      if (!p->rejected) step(*p, e);
    }
  }
}

Handle PatternMiner::antecedentAtom(const MinedPattern& p) {
  if (p.elements.size() == 1) return p.elements[0];
  return space_.addLink(AtomType::kSequentialAndLink, p.elements);
}

void PatternMiner::advance(double now) {
  now_ = std::max(now_, now);
  // Random moments for the base rate of each target seen so far.
  while (next_base_sample_ <= now) {
    for (auto& [target, base] : base_) {
      Event moment;
      moment.start = moment.end = next_base_sample_;
      addInstance(*base, moment, next_base_sample_);
    }
    next_base_sample_ += options_.base_sample_period;
  }
  auto targets = std::move(new_targets_);
  new_targets_.clear();
  for (const auto& [target, start] : targets) {
    baseOf(target);  // its random moments from now on
    propose(target, start);
  }
  for (auto& [target, base] : base_) {
    expire(*base, now);
    if (base->resolved > 0)
      base->tv = TruthValue::fromCount(base->weight_sum / base->resolved, base->resolved);
  }
  const double fade = options_.evidence_half_life > 0
                          ? std::exp2(-(now - last_advance_) / options_.evidence_half_life)
                          : 1.0;
  last_advance_ = now;
  ++frame_;
  span_ = std::max(1.0, events_.lastTime() - events_.firstTime());
  for (auto& p : patterns_) {
    if (p->rejected) continue;
    p->recent_weight *= fade;
    p->recent_count *= fade;
    expire(*p, now);
    evaluate(*p);
  }
}

}  // namespace fetchworld::agent
