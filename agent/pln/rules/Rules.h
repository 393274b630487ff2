#pragma once
// The backward chainer's rules, one file each, apart from the chainer's
// search (as OpenCog's URE keeps them): each is a step of a goal's expansion
// that offers the goal's best proof so far a proof of its own, asking the
// chainer for sub-goals. The rule set is the list the chainer walks, in order;
// a new rule is a file here, its Rule id and name (ProofTree.h), its formula
// (Formulas.h) and a line in RuleSet.cpp.

#include <optional>
#include <vector>

#include "agent/pln/BackwardChainer.h"

namespace fetchworld::agent::pln::rules {

using Goal = BackwardChainer::Goal;
using Candidate = BackwardChainer::Candidate;
using Step = void (*)(BackwardChainer& chainer, const Goal& goal, Candidate& best);

struct RuleStep {
  const char* name;  // what it is, for readers of the rule set
  Step apply;
};
// The rule set of every search, in the order tried.
const std::vector<RuleStep>& standardRules();

// A stored fact is an axiom (the target itself must be derived, or nothing would be planned).
void byStoredFact(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// CrispUnification with a quantified fact, e.g. (EvaluationLink try $X).
void byCrispUnification(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// SimpleAND over the conjuncts; a SequentialAnd's earlier states discounted
// by what the later conjuncts' tries keep (SequentialANDRule).
void byConjunction(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// Modus ponens (or rewriting, through a crisp implication) through the ground
// implications to the goal, as each applies now (the ExceptionRule), the most
// promising first (branch and bound).
void byModusPonens(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// ...and through quantified implications, instantiated by CrispUnification.
void byQuantifiedModusPonens(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// Deduction over implications and over inheritance (ball-1 -> ball -> toy) alike.
void byDeduction(BackwardChainer& chainer, const Goal& goal, Candidate& best);

// Modus ponens or rewriting from the implication at `implication_node` to `antecedent`'s proof.
void throughImplication(BackwardChainer& chainer, std::size_t implication_node, Handle antecedent,
                        Candidate& best);
// The ExceptionRule: implication `l` as it applies when a known extra
// condition of a more specific implication does not hold now: the evidence
// without that condition. None when all its evidence had the condition.
std::optional<std::size_t> exception(BackwardChainer& chainer, Handle l);

}  // namespace fetchworld::agent::pln::rules
