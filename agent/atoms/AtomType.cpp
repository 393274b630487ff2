#include "agent/atoms/AtomType.h"

#include <array>

namespace fetchworld::agent {
namespace {
constexpr std::array<std::string_view, kAtomTypeCount> kNames = {"ConceptNode",
                                                                 "PredicateNode",
                                                                 "GroundedSchemaNode",
                                                                 "VariableNode",
                                                                 "NumberNode",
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
                                                                 "MemberLink"};
}  // namespace

bool isNode(AtomType type) {
  return type <= AtomType::kNumberNode;
}

bool isImplication(AtomType type) {
  return type == AtomType::kImplicationLink || type == AtomType::kPredictiveImplicationLink;
}

bool isUnordered(AtomType type) {
  return type == AtomType::kAndLink || type == AtomType::kOrLink;
}

bool isConjunction(AtomType type) {
  return type == AtomType::kAndLink || type == AtomType::kSequentialAndLink ||
         type == AtomType::kSimultaneousAndLink;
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
