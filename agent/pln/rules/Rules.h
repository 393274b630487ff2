#pragma once
// The backward chainer's rules, one file each, apart from the chainer's
// search (as OpenCog's URE keeps them): each is a step of a goal's expansion
// that offers the goal's best proof so far a proof of its own, asking the
// chainer for sub-goals. The rule set is the list the chainer walks, in order:
// a new rule is a file here (its step, and the Rule value its proofs carry)
// and its entry in RuleSet.cpp; its formula, if new, goes in Formulas.h.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/pln/BackwardChainer.h"

namespace fetchworld::agent::pln::rules {

using Goal = BackwardChainer::Goal;
using Candidate = BackwardChainer::Candidate;
using Step = void (*)(BackwardChainer& chainer, const Goal& goal, Candidate& best);

struct RuleStep {
  const char* id;    // what --rules calls it: "deduction"
  const char* name;  // what it is, for readers of the rule set
  Step apply;
};
// Every rule, in the order a goal tries them.
const std::vector<RuleStep>& allRules();
// The rules agentd plans with (a search with no ChainerOptions::rule_set),
// in the same order: axiom, crisp-unification, conjunction, modus-ponens,
// quantified-modus-ponens, deduction.
const std::vector<RuleStep>& planningRules();
// The rules `spec` names, comma-separated ids or the sets "planning" and
// "all", in the order of allRules(). Throws std::invalid_argument naming an
// unknown rule and the known ones.
std::vector<RuleStep> selectRules(std::string_view spec);
// "axiom, crisp-unification, ...": the ids of `rules`.
std::string ruleIds(const std::vector<RuleStep>& rules);

// The inversion of the link proved at node `ab` (B->A from A->B), as a proof
// node; none when inconsistent.
std::optional<std::size_t> invertedNode(BackwardChainer& chainer, std::size_t ab);
// Deduction's conclusion `ac` from the proofs at `ab` and `bc`, offered to `best` as `rule`.
void deduce(BackwardChainer& chainer, Handle ac, std::size_t ab, std::size_t bc, Rule rule,
            Candidate& best);

// Deduction through a membership (Member(x, B) for Member(x, C), via Inh(B, C))
// or an evaluation (Evaluation(P, x) for Evaluation(Q, x), via Imp(P, Q)):
// `xb` the stored premise, `via` the link type of the proved one.
void extensionalDeduction(BackwardChainer& chainer, Handle xc, Handle xb, AtomType via, Rule rule,
                          Candidate& best);

// Modus ponens or rewriting from the implication at `implication_node` to `antecedent`'s proof.
void throughImplication(BackwardChainer& chainer, std::size_t implication_node, Handle antecedent,
                        Candidate& best);
// The ExceptionRule: implication `l` as it applies when a known extra
// condition of a more specific implication does not hold now: the evidence
// without that condition. None when all its evidence had the condition.
std::optional<std::size_t> exception(BackwardChainer& chainer, Handle l);

}  // namespace fetchworld::agent::pln::rules
