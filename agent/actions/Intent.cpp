#include "agent/actions/Intent.h"

#include "agent/actions/ActionCommand.h"

namespace fetchworld::agent {

Handle executionLink(AtomSpace& space, PredicateEvaluator& predicates, const std::string& action,
                     const std::vector<std::string>& arguments) {
  std::vector<Handle> out = {space.addNode(AtomType::kGroundedSchemaNode, action)};
  for (const auto& a : arguments) out.push_back(predicates.objectNode(a));
  return space.addLink(AtomType::kExecutionLink, std::move(out));
}

Handle findExecution(const AtomSpace& space, const std::string& action,
                     const std::vector<std::string>& arguments) {
  std::vector<Handle> out = {space.findNode(AtomType::kGroundedSchemaNode, action)};
  for (const auto& a : arguments) out.push_back(space.findNode(AtomType::kConceptNode, a));
  for (Handle h : out) {
    if (!h) return Handle();
  }
  return space.findLink(AtomType::kExecutionLink, out);
}

std::optional<Intent> intentFor(const ActionDefinition& action, const PerceivedObject* object,
                                AtomSpace& space, PredicateEvaluator& predicates,
                                std::mt19937_64& rng) {
  Intent intent;
  std::vector<std::string> arguments;
  if (action.argument != ActionDefinition::Argument::kNone) {
    if (!object) return std::nullopt;
    arguments.push_back(object->name);
  }
  intent.execution = executionLink(space, predicates, action.name, arguments);
  auto command = actionCommand(action, object ? object->position : Eigen::Vector3d::Zero(), rng);
  if (!command) return std::nullopt;
  intent.command = std::move(*command);
  return intent;
}

}  // namespace fetchworld::agent
