#pragma once
// What a backward-chaining search returns: each node is an atom with the
// truth value the rule gave it, the rule that gave it and the nodes of its
// premises. Nodes may be shared (a sub-goal proved once and used twice).

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent::pln {

// The rule that concluded a proof node, by the name the trajectory printer
// writes ("ModusPonensRule", "axiom"), as the paper's inference trails do. A
// rule's own file (rules/) defines its value; those the search and the agent
// look for are here.
struct Rule {
  const char* name = "axiom";
  bool operator==(const Rule& other) const { return std::string_view(name) == other.name; }

  static const Rule kAxiom;          // a stored fact, or a fact of the chainer's Overlay
  static const Rule kSimpleAnd;      // a conjunction from its conjuncts taken as independent
  static const Rule kSequentialAnd;  // the same, earlier states discounted by what later tries keep
  static const Rule kModusPonens;    // Implication A B, A |- B
  static const Rule kActionSequenceFill;  // PredImp($X, C) with $X the tried actions of C's proof
  static const Rule kGeneralisation;      // a kind-level implication from its instances
  static const Rule
      kKindInstantiation;       // a kind-level implication applied to instances of (similar) kinds
  static const Rule kRevision;  // a stored truth value revised with a derived one
};
inline constexpr Rule Rule::kAxiom{"axiom"};
inline constexpr Rule Rule::kSimpleAnd{"SimpleANDRule"};
inline constexpr Rule Rule::kSequentialAnd{"SequentialANDRule"};
inline constexpr Rule Rule::kModusPonens{"ModusPonensRule"};
inline constexpr Rule Rule::kActionSequenceFill{"ActionSequenceFill"};
inline constexpr Rule Rule::kGeneralisation{"GeneralisationRule"};
inline constexpr Rule Rule::kKindInstantiation{"KindInstantiationRule"};
inline constexpr Rule Rule::kRevision{"RevisionRule"};

inline const char* ruleName(Rule rule) {
  return rule.name;
}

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
