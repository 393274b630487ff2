#include "agent/atoms/AtomType.h"

#include <array>

namespace fetchworld::agent {
namespace {
constexpr std::array<std::string_view, kAtomTypeCount> kNames = {"ConceptNode",
                                                                 "PredicateNode",
                                                                 "GroundedSchemaNode",
                                                                 "VariableNode",
                                                                 "NumberNode",
                                                                 "TypeNode",
                                                                 "TimeNode",
                                                                 "EvaluationLink",
                                                                 "ExecutionLink",
                                                                 "ListLink",
                                                                 "AndLink",
                                                                 "OrLink",
                                                                 "NotLink",
                                                                 "SequentialAndLink",
                                                                 "SimultaneousAndLink",
                                                                 "ImplicationLink",
                                                                 "PredictiveImplicationLink",
                                                                 "InheritanceLink",
                                                                 "MemberLink",
                                                                 "SetLink",
                                                                 "AtTimeLink",
                                                                 "VariableList",
                                                                 "TypedVariableLink",
                                                                 "ImplicationScopeLink",
                                                                 "PredictiveImplicationScopeLink",
                                                                 "SimilarityLink"};
}  // namespace

bool isNode(AtomType type) {
  return type <= AtomType::kTimeNode;
}

bool isImplication(AtomType type) {
  return type == AtomType::kImplicationLink || type == AtomType::kPredictiveImplicationLink;
}

bool isUnordered(AtomType type) {
  return type == AtomType::kAndLink || type == AtomType::kOrLink || type == AtomType::kSetLink ||
         type == AtomType::kSimilarityLink;
}

bool isConjunction(AtomType type) {
  return type == AtomType::kAndLink || type == AtomType::kSequentialAndLink ||
         type == AtomType::kSimultaneousAndLink;
}

namespace {
bool isVariableDeclaration(AtomType t) {
  return t == AtomType::kVariableNode || t == AtomType::kTypedVariableLink ||
         t == AtomType::kVariableList;
}
}  // namespace

std::optional<std::string> formError(AtomType type, const std::vector<AtomType>& out) {
  switch (type) {
    case AtomType::kTypedVariableLink:
      if (out.size() != 2 || out[0] != AtomType::kVariableNode || out[1] != AtomType::kTypeNode) {
        return "TypedVariableLink takes a VariableNode and a TypeNode";
      }
      return std::nullopt;
    case AtomType::kVariableList:
      for (AtomType t : out) {
        if (t != AtomType::kVariableNode && t != AtomType::kTypedVariableLink) {
          return "VariableList takes VariableNodes and TypedVariableLinks";
        }
      }
      return std::nullopt;
    case AtomType::kImplicationScopeLink:
      if (out.size() != 3 || !isVariableDeclaration(out[0])) {
        return "ImplicationScopeLink takes variables (a VariableList), then P and Q";
      }
      return std::nullopt;
    case AtomType::kPredictiveImplicationScopeLink:
      if (out.size() != 4 || !isVariableDeclaration(out[0]) || out[1] != AtomType::kTimeNode) {
        return "PredictiveImplicationScopeLink takes variables (a VariableList), a TimeNode lag, "
               "then P and Q";
      }
      return std::nullopt;
    case AtomType::kAtTimeLink:
      if (out.size() != 2 || out[0] != AtomType::kTimeNode) {
        return "AtTimeLink takes a TimeNode, then the atom";
      }
      return std::nullopt;
    case AtomType::kImplicationLink:
    case AtomType::kPredictiveImplicationLink:
    case AtomType::kInheritanceLink:
    case AtomType::kMemberLink:
    case AtomType::kSimilarityLink:
      if (out.size() != 2) {
        return std::string(typeName(type)) + " takes two atoms";
      }
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

std::string_view typeName(AtomType type) {
  return kNames.at(static_cast<std::size_t>(type));
}

std::optional<AtomType> typeFromName(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<AtomType>(i);
  }
  return std::nullopt;
}

}  // namespace fetchworld::agent
