#pragma once
// The settings of the PatternMiner, read from agent/data/miner.json. The
// defaults below are the tuned values, and the only place they are written:
// the data file names the predicates and what it changes.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace fetchworld::agent {

struct MinerOptions {
  std::vector<std::string> targets;      // predicates whose events are consequents
  std::vector<std::string> antecedents;  // predicates allowed in antecedents; empty: all
  std::vector<std::string> actions;      // the agent's own action predicates (at least one)
  // Targets of which a single case makes an implication (min_count 1): rare
  // outcomes, a first one of which is worth trying again at once.
  std::vector<std::string> single_case_targets;
  // Targets brought about only by an action (Context & Action => Goal): the
  // onset of another state alone proposes none of them. A relation between
  // things is made by what the agent does, not by another relation beginning.
  std::vector<std::string> action_targets;
  // Antecedents that are only the context of an action, and only for the
  // targets listed, never a cause by their onset alone: where things lie
  // (the ball by the crate) is the context of what the teacher rewards next,
  // while what the agent's own actions bring about (holding, near, by) rests
  // on the agent's own state; and a relation the agent's drop began predicts
  // by its onset only what that drop brought about at once.
  std::map<std::string, std::vector<std::string>> context_for;
  // Antecedents whose onset predicts only the targets listed, in the context
  // of what held as it began, as an action's does, and that are the context
  // of nothing: the body's own motion, whose onset is what the teacher
  // punishes after "stay" (while where it goes is the goto's, not the motion's).
  std::map<std::string, std::vector<std::string>> onset_for;
  double context_gap = 1.0;  // seconds before an action within which its context holds
  double k = 1.0;            // seconds, of the time weight k / (diff + k)
  double lookback = 30.0;    // seconds before a target in which events propose candidates
  double max_gap = 3.0;      // seconds around an element's events counted as chance co-occurrence
  int max_length = 4;        // elements in an antecedent: context states and the action
  int max_recent = 6;        // latest distinct events before a target, and context states, proposed
  double min_weight = 0.05;  // an occurrence not followed while w is above this failed
  int min_count = 2;         // occurrences before a pattern can become an implication
  double min_gain = 0.2;     // strength above the base rate
  double min_z = 3.0;        // that gain in standard errors of the base rate at this count
  double min_lift = 0.0;     // conjunction frequency over chance
  double min_improvement = 0.05;        // conjunction strength over each part without one element
  double max_precondition_share = 0.8;  // of the time an element held, to count as a precondition
  double evidence_half_life = 300;  // seconds after which evidence counts half (0: it never fades)
  double simultaneity = 0.05;       // seconds within which two events count as at the same time
  double latency = 0.1;  // seconds after an antecedent within which the target counts as at once
  double base_sample_period = 1.0;  // seconds between the random moments of the base rate
  std::size_t max_patterns = 20000;

  bool operator==(const MinerOptions&) const = default;

  // Throws ConfigError naming the file and field.
  static MinerOptions load(const std::string& path);
  static MinerOptions parse(const std::string& json_text, const std::string& source);
};

}  // namespace fetchworld::agent
