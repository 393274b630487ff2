#pragma once
// Matching atoms that contain VariableNodes against ground atoms, and
// instantiating them with the bindings found (CrispUnification's mechanics).

#include <unordered_map>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent::pln {

using Bindings = std::unordered_map<Handle, Handle>;  // variable -> value

// Extends `bindings` so that `pattern` under them equals `ground`; false (with
// `bindings` possibly extended) when they cannot match.
bool unify(const AtomSpace& space, Handle pattern, Handle ground, Bindings& bindings);

// The pattern with bound variables replaced, added to the space.
Handle substitute(AtomSpace& space, Handle pattern, const Bindings& bindings);

// `h` with each atom of `map` (nodes or links) replaced by its value, added
// to the space: instances by variables, or one instance by another.
Handle replaced(AtomSpace& space, Handle h, const std::unordered_map<Handle, Handle>& map);

}  // namespace fetchworld::agent::pln
