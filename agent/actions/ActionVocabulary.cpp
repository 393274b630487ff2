#include "agent/actions/ActionVocabulary.h"

#include "common/Commands.h"

namespace fetchworld::agent {
namespace {
// The server's commands an agent can send from a perceived object or at random.
std::vector<std::string> agentCommands() {
  std::vector<std::string> out;
  for (const auto& c : commandTable()) {
    if (!c.teacher_only && makeCommand(c, Eigen::Vector3d::Zero(), 0)) out.emplace_back(c.name);
  }
  return out;
}
}  // namespace

ActionVocabulary ActionVocabulary::load(const ConfigReader& r, const std::string& key) {
  std::vector<ActionDefinition> actions;
  for (const ConfigReader& a : r.array(key)) {
    a.allowOnly({"name", "command", "argument"});
    ActionDefinition d;
    d.name = a.string("name");
    d.command = a.choice("command", agentCommands());
    const std::string arg = a.choice("argument", {"none", "object", "held"});
    d.argument = arg == "object" ? ActionDefinition::Argument::kObject
                 : arg == "held" ? ActionDefinition::Argument::kHeld
                                 : ActionDefinition::Argument::kNone;
    actions.push_back(std::move(d));
  }
  if (actions.empty()) r.fail(key, "expected at least one action");
  return ActionVocabulary(std::move(actions));
}

const ActionDefinition* ActionVocabulary::named(const std::string& name) const {
  for (const auto& a : actions_) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

const ActionDefinition* ActionVocabulary::withCommand(const std::string& command) const {
  for (const auto& a : actions_) {
    if (a.command == command) return &a;
  }
  return nullptr;
}

}  // namespace fetchworld::agent
