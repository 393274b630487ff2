#pragma once
// Backward chaining over an AtomSpace with PLN's rules (agent/pln/rules/):
// those of section 5 of the paper that the planner uses (axioms, that is
// stored facts, CrispUnification, SimpleAND, ModusPonens, Rewriting through
// crisp implications, Deduction), and the other first-order ones a PLN query
// may use (inversion, induction, abduction, similarity, Or, Not, member and
// evaluation deduction). The search (this class: memo, cycles, budget, depth,
// the choice among proofs) is apart from the rules, as in OpenCog's URE.
//
// Each sub-goal is proved once per search and its best proof reused; a goal
// already on the current path fails (cycles never loop). A proof found while
// such a cut hid some of its ancestors is reused only where those are
// ancestors too: elsewhere it could have a better proof through them. Among the proofs of a
// goal the best is kept by score(tv) = strength * n / (n + evidence_prior),
// with n the evidence count: the strength as if evidence_prior more cases had
// failed, so that an implication seen once or twice does not beat a slightly
// weaker, well-observed one, while a few consistent observations are enough
// to beat many poor ones.
//
// An implication is used as what it says of the present case: when a known
// implication adds one more condition to its antecedent and that condition
// does not hold now, only the evidence of the cases without it counts
// (ExceptionRule), so that PredImp(SeqAnd(near T, try drop X), Reward), seen
// only while holding X, does not promise a reward when X is not held.
//
// A SequentialAnd is an order in time: what comes after a tried action must
// begin after it. Its later conjuncts are therefore not taken from stored
// facts (what holds already began before any action taken now) but derived.
// And an earlier state conjunct must last through the actions that bring
// about the later ones: where PredImp(SeqAnd(S, try A), S) is known, S's
// strength is multiplied by it for each such try A (SequentialANDRule). So
// must a fact of the present on which a later conjunct's proof rests last
// through the earlier conjuncts' actions.

#include <chrono>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/pln/Formulas.h"
#include "agent/pln/ImplicationIndex.h"
#include "agent/pln/Overlay.h"
#include "agent/pln/ProofTree.h"

namespace fetchworld::agent::pln {

namespace rules {
struct RuleStep;
}

struct ChainerOptions {
  std::size_t max_steps = 20000;  // goal expansions (the 2008 PLN fetch test allowed 20,000)
  double max_seconds = 1.0;       // wall time
  RuleParameters rules;
  // The predicate whose evaluations are actions the agent can take (the
  // paper's "try"); a filled PredictiveImplication($X, C) target puts the
  // tried actions of C's proof into $X.
  std::string action_predicate = "try";
  // What holds now, what failed just now and what disappointed lately.
  Overlay context;
  // Imagined failures added to each proof's evidence when proofs are compared.
  double evidence_prior = 4.0;
  // Count only proofs of the target that try some action: for planning, where
  // a proof that the goal holds by itself gives nothing to do.
  bool require_action = false;

  // The rules a goal tries, in order (rules/Rules.h: allRules, selectRules),
  // kept alive by the caller; none: planningRules(), agentd's.
  const std::vector<rules::RuleStep>* rule_set = nullptr;
  // The target must be derived by a rule (a plan: that Reward is known to
  // have come gives nothing to do). A query takes a stored target as evidence.
  bool derive_target = true;
  // A goal's stored truth value is revised with its best derived proof
  // (RevisionRule), as PLN merges what it infers into what it knows; the
  // planner keeps the best proof alone.
  bool revise_stored = false;
  // Goals this many rule applications below the target are not expanded (0: no limit).
  std::size_t max_depth = 0;
  // Keep every proof of the target found (ProofTree::alternatives), not only the best.
  bool all_proofs = false;

  // A PLN query (pln-query's): every rule, a stored target as evidence, revision.
  static ChainerOptions query();
};

struct ChainerStats {
  std::size_t steps = 0;  // goal expansions
  std::size_t goals = 0;  // distinct goals proved or refuted
  std::size_t proved = 0;
  bool budget_exhausted = false;
  double seconds = 0;
};

class BackwardChainer {
 public:
  // `index` (if given, over `space`) is kept by the caller between searches,
  // so that each reads only the atoms added since the last; otherwise the
  // chainer keeps its own.
  explicit BackwardChainer(AtomSpace& space, ChainerOptions options = {},
                           ImplicationIndex* index = nullptr);

  // Proves `target`: a ground atom such as (EvaluationLink (PredicateNode
  // "Reward")), which must be derived by a rule rather than looked up unless
  // ChainerOptions::derive_target is off (a query); or an
  // Implication/PredictiveImplication whose antecedent is a VariableNode, in
  // which case the consequent is proved and the variable filled with the
  // SequentialAnd of the actions tried in that proof. Instantiated atoms are
  // added to the space (without truth values); stored truth values are not changed.
  ProofTree prove(Handle target);

  const ChainerStats& stats() const { return stats_; }
  double score(const TruthValue& tv) const;
  // P(h) as the rules need it (deduction, inversion): its strength when it
  // has a truth value, RuleParameters::default_term_probability otherwise.
  double termProbability(Handle h) const;
  // The best score a proof through an implication of this value can have.
  double bestThrough(const TruthValue& implication) const;

  // What the rules (agent/pln/rules/) ask of the search, each rule a step of
  // a goal's expansion that may offer `best` a proof.
  struct Result {
    bool ok = false;
    std::size_t node = 0;
    TruthValue tv;
  };
  struct Proof {
    TruthValue tv;
    Rule rule = Rule::kAxiom;
    std::vector<std::size_t> premises;
  };
  struct Candidate {
    bool require_action = false;  // only proofs that try some action count (the target's)
    bool ok = false;
    TruthValue tv;
    Rule rule = Rule::kAxiom;
    std::vector<std::size_t> premises;
    // Every proof offered, when revision or all proofs need them (else null).
    std::vector<Proof>* offered = nullptr;
  };
  struct Goal {
    Handle atom;
    AtomType type;
    bool is_target = false;     // the search's target, which must be derived
    bool after_action = false;  // comes after a tried action in a SequentialAnd
  };
  // A sub-goal. `after_action`: it comes after a tried action in a SequentialAnd.
  Result solve(Handle goal, bool is_target, bool after_action = false);
  // Offers `best` this proof; kept if it scores higher (and tries an action, where required).
  void consider(Candidate& best, const TruthValue& tv, Rule rule,
                std::vector<std::size_t> premises) const;
  std::size_t axiomNode(Handle atom);
  // The links of `type` with a truth value that have `atom` first (from) or
  // second (to) in their outgoing set: what the first-order rules chain
  // through. Read once per search and atom (an atom's incoming set can be
  // long with links that say nothing, such as instantiated sub-goals).
  const std::vector<Handle>& storedFrom(Handle atom, AtomType type) {
    return stored(atom, type, 0);
  }
  const std::vector<Handle>& storedTo(Handle atom, AtomType type) { return stored(atom, type, 1); }
  // Whether a stored premise may be used here: not while it is itself being
  // proved above (a proof of A->B must not rest on A->B). A refusal is a cut,
  // as a cycle is: what is proved without it is reused only where it is cut too.
  bool usable(Handle premise);
  std::size_t addNode(Handle atom, const TruthValue& tv, Rule rule,
                      std::vector<std::size_t> premises);
  // An atom's truth value in this search's context.
  const TruthValue& tvOf(Handle h) const { return options_.context.truthValue(space_, h); }
  AtomSpace& space() { return space_; }
  const ChainerOptions& options() const { return options_; }
  const ProofTree& tree() const { return tree_; }
  ImplicationIndex& index() { return *index_; }
  Handle actionPredicate() const { return action_predicate_; }
  // Known atoms with variables, and known implications with a variable consequent.
  const std::vector<Handle>& quantifiedFacts() const { return quantified_facts_; }
  const std::vector<Handle>& quantifiedImplications() const { return quantified_implications_; }
  // A ground tried action, (EvaluationLink try X).
  bool isTry(Handle atom) const;
  // The facts of the present context (states, not implications) on which the
  // proof at `node` rests.
  std::vector<Handle> factsUsed(std::size_t node) const;
  // The node of implication `l` as it applies now (see the ExceptionRule,
  // rules/Exception.cpp). None when its evidence all had a condition that does not hold now.
  std::optional<std::size_t> implicationNode(Handle l);

 private:
  bool overBudget();
  void collectQuantified();
  const std::vector<Handle>& stored(Handle atom, AtomType type, std::size_t position);
  // The best of `offered` revised with the stored value among them, or nothing.
  std::optional<Result> revised(Handle goal, const std::vector<Proof>& offered);

  AtomSpace& space_;
  ChainerOptions options_;
  ChainerStats stats_;
  ProofTree tree_;
  struct Memo {
    Result result;
    std::vector<Handle> cuts;  // ancestors it was proved without (cycles cut)
  };
  std::unordered_map<std::uint64_t, Memo> memo_;  // by goal and after_action
  std::unordered_set<Handle> path_;
  std::vector<Handle> cuts_;  // goals on the path that cycles below the current goal cut
  std::unordered_map<Handle, std::size_t> axiom_nodes_;
  std::unordered_map<Handle, std::optional<std::size_t>> implication_nodes_;
  std::optional<ImplicationIndex> own_index_;
  ImplicationIndex* index_;
  std::vector<Handle> quantified_facts_;         // known atoms with variables
  std::vector<Handle> quantified_implications_;  // known implications with a variable consequent
  std::unordered_map<std::uint64_t, std::vector<Handle>> stored_;  // by atom, type, position
  std::size_t depth_ = 0;  // of the goal being expanded, below the target
  std::chrono::steady_clock::time_point deadline_;
  Handle action_predicate_;
};

}  // namespace fetchworld::agent::pln
