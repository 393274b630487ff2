#include "agent/pln/Unifier.h"

namespace fetchworld::agent::pln {

bool unify(const AtomSpace& space, Handle pattern, Handle ground, Bindings& bindings) {
  if (pattern == ground) return true;
  if (space.type(pattern) == AtomType::kVariableNode) {
    auto [it, inserted] = bindings.try_emplace(pattern, ground);
    return inserted || it->second == ground;
  }
  if (!space.hasVariables(pattern)) return false;  // ground and different
  if (space.type(pattern) != space.type(ground)) return false;
  const auto& p = space.outgoing(pattern);
  const auto& g = space.outgoing(ground);
  if (p.size() != g.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!unify(space, p[i], g[i], bindings)) return false;
  }
  return true;
}

Handle substitute(AtomSpace& space, Handle pattern, const Bindings& bindings) {
  if (!space.hasVariables(pattern)) return pattern;
  if (space.type(pattern) == AtomType::kVariableNode) {
    auto it = bindings.find(pattern);
    return it == bindings.end() ? pattern : it->second;
  }
  std::vector<Handle> out;
  out.reserve(space.outgoing(pattern).size());
  for (Handle o : space.outgoing(pattern)) out.push_back(substitute(space, o, bindings));
  return space.addLink(space.type(pattern), std::move(out));
}

Handle replaced(AtomSpace& space, Handle h, const std::unordered_map<Handle, Handle>& map) {
  if (auto it = map.find(h); it != map.end()) return it->second;
  if (space.isNode(h)) return h;
  std::vector<Handle> out;
  bool changed = false;
  for (Handle o : space.outgoing(h)) {
    out.push_back(replaced(space, o, map));
    changed = changed || out.back() != o;
  }
  return changed ? space.addLink(space.type(h), std::move(out)) : h;
}

}  // namespace fetchworld::agent::pln
