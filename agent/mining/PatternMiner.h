#pragma once
// The temporal pattern miner of section 4 of the paper, greedy and online, in
// the form of the cognitive schematic, Context & Action => Goal. When a
// target event starts (Reward, holding X, ...), the latest events before it
// propose candidate antecedents: for each of the agent's own actions among
// them, the states and events that held as it began (up to max_length - 1 of
// them), then that action, written SequentialAnd(context..., action); or the
// onset of one state alone (holding X => Reward). Each candidate is then
// followed over the whole timeline (back-filled from the event store, then
// online): every time it occurs the miner waits for the target and weighs the
// wait with w = k / (diff + k), so the strength is the time-weighted frequency
// with which the target followed, and the count is the number of occurrences,
// the times the target did not follow included. An occurrence while a
// persistent target already holds is not counted: the implication says what
// brings the target about.
//
// The context is a set: an occurrence is any start of the action while each
// of its elements holds (or, for an instant, happened within context_gap
// before). It is written in the order in which its states began when the
// pattern was first proposed, which is the order a plan brings them about in.
// Only the action brings the target about, so that a state that merely lasts
// until the target takes no credit for it; and once a later action starts or
// ends, the target is that one's to bring (an earlier occurrence fails), so
// that a step of a habit does not take the credit for the next. What follows
// within `latency` of the end counts as at once: perception samples time a
// percept at a time.
//
// The miner also learns what an action leaves as it was: for each state held
// as an action began, whether it still held as the action ended, written as
// PredictiveImplication(SequentialAnd(state, action), state) once seen
// min_count times (near(me, T) rarely survives a goto to something else;
// holding X survives it). Plans use it to order their steps.
//
// A candidate survives, and becomes a PredictiveImplication in the AtomSpace,
// when it has been seen at least min_count times (once, for the rare
// outcomes of single_case_targets: a first reward is worth trying again),
// predicts the target by at least min_gain better than a random moment does
// (the base rate), by at least min_z standard errors (so that a few lucky
// occurrences do not count), and, with a context, occurs at least min_lift
// times as often as its parts would together by chance: for each way of
// splitting off one context element, the rest's occurrences times the chance
// of that element falling within max_gap of them; and it must predict better,
// by min_improvement, than each of those rests (once they have as many
// occurrences as the target needs), so that an element that adds nothing does
// not make a longer pattern; unless the rest never occurred
// without it (a precondition, as far as experience goes). These tests weigh
// the whole history; the truth value written says what holds lately: with
// evidence_half_life set, older cases count less (a teacher may withdraw a
// reward).

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/events/EventStore.h"
#include "agent/mining/MinerOptions.h"

namespace fetchworld::agent {

struct MinedPattern {
  std::vector<Handle> elements;  // the context, then the action; or one state's onset
  Handle target;
  TruthValue tv;  // of PredictiveImplication(antecedent, target)
  double weight_sum = 0;
  std::uint64_t resolved = 0;  // occurrences whose outcome is known
  std::uint64_t occurrences = 0;
  double recent_weight = 0, recent_count = 0;  // the same, faded by age (evidence_half_life)
  // Why it is no implication, as of its latest evaluation (kNone: it is one).
  enum class Shortfall { kNone, kTooFewCases, kNoGain, kRedundant, kLowLift };
  Shortfall shortfall = Shortfall::kTooFewCases;
  // With a context, weighed once the pattern passes the other tests (the
  // count and the gain): occurrences over those expected by chance, and
  // whether a part without one of its elements predicts as well.
  double lift = 0;
  bool redundant = false;
  Handle implication;  // written to the AtomSpace once it survives
  TruthValue prior;    // its truth value before this run (loaded from a save), if any
  bool surviving = false;
  // Clearly unpredictive: no longer followed (never one of a single-case target).
  bool rejected = false;
};

// What a shortfall means, in a few words ("too few cases").
const char* shortfallText(MinedPattern::Shortfall shortfall);

struct MinerStats {
  std::uint64_t events = 0;
  std::uint64_t candidates = 0;
  std::uint64_t implications = 0;  // patterns written to the AtomSpace
};

class PatternMiner {
 public:
  // Subscribes to `events`; call advance() once per frame, after the frame's events.
  PatternMiner(AtomSpace& space, EventStore& events, MinerOptions options);
  ~PatternMiner();
  PatternMiner(const PatternMiner&) = delete;
  PatternMiner& operator=(const PatternMiner&) = delete;

  void advance(double now);

  std::vector<const MinedPattern*> surviving() const;
  // Every pattern followed for `target`, surviving or not.
  std::vector<const MinedPattern*> candidates(Handle target) const;
  const MinedPattern* find(const std::vector<Handle>& elements, Handle target) const;
  // The strength with which the target follows a random moment.
  double baseStrength(Handle target) const;
  std::size_t patternCount() const { return patterns_.size(); }
  const MinerStats& stats() const { return stats_; }
  // The antecedent atom of a pattern: the event, or its SequentialAnd.
  Handle antecedentAtom(const MinedPattern& p);

 private:
  struct Pattern;
  struct Instance;

  void onEvent(const Event& e, EventStore::Change change);
  // An occurrence of `p` if `e` is its action and the context holds.
  void step(Pattern& p, const Event& e);
  void resolveTarget(Pattern& p, double target_start);
  void addInstance(Pattern& p, const Event& last, double activation);
  void expire(Pattern& p, double now);
  // Counts, for each state held as `action` began, whether it held to its end.
  void notePersistence(const Event& action);
  // Fails the occurrences whose action ended before another that ended at `action_end`.
  void cutOff(Pattern& p, double action_end);
  // cutOff for every pattern that awaits its target.
  void cutOffPending(double action_end);
  void evaluate(Pattern& p);
  // The lift and redundancy of a pattern with a context (see the top).
  void weighConjunction(Pattern& p, double strength, int min_count);
  // What evaluate() asks of an element's events, worked out once a frame: the
  // element is shared by many patterns.
  struct ElementFrame {
    std::uint64_t frame = 0;   // advance() that filled it; 0: never
    double count = 0;          // events of it so far
    double chance = 0;         // that it holds within max_gap of a given moment
    double holding_share = 0;  // of the stored span, in which it (a state) held
  };
  const ElementFrame& elementFrame(Handle element);
  void propose(Handle target, double start);
  // The strength of a base-rate pattern: how often its target followed a random moment.
  static double rateOf(const Pattern& base);
  // The target's base-rate pattern (its random moments), made the first time.
  Pattern& baseOf(Handle target);
  // A new pattern, or null when it is known already or the cap is reached.
  Pattern* create(std::vector<Handle> elements, Handle target);
  // Follows new patterns of one target over the stored past, in one pass.
  void replay(const std::vector<Pattern*>& patterns, Handle target);
  bool isTarget(Handle atom) const;
  bool holdsAlready(Handle target, double t) const;
  bool isAntecedent(Handle atom) const;
  // An antecedent of onset_for: its onset predicts, it is the context of nothing.
  bool onsetOnly(Handle atom) const { return options_.onset_for.count(predicateOf(atom)) > 0; }
  bool isAction(Handle atom) const;
  // Whether each context element of `p` holds as its action starts at `t`.
  bool contextHolds(const Pattern& p, double t) const;
  bool inContext(const Event& e, double t) const;
  using Key = std::pair<Handle, std::vector<Handle>>;  // target, elements
  // The context is a set: one key for every order of it.
  Key keyOf(Handle target, std::vector<Handle> elements) const;
  const std::string& predicateOf(Handle atom) const;
  double horizon() const;

  AtomSpace& space_;
  EventStore& events_;
  MinerOptions options_;
  MinerStats stats_;
  std::vector<std::unique_ptr<Pattern>> patterns_;
  std::unordered_map<Handle, std::vector<Pattern*>> by_element_;
  std::unordered_map<Handle, std::vector<Pattern*>> by_target_;
  // Patterns with occurrences awaiting their target (and perhaps a few that
  // no longer have any): what an action's start or end may cut off.
  std::vector<Pattern*> awaiting_;
  std::unordered_map<Handle, std::unique_ptr<Pattern>> base_;  // per target: random moments
  std::map<Key, Pattern*> known_;
  std::vector<std::pair<Handle, double>> new_targets_;  // target starts of this frame
  std::unordered_map<Handle, double> last_target_start_;
  struct Persistence {
    double held = 0, kept = 0;
    Handle implication;
    TruthValue prior;
  };
  std::map<std::pair<Handle, Handle>, Persistence> persistence_;  // (state, action)
  double next_base_sample_ = 0;
  double last_advance_ = 0;
  double now_ = 0;
  std::uint64_t frame_ = 0;  // advance() calls
  double span_ = 1.0;        // seconds of stored events, as of this frame (at least 1)
  std::vector<ElementFrame> element_frames_;  // by atom index
};

}  // namespace fetchworld::agent
