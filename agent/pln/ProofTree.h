#pragma once
// What a backward-chaining search returns: each node is an atom with the
// truth value the rule gave it, the rule that gave it and the nodes of its
// premises. Nodes may be shared (a sub-goal proved once and used twice).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent::pln {

// The rules a proof node can come from. A new chainer rule adds a value here
// and its name in ProofTree.cpp.
enum class Rule : std::uint8_t {
  kAxiom,                  // a stored fact, or a fact of the chainer's Overlay
  kCrispUnification,       // a quantified atom with its variables bound
  kSimpleAnd,              // a conjunction from its conjuncts taken as independent
  kSequentialAnd,          // the same, earlier states discounted by what the later tries keep
  kModusPonens,            // Implication A B, A |- B
  kRewriting,              // modus ponens through a crisp implication
  kDeduction,              // Implication A B, Implication B C |- Implication A C
  kException,              // an implication as it applies when a known extra condition is false
  kActionSequenceFill,     // PredictiveImplication($X, C) with $X the tried actions of C's proof
  kGeneralisation,         // a kind-level implication from its instances
  kKindInstantiation,      // a kind-level implication applied to instances of (similar) kinds
  kInversion,              // A->B |- B->A (Bayes' rule)
  kInduction,              // B->A, B->C |- A->C (inversion, then deduction)
  kAbduction,              // A->B, C->B |- A->C (inversion, then deduction)
  kSimilarity,             // Inh(A, B), Inh(B, A) |- Sim(A, B)
  kDisjunction,            // Or from its disjuncts taken as independent
  kNegation,               // Not(A) from A, or A from Not(A)
  kMemberDeduction,        // Member(x, B), Inh(B, C) |- Member(x, C)
  kEvaluationImplication,  // Evaluation(P, x), Imp(P, Q) |- Evaluation(Q, x)
  kRevision,               // a stored truth value revised with a derived one
};

// "ModusPonensRule", "SimpleANDRule", ... ("axiom" for kAxiom): the names the
// trajectory printer writes, as the paper's inference trails do.
const char* ruleName(Rule rule);

struct ProofNode {
  Handle atom;
  TruthValue tv;
  Rule rule = Rule::kAxiom;
  std::vector<std::size_t> premises;
  bool acts = false;  // an action is tried somewhere in this sub-proof
};

struct ProofTree {
  std::vector<ProofNode> nodes;
  std::size_t root = 0;
  bool found = false;
  // With ChainerOptions::all_proofs: every proof of the target that was
  // found, the best first (`root` among them, or their revision).
  std::vector<std::size_t> alternatives;

  const ProofNode& rootNode() const { return nodes.at(root); }
  // Nodes reachable from the root, each once, premises before conclusions.
  std::vector<std::size_t> reachable() const;
};

// Modus ponens gives sAB sA + d (1 - sA): the second term is the conclusion
// coming without the antecedent, which favours no plan. Whether the root, by
// modus ponens on a premise weaker than `weak_premise`, owes most of its
// strength to that term (the default `d`).
bool restsOnDefault(const ProofTree& proof, double d, double weak_premise);

}  // namespace fetchworld::agent::pln
