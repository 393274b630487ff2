#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

#include "agent/mining/PatternMiner.h"
#include "agent/mining/PatternRecords.h"
#include "agent/pln/Formulas.h"
#include "agent/pln/TemporalFormulas.h"

// The miner's proposals and their weighing: new patterns from what preceded
// a target, replayed over the stored timeline; a pattern's truth value, its
// gain over the base rate, lift and redundancy; what survives as an implication.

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

PatternMiner::Pattern& PatternMiner::baseOf(Handle target) {
  auto& base = base_[target];
  if (!base) {
    base = std::make_unique<Pattern>();
    base->target = target;
  }
  return *base;
}

PatternMiner::Pattern* PatternMiner::create(std::vector<Handle> elements, Handle target) {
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

void PatternMiner::replay(const std::vector<Pattern*>& patterns, Handle target) {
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

void PatternMiner::propose(Handle target, double start) {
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
  const bool by_action_only =
      std::find(options_.action_targets.begin(), options_.action_targets.end(),
                predicateOf(target)) != options_.action_targets.end();
  // An antecedent of context_for: whether it may be in this target's context.
  const auto& context_for = options_.context_for;
  auto contextual = [&](Handle atom) { return context_for.find(predicateOf(atom)); };
  auto allowed = [&](Handle atom) {
    const auto it = contextual(atom);
    return it == context_for.end() ||
           std::find(it->second.begin(), it->second.end(), predicateOf(target)) != it->second.end();
  };
  const auto& onset_for = options_.onset_for;
  for (const Event* action : recent) {
    if (by_action_only && !isAction(action->atom)) continue;
    if (!isAction(action->atom) && contextual(action->atom) != context_for.end()) continue;
    const auto onset_targets = onset_for.find(predicateOf(action->atom));
    const bool acts = isAction(action->atom) || onset_targets != onset_for.end();
    if (onset_targets != onset_for.end() &&
        std::find(onset_targets->second.begin(), onset_targets->second.end(),
                  predicateOf(target)) == onset_targets->second.end()) {
      continue;
    }
    // The context: what held as the last event (an action, or a state's onset)
    // began, latest onset kept first.
    std::vector<const Event*> context;
    const auto around = events_.between(action->start - options_.context_gap,
                                        action->start + options_.simultaneity);
    for (auto it = around.rbegin(); it != around.rend(); ++it) {
      const Event* e = *it;
      if (e->atom == target || e->atom == action->atom || isAction(e->atom) ||
          !isAntecedent(e->atom) || !allowed(e->atom) || onsetOnly(e->atom)) {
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
    if (!acts) context.clear();
    const int n = static_cast<int>(context.size());
    // One such antecedent (a relation) in a context at most: where one thing
    // lies is the context of what is done next, and combinations of them are
    // more than the few cases of a reward can tell apart.
    unsigned relations = 0;
    for (int i = 0; i < n; ++i) {
      if (contextual(context[i]->atom) != context_for.end()) relations |= 1u << i;
    }
    for (int mask = 0; mask < (1 << n); ++mask) {
      if (__builtin_popcount(static_cast<unsigned>(mask)) > options_.max_length - 1) continue;
      if (__builtin_popcount(static_cast<unsigned>(mask) & relations) > 1) continue;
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

const PatternMiner::ElementFrame& PatternMiner::elementFrame(Handle element) {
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

void PatternMiner::weighConjunction(Pattern& p, double strength, int min_count) {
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

void PatternMiner::evaluate(Pattern& p) {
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

double PatternMiner::rateOf(const Pattern& base) {
  return base.resolved == 0 ? 0.0 : base.weight_sum / static_cast<double>(base.resolved);
}

double PatternMiner::baseStrength(Handle target) const {
  auto it = base_.find(target);
  return it == base_.end() ? 0.0 : rateOf(*it->second);
}

std::vector<const MinedPattern*> PatternMiner::surviving() const {
  std::vector<const MinedPattern*> out;
  for (const auto& p : patterns_) {
    if (p->surviving) out.push_back(p.get());
  }
  return out;
}

std::vector<const MinedPattern*> PatternMiner::candidates(Handle target) const {
  std::vector<const MinedPattern*> out;
  if (auto it = by_target_.find(target); it != by_target_.end()) {
    for (const Pattern* p : it->second) out.push_back(p);
  }
  return out;
}

const MinedPattern* PatternMiner::find(const std::vector<Handle>& elements, Handle target) const {
  for (const auto& p : patterns_) {
    if (p->target == target && p->elements == elements) {
      return p.get();
    }
  }
  return nullptr;
}

}  // namespace fetchworld::agent
