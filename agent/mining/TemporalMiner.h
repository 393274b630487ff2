#pragma once
// The temporal conjunction miner of section 4 of the paper: greedy and
// online. When a target event starts (Reward, holding X, ...), the events just
// before it propose candidate antecedents: single events, SimultaneousAnd pairs
// of co-occurring events, and SequentialAnd chains of up to four events. Each
// candidate is then followed over the whole timeline (back-filled from the
// event store, then online): every time it occurs, the miner waits for the
// target and weighs the wait with w = k / (diff + k), so the strength is the
// time-weighted frequency with which the target followed, and the count is the
// number of occurrences, the times the target did not follow included. An
// occurrence while a persistent target already holds is not counted: the
// implication says what brings the target about.
//
// With `actions` set (the predicates of the agent's own actions), candidates
// take the form of the cognitive schematic, Context & Procedure => Goal: the
// states and events that held when one action began, then that action; or
// the onset of one state alone (holding X => Reward). The context is a set:
// an occurrence is any start of the action while each of its elements holds
// (or, for an instant, happened within context_gap before). It is written as
// SequentialAnd(context..., action), the context in the order in which its
// states began when the pattern was first proposed, which is the order a plan
// brings them about in. Only the action brings the target about, so that a
// state that merely lasts until the target takes no credit for it; and once
// a later action starts or ends, the target is that one's to bring (an
// earlier occurrence fails), so that a step of a habit does not take the
// credit for the next. What follows within `latency` of the end counts as at
// once: perception samples time a percept at a time.
//
// In that form the miner also learns what an action leaves as it was: for
// each state held as an action began, whether it still held as the action
// ended, written as PredictiveImplication(SequentialAnd(state, action),
// state) once seen min_count times (near(me, T) rarely survives a goto to
// something else; holding X survives it). Plans use it to order their steps.
//
// A candidate survives, and becomes a PredictiveImplication in the AtomSpace,
// when it has been seen at least min_count times, predicts the target by at
// least min_gain better than a random moment does (the base rate), by at least
// min_z standard errors (so that a few lucky occurrences do not count), and, for a
// conjunction, occurs at least min_lift times as often as its parts would
// together by chance: for each way of splitting off one event, the rest's
// occurrences times the chance of that event falling within max_gap of them;
// and it must predict better, by min_improvement, than each of those rests
// (once they have min_count occurrences), so that an element that adds
// nothing (a superstitious extra action) does not make a longer pattern;
// unless the rest never occurred without it (a precondition, as far as
// experience goes). These tests weigh the whole history; the truth value
// written says what holds lately: with evidence_half_life set, older cases
// count less (a teacher may withdraw a reward).

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/events/EventStore.h"

namespace fetchworld::agent {

struct MinerOptions {
  std::vector<std::string> targets;      // predicates whose events are consequents
  std::vector<std::string> antecedents;  // predicates allowed in antecedents; empty: all
  std::vector<std::string> actions;      // the agent's action predicates: the schematic form
  double context_gap = 1.0;              // seconds before an action within which its context holds
  double k = 1.0;                        // seconds, of the time weight k / (diff + k)
  double lookback = 30.0;    // seconds before a target in which events propose candidates
  double max_gap = 2.0;      // seconds between one chained event's end and the next's start
  int max_length = 4;        // events in a SequentialAnd
  int max_recent = 6;        // latest distinct events before a target that propose candidates
  double min_weight = 0.05;  // an occurrence not followed while w is above this failed
  int min_count = 10;
  double min_gain = 0.2;          // strength above the base rate
  double min_z = 3.0;             // that gain in standard errors of the base rate at this count
  double min_lift = 2.0;          // conjunction frequency over chance
  double min_improvement = 0.05;  // conjunction strength over each part without one element
  double evidence_half_life = 0;  // seconds after which evidence counts half (0: it never fades)
  double simultaneity = 0.05;     // seconds within which two instants co-occur
  double latency = 0.0;  // seconds after an antecedent within which the target counts as at once
  double base_sample_period = 1.0;  // seconds between the random moments of the base rate
  std::size_t max_patterns = 20000;

  // Throws ConfigError naming the file and field.
  static MinerOptions load(const std::string& path);
  static MinerOptions parse(const std::string& json_text, const std::string& source);
};

struct MinedPattern {
  bool simultaneous = false;  // SimultaneousAnd of two; else a SequentialAnd chain (or one event)
  std::vector<Handle> elements;
  Handle target;
  TruthValue tv;  // of PredictiveImplication(antecedent, target)
  double weight_sum = 0;
  std::uint64_t resolved = 0;  // occurrences whose outcome is known
  std::uint64_t occurrences = 0;
  double recent_weight = 0, recent_count = 0;  // the same, faded by age (evidence_half_life)
  double lift = 0;         // occurrences over those expected by chance (conjunctions)
  bool redundant = false;  // a part without one of its elements predicts as well
  Handle implication;      // written to the AtomSpace once it survives
  TruthValue prior;        // its truth value before this run (loaded from a save), if any
  bool surviving = false;
  bool rejected = false;  // clearly unpredictive: no longer followed
};

struct MinerStats {
  std::uint64_t events = 0;
  std::uint64_t candidates = 0;
  std::uint64_t implications = 0;  // patterns written to the AtomSpace
};

class TemporalMiner {
 public:
  // Subscribes to `events`; call advance() once per frame, after the frame's events.
  TemporalMiner(AtomSpace& space, EventStore& events, MinerOptions options);
  ~TemporalMiner();
  TemporalMiner(const TemporalMiner&) = delete;
  TemporalMiner& operator=(const TemporalMiner&) = delete;

  void advance(double now);

  std::vector<const MinedPattern*> surviving() const;
  // Every pattern followed for `target`, surviving or not.
  std::vector<const MinedPattern*> candidates(Handle target) const;
  const MinedPattern* find(const std::vector<Handle>& elements, Handle target,
                           bool simultaneous = false) const;
  // The strength with which the target follows a random moment.
  double baseStrength(Handle target) const;
  std::size_t patternCount() const { return patterns_.size(); }
  const MinerStats& stats() const { return stats_; }
  // The antecedent atom of a pattern: the event, or its SequentialAnd / SimultaneousAnd.
  Handle antecedentAtom(const MinedPattern& p);

 private:
  struct Pattern;
  struct Instance;

  void onEvent(const Event& e, EventStore::Change change);
  void step(Pattern& p, const Event& e);
  void resolveTarget(Pattern& p, double target_start);
  void addInstance(Pattern& p, const Event& last, double activation);
  void expire(Pattern& p, double now);
  // Counts, for each state held as `action` began, whether it held to its end.
  void notePersistence(const Event& action);
  // Fails the occurrences whose action ended before another that ended at `action_end`.
  void cutOff(Pattern& p, double action_end);
  void evaluate(Pattern& p);
  void propose(Handle target, double start);
  void create(bool simultaneous, std::vector<Handle> elements, Handle target);
  void replay(Pattern& p);
  bool isTarget(Handle atom) const;
  bool holdsAlready(Handle target, double t) const;
  bool isAntecedent(Handle atom) const;
  bool isAction(Handle atom) const;
  bool schematic() const { return !options_.actions.empty(); }
  void proposeSchematic(Handle target, const std::vector<const Event*>& recent);
  // Whether each context element of `p` holds as its action starts at `t`.
  bool contextHolds(const Pattern& p, double t) const;
  bool inContext(const Event& e, double t) const;
  using Key = std::tuple<Handle, std::vector<Handle>, bool>;  // target, elements, simultaneous
  // The context is a set: one key for every order of it.
  Key keyOf(Handle target, std::vector<Handle> elements, bool simultaneous) const;
  const std::string& predicateOf(Handle atom) const;
  double horizon() const;

  AtomSpace& space_;
  EventStore& events_;
  MinerOptions options_;
  MinerStats stats_;
  std::vector<std::unique_ptr<Pattern>> patterns_;
  std::unordered_map<Handle, std::vector<Pattern*>> by_element_;
  std::unordered_map<Handle, std::vector<Pattern*>> by_target_;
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
};

}  // namespace fetchworld::agent
