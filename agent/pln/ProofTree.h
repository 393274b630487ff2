#pragma once
// What a backward-chaining search returns: each node is an atom with the
// truth value the rule gave it, the rule's name and the nodes of its premises.
// Nodes may be shared (a sub-goal proved once and used twice).

#include <cstddef>
#include <string>
#include <vector>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent::pln {

struct ProofNode {
  Handle atom;
  TruthValue tv;
  std::string rule;  // "ModusPonensRule", "SimpleANDRule", ... or "axiom" for a stored fact
  std::vector<std::size_t> premises;
  bool acts = false;  // an action is tried somewhere in this sub-proof
};

struct ProofTree {
  std::vector<ProofNode> nodes;
  std::size_t root = 0;
  bool found = false;

  const ProofNode& rootNode() const { return nodes.at(root); }
  // Nodes reachable from the root, each once, premises before conclusions.
  std::vector<std::size_t> reachable() const;
};

}  // namespace fetchworld::agent::pln
