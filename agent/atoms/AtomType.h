#pragma once
// The atom types of the AtomSpace and their Atomese names.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fetchworld::agent {

enum class AtomType : unsigned char {
  // Nodes
  kConceptNode,
  kPredicateNode,
  kGroundedSchemaNode,
  kVariableNode,
  kNumberNode,
  kTypeNode,  // an atom type's name, as in (TypedVariableLink $X (TypeNode "ConceptNode"))
  kTimeNode,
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
  kSetLink,
  kAtTimeLink,
  // OpenCog's scoped forms: (ImplicationScopeLink VARIABLES P Q) and
  // (PredictiveImplicationScopeLink VARIABLES LAG P Q), VARIABLES a VariableList of
  // VariableNodes or TypedVariableLinks (or one of those alone).
  kVariableList,
  kTypedVariableLink,
  kImplicationScopeLink,
  kPredictiveImplicationScopeLink,
  kSimilarityLink,  // (SimilarityLink A B): symmetric, unordered (last: earlier values keep their
                    // numbers)
  kCount            // not a type: the number of types
};

inline constexpr int kAtomTypeCount = static_cast<int>(AtomType::kCount);

bool isNode(AtomType type);
inline bool isLink(AtomType type) {
  return !isNode(type);
}
// Implication-like links: outgoing = (antecedent, consequent).
bool isImplication(AtomType type);
// Links whose outgoing set has no order (OpenCog's UnorderedLink): AndLink, OrLink, SetLink,
// SimilarityLink.
bool isUnordered(AtomType type);
// Conjunctions the SimpleAND rule builds.
bool isConjunction(AtomType type);

// What is wrong with a link of this type and outgoing set in Atomese, or
// nothing: the forms with a fixed shape (TypedVariableLink, the scope links,
// AtTimeLink, ...) are checked as they are read.
std::optional<std::string> formError(AtomType type, const std::vector<AtomType>& outgoing);

// "ConceptNode", "PredictiveImplicationLink", ...
std::string_view typeName(AtomType type);
std::optional<AtomType> typeFromName(std::string_view name);

}  // namespace fetchworld::agent
