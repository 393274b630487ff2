#include "agent/mining/SchematicMiner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

#include "agent/pln/Formulas.h"
#include "agent/pln/TemporalFormulas.h"

namespace fetchworld::agent {

const char* shortfallText(MinedPattern::Shortfall shortfall) {
  switch (shortfall) {
    case MinedPattern::Shortfall::kNone:
      return "an implication";
    case MinedPattern::Shortfall::kTooFewCases:
      return "too few cases";
    case MinedPattern::Shortfall::kNoGain:
      return "too little over the base rate";
    case MinedPattern::Shortfall::kRedundant:
      return "redundant";
    case MinedPattern::Shortfall::kLowLift:
      return "lift under min_lift";
  }
  return "?";
}

struct SchematicMiner::Instance {
  double activation = 0;  // when the antecedent became true (its last event started)
  std::uint64_t seq = 0;  // that last event
  double end = 0;
  bool open = false;
  bool acts = false;  // the last event is one of the agent's actions
};

struct SchematicMiner::Pattern : MinedPattern {
  std::vector<Instance> pending;
  bool awaiting = false;  // listed in awaiting_
  // For each context element, the known pattern without it (null: none yet),
  // looked up again only when patterns were added since (patterns_seen).
  std::vector<const Pattern*> parts;
  std::size_t patterns_seen = 0;
  bool single_case = false;       // its target is one of single_case_targets
  const Pattern* base = nullptr;  // its target's random moments (the base rate)
};

SchematicMiner::SchematicMiner(AtomSpace& space, EventStore& events, MinerOptions options)
    : space_(space), events_(events), options_(std::move(options)) {
  events_.subscribe([this](const Event& e, EventStore::Change c) { onEvent(e, c); });
}

SchematicMiner::~SchematicMiner() = default;

double SchematicMiner::horizon() const {
  return options_.k * (1.0 / options_.min_weight - 1.0);
}

bool SchematicMiner::isAction(Handle atom) const {
  const std::string& p = predicateOf(atom);
  return std::find(options_.actions.begin(), options_.actions.end(), p) != options_.actions.end();
}

SchematicMiner::Key SchematicMiner::keyOf(Handle target, std::vector<Handle> elements) const {
  if (elements.size() > 2) std::sort(elements.begin(), elements.end() - 1);
  return {target, std::move(elements)};
}

bool SchematicMiner::inContext(const Event& e, double t) const {
  const double sim = options_.simultaneity;
  if (e.start > t + sim) return false;
  // An instant counts for a while; a state only while it holds (one that ended
  // as the action began was ended by what came before).
  if (!e.open && e.end == e.start) return e.start >= t - options_.context_gap;
  return e.open || e.end > t + sim;
}

bool SchematicMiner::contextHolds(const Pattern& p, double t) const {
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

const std::string& SchematicMiner::predicateOf(Handle atom) const {
  static const std::string none;
  // (No atom: a base-rate moment.)
  if (!atom || space_.type(atom) != AtomType::kEvaluationLink) return none;
  const Handle p = space_.outgoing(atom, 0);
  return space_.isNode(p) ? space_.name(p) : none;
}

bool SchematicMiner::isTarget(Handle atom) const {
  const std::string& p = predicateOf(atom);
  return std::find(options_.targets.begin(), options_.targets.end(), p) != options_.targets.end();
}

bool SchematicMiner::isAntecedent(Handle atom) const {
  if (options_.antecedents.empty()) return true;
  const std::string& p = predicateOf(atom);
  return std::find(options_.antecedents.begin(), options_.antecedents.end(), p) !=
         options_.antecedents.end();
}

bool SchematicMiner::holdsAlready(Handle target, double t) const {
  for (const Event* e : events_.of(target, t, t)) {
    if (e->start < t - options_.simultaneity && (e->open || e->end > t)) return true;
  }
  return false;
}

void SchematicMiner::addInstance(Pattern& p, const Event& last, double activation) {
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

void SchematicMiner::step(Pattern& p, const Event& e) {
  if (e.atom == p.elements.back() && contextHolds(p, e.start)) addInstance(p, e, e.start);
}

void SchematicMiner::resolveTarget(Pattern& p, double t) {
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

void SchematicMiner::expire(Pattern& p, double now) {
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

void SchematicMiner::cutOff(Pattern& p, double action_end) {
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

void SchematicMiner::cutOffPending(double action_end) {
  for (Pattern* p : awaiting_) cutOff(*p, action_end);
  std::erase_if(awaiting_, [](Pattern* p) {
    if (!p->pending.empty()) return false;
    p->awaiting = false;
    return true;
  });
}

void SchematicMiner::notePersistence(const Event& action) {
  const double sim = options_.simultaneity;
  for (const Event* s : events_.between(action.start, action.start)) {
    if (s->atom == action.atom || isAction(s->atom) || !isAntecedent(s->atom)) continue;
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

void SchematicMiner::onEvent(const Event& e, EventStore::Change change) {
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

SchematicMiner::Pattern& SchematicMiner::baseOf(Handle target) {
  auto& base = base_[target];
  if (!base) {
    base = std::make_unique<Pattern>();
    base->target = target;
  }
  return *base;
}

SchematicMiner::Pattern* SchematicMiner::create(std::vector<Handle> elements, Handle target) {
  if (known_.count(keyOf(target, elements))) return nullptr;
  if (patterns_.size() >= options_.max_patterns) return nullptr;
  auto p = std::make_unique<Pattern>();
  p->elements = std::move(elements);
  p->target = target;
  const auto& single = options_.single_case_targets;
  p->single_case = std::find(single.begin(), single.end(), predicateOf(target)) != single.end();
  p->base = &baseOf(target);
  Pattern& ref = *p;
  known_[keyOf(target, ref.elements)] = &ref;
  patterns_.push_back(std::move(p));
  std::vector<Handle> distinct = ref.elements;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  for (Handle h : distinct) by_element_[h].push_back(&ref);
  by_target_[target].push_back(&ref);
  ++stats_.candidates;
  return &ref;
}

void SchematicMiner::replay(const std::vector<Pattern*>& patterns, Handle target) {
  if (patterns.empty()) return;
  // The stored past, as if the patterns had been followed from the start.
  const auto saved = last_target_start_;
  last_target_start_.clear();
  // The ends of the actions started so far, earliest on top.
  std::priority_queue<double, std::vector<double>, std::greater<>> ends;
  double cut = -1e300;
  // Each pattern is followed on its own: through the events of its elements,
  // and while it awaits its target (the patterns listed in `active`).
  std::unordered_map<Handle, std::vector<Pattern*>> of_atom;
  for (Pattern* p : patterns) {
    for (Handle h : p->elements) {
      auto& list = of_atom[h];
      if (list.empty() || list.back() != p) list.push_back(p);
    }
  }
  std::vector<Pattern*> active;
  // What had expired by the previous event is expired only when it matters,
  // as the target comes (and at the end): an occurrence cut off by an action
  // instead counts the same, a failure.
  double previous = -1e300;
  for (const Event& e : events_.events()) {
    // A target in the frame an action ended came before that end, as online.
    bool later = false;
    while (!ends.empty() && ends.top() < e.start - options_.simultaneity) {
      cut = std::max(cut, ends.top());
      ends.pop();
      later = true;
    }
    const bool action = isAction(e.atom);
    for (Pattern* p : active) {
      if (later) cutOff(*p, cut);
      if (action) cutOff(*p, e.start);
    }
    if (action && !e.open) ends.push(e.end);
    if (e.atom == target) {
      for (Pattern* p : active) {
        expire(*p, previous);
        resolveTarget(*p, e.start);
      }
      last_target_start_[target] = e.start;
    }
    if (later || action || e.atom == target) {
      std::erase_if(active, [](Pattern* p) { return p->pending.empty(); });
    }
    if (auto it = of_atom.find(e.atom); it != of_atom.end()) {
      for (Pattern* p : it->second) {
        // The event as it was then: open only if it still is.
        step(*p, e);
        if (!p->pending.empty() && std::find(active.begin(), active.end(), p) == active.end()) {
          active.push_back(p);
        }
      }
    }
    previous = e.start;
  }
  for (Pattern* p : active) expire(*p, previous);
  last_target_start_ = saved;
}

void SchematicMiner::propose(Handle target, double start) {
  // The latest distinct antecedent events up to the target's start.
  std::vector<const Event*> recent;
  std::vector<Handle> seen;
  const auto window = events_.between(start - options_.lookback, start);
  for (auto it = window.rbegin(); it != window.rend(); ++it) {
    const Event* e = *it;
    if (e->start > start || e->atom == target) continue;
    if (!isAntecedent(e->atom)) continue;
    if (std::find(seen.begin(), seen.end(), e->atom) != seen.end()) continue;
    seen.push_back(e->atom);
    recent.push_back(e);
    if (static_cast<int>(recent.size()) >= options_.max_recent) break;
  }
  std::reverse(recent.begin(), recent.end());  // in order of start
  std::vector<Pattern*> created;
  for (const Event* action : recent) {
    // The context: what held as the last event (an action, or a state's onset)
    // began, latest onset kept first.
    std::vector<const Event*> context;
    const auto around = events_.between(action->start - options_.context_gap,
                                        action->start + options_.simultaneity);
    for (auto it = around.rbegin(); it != around.rend(); ++it) {
      const Event* e = *it;
      if (e->atom == target || e->atom == action->atom || isAction(e->atom) ||
          !isAntecedent(e->atom)) {
        continue;
      }
      if (!inContext(*e, action->start)) continue;
      if (std::any_of(context.begin(), context.end(),
                      [&](const Event* c) { return c->atom == e->atom; })) {
        continue;
      }
      context.push_back(e);
      if (static_cast<int>(context.size()) >= options_.max_recent) break;
    }
    std::sort(context.begin(), context.end(),
              [](const Event* a, const Event* b) { return a->start < b->start; });
    // A state's onset stands alone: with a context it would take the credit
    // of the action that brought it about (the ball landing near the agent
    // as it drops it where the drop is rewarded).
    if (!isAction(action->atom)) context.clear();
    const int n = static_cast<int>(context.size());
    for (int mask = 0; mask < (1 << n); ++mask) {
      if (__builtin_popcount(static_cast<unsigned>(mask)) > options_.max_length - 1) continue;
      std::vector<Handle> elements;
      for (int i = 0; i < n; ++i) {
        if (mask & (1 << i)) elements.push_back(context[i]->atom);
      }
      elements.push_back(action->atom);
      if (Pattern* p = create(std::move(elements), target)) created.push_back(p);
    }
  }
  replay(created, target);
}

const SchematicMiner::ElementFrame& SchematicMiner::elementFrame(Handle element) {
  const std::size_t i = element.index();
  if (i >= element_frames_.size()) element_frames_.resize(i + 1);
  ElementFrame& f = element_frames_[i];
  if (f.frame == frame_) return f;
  f.frame = frame_;
  const EventSummary& s = events_.summary(element);
  f.count = static_cast<double>(s.count);
  f.chance = std::min(1.0, (s.duration + f.count * options_.max_gap) / span_);
  double held = s.duration;
  // The open event counts up to now.
  if (const Event* e = events_.latest(element); e && e->open) {
    held += events_.lastTime() - e->start;
  }
  f.holding_share = std::min(1.0, held / span_);
  return f;
}

void SchematicMiner::weighConjunction(Pattern& p, double strength, int min_count) {
  auto chance = [&](Handle e) { return elementFrame(e).chance; };
  p.lift = 1e300;
  p.redundant = false;
  // The action stays: only the context is split.
  const std::size_t splittable = p.elements.size() - 1;
  if (p.parts.size() != splittable) p.parts.assign(splittable, nullptr);
  const bool look_up = p.patterns_seen != patterns_.size();
  p.patterns_seen = patterns_.size();
  // The elements but the i-th.
  auto rest = [&](std::size_t i) {
    std::vector<Handle> r = p.elements;
    r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
    return r;
  };
  for (std::size_t i = 0; i < splittable; ++i) {
    if (!p.parts[i] && look_up) {
      if (auto it = known_.find(keyOf(p.target, rest(i))); it != known_.end()) {
        p.parts[i] = it->second;
      }
    }
    // The first element of the rest, and how many the rest has.
    const std::size_t first = i == 0 ? 1 : 0;
    const Handle rest_first = p.elements[first];
    const std::size_t rest_size = p.elements.size() - 1;
    double rest_occurrences;
    if (p.parts[i]) {
      const Pattern& part = *p.parts[i];
      rest_occurrences = static_cast<double>(part.occurrences);
      // Without this element it predicts as well: the element adds nothing;
      // unless the rest was never seen without it (a precondition, as far
      // as experience goes: an object is only ever dropped while held). An
      // element that holds nearly all the time (the word of a teacher who
      // says one word) is no precondition: the rest is seldom without it by chance.
      const bool precondition =
          part.occurrences <= p.occurrences &&
          elementFrame(p.elements[i]).holding_share <= options_.max_precondition_share;
      if (static_cast<int>(part.resolved) >= min_count && !precondition &&
          strength - part.weight_sum / static_cast<double>(part.resolved) <
              options_.min_improvement) {
        p.redundant = true;
      }
    } else if (rest_size == 1) {
      rest_occurrences = elementFrame(rest_first).count;
    } else {
      // Not followed: its parts taken as independent.
      rest_occurrences = elementFrame(rest_first).count;
      for (std::size_t j = 0; j < p.elements.size(); ++j) {
        if (j != i && j != first) rest_occurrences *= chance(p.elements[j]);
      }
    }
    const double expected = std::max(rest_occurrences * chance(p.elements[i]), 1e-9);
    p.lift = std::min(p.lift, static_cast<double>(p.occurrences) / expected);
  }
}

void SchematicMiner::evaluate(Pattern& p) {
  if (p.resolved == 0 || p.rejected) return;
  const int min_count = p.single_case ? 1 : options_.min_count;
  const double strength = p.weight_sum / static_cast<double>(p.resolved);
  // The knowledge says what holds lately: older evidence fades (a teacher
  // may change what it rewards).
  p.tv = options_.evidence_half_life > 0 && p.recent_count > 0
             ? TruthValue::fromCount(p.recent_weight / p.recent_count, p.recent_count)
             : TruthValue::fromCount(strength, static_cast<double>(p.resolved));
  const double base = rateOf(*p.base);
  const double gain = strength - base;
  // The weights as Bernoulli trials at the base rate: the standard error at this count.
  const double error =
      std::sqrt(std::max(base * (1 - base), 0.01) / static_cast<double>(p.resolved));
  // The cheap tests first: the context is weighed only for a pattern that passes them.
  using Shortfall = MinedPattern::Shortfall;
  if (static_cast<int>(p.resolved) < min_count) {
    p.shortfall = Shortfall::kTooFewCases;
  } else if (gain < options_.min_gain || gain < options_.min_z * error) {
    p.shortfall = Shortfall::kNoGain;
  } else if (p.elements.size() > 1 && (weighConjunction(p, strength, min_count), p.redundant)) {
    p.shortfall = Shortfall::kRedundant;
  } else if (p.elements.size() > 1 && p.lift < options_.min_lift) {
    p.shortfall = Shortfall::kLowLift;
  } else {
    p.shortfall = Shortfall::kNone;
  }
  p.surviving = p.shortfall == Shortfall::kNone;
  if (p.surviving && !p.implication) {
    p.implication =
        space_.addLink(AtomType::kPredictiveImplicationLink, {antecedentAtom(p), p.target});
    // Known already (loaded from a save): that evidence adds to this run's.
    p.prior = space_.truthValue(p.implication);
    ++stats_.implications;
  }
  if (p.implication) {
    // The evidence stays in the atom, surviving or not.
    space_.setTruthValue(p.implication,
                         p.prior.isUnknown() ? p.tv : pln::revision(p.prior, p.tv, 0.0));
  }
  // Clearly unpredictive after plenty of evidence: stop following it. Not
  // for a single-case target: what a teacher rewards can change (a reversal
  // rewards a drop by the crate that never paid before), and one case of it
  // must still be able to make an implication.
  if (!p.implication && !p.single_case && static_cast<int>(p.resolved) >= 4 * options_.min_count &&
      gain < options_.min_gain / 2) {
    p.rejected = true;
    p.pending.clear();
  }
}

Handle SchematicMiner::antecedentAtom(const MinedPattern& p) {
  if (p.elements.size() == 1) return p.elements[0];
  return space_.addLink(AtomType::kSequentialAndLink, p.elements);
}

void SchematicMiner::advance(double now) {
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

double SchematicMiner::rateOf(const Pattern& base) {
  return base.resolved == 0 ? 0.0 : base.weight_sum / static_cast<double>(base.resolved);
}

double SchematicMiner::baseStrength(Handle target) const {
  auto it = base_.find(target);
  return it == base_.end() ? 0.0 : rateOf(*it->second);
}

std::vector<const MinedPattern*> SchematicMiner::surviving() const {
  std::vector<const MinedPattern*> out;
  for (const auto& p : patterns_) {
    if (p->surviving) out.push_back(p.get());
  }
  return out;
}

std::vector<const MinedPattern*> SchematicMiner::candidates(Handle target) const {
  std::vector<const MinedPattern*> out;
  if (auto it = by_target_.find(target); it != by_target_.end()) {
    for (const Pattern* p : it->second) out.push_back(p);
  }
  return out;
}

const MinedPattern* SchematicMiner::find(const std::vector<Handle>& elements, Handle target) const {
  for (const auto& p : patterns_) {
    if (p->target == target && p->elements == elements) {
      return p.get();
    }
  }
  return nullptr;
}

}  // namespace fetchworld::agent
