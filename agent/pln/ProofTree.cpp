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

}  // namespace fetchworld::agent::pln
