#include "agent/pln/ProofTree.h"

#include <functional>

namespace fetchworld::agent::pln {

std::vector<std::size_t> ProofTree::reachable() const {
  std::vector<std::size_t> order;
  if (!found) return order;
  std::vector<bool> seen(nodes.size(), false);
  std::function<void(std::size_t)> visit = [&](std::size_t i) {
    if (seen[i]) return;
    seen[i] = true;
    for (std::size_t p : nodes[i].premises) visit(p);
    order.push_back(i);
  };
  visit(root);
  return order;
}

bool restsOnDefault(const ProofTree& proof, double d, double weak_premise) {
  const ProofNode& root = proof.rootNode();
  if (root.rule != Rule::kModusPonens || root.premises.size() != 2) return false;
  const double sAB = proof.nodes[root.premises[0]].tv.strength();
  const double sA = proof.nodes[root.premises[1]].tv.strength();
  return sA < weak_premise && d * (1.0 - sA) > sAB * sA;
}

}  // namespace fetchworld::agent::pln
