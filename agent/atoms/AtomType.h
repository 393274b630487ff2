#pragma once
// The atom types of the AtomSpace and their Atomese names.

#include <optional>
#include <string_view>

namespace fetchworld::agent {

enum class AtomType : unsigned char {
  // Nodes
  kConceptNode,
  kPredicateNode,
  kGroundedSchemaNode,
  kVariableNode,
  kNumberNode,
  // Links
  kEvaluationLink,
  kExecutionLink,
  kListLink,
  kAndLink,
  kOrLink,
  kNotLink,
  kSequentialAndLink,
  kSimultaneousAndLink,
  kImplicationLink,
  kPredictiveImplicationLink,
  kInheritanceLink,
  kMemberLink,
  kCount  // not a type: the number of types
};

inline constexpr int kAtomTypeCount = static_cast<int>(AtomType::kCount);

bool isNode(AtomType type);
inline bool isLink(AtomType type) {
  return !isNode(type);
}
// Implication-like links: outgoing = (antecedent, consequent).
bool isImplication(AtomType type);
// Links whose outgoing set has no order (OpenCog's UnorderedLink): AndLink, OrLink.
bool isUnordered(AtomType type);
// Conjunctions the SimpleAND rule builds.
bool isConjunction(AtomType type);

// "ConceptNode", "PredictiveImplicationLink", ...
std::string_view typeName(AtomType type);
std::optional<AtomType> typeFromName(std::string_view name);

}  // namespace fetchworld::agent
