#pragma once
// The actions this body may take (agent/data/agent.json's "actions"): the
// names the agent reasons with, bound to the world server's commands and to
// what each takes (nothing, a perceived object, the object in hand). Shared
// by agentd's mind and the baseline learners, so that both act alike.

#include <string>
#include <vector>

#include "common/ConfigReader.h"

namespace fetchworld::agent {

struct ActionDefinition {
  enum class Argument { kNone, kObject, kHeld };
  std::string name;  // as the agent reasons with it: (GroundedSchemaNode name)
  std::string
      command;  // the server command (common/Commands.h) that takes at most a point or a number
  Argument argument = Argument::kNone;
};

class ActionVocabulary {
 public:
  ActionVocabulary() = default;
  explicit ActionVocabulary(std::vector<ActionDefinition> actions) : actions_(std::move(actions)) {}
  // Reads the array `key` of `reader`; throws ConfigError naming the file and field.
  static ActionVocabulary load(const ConfigReader& reader, const std::string& key);

  const std::vector<ActionDefinition>& all() const { return actions_; }
  std::vector<ActionDefinition>& all() { return actions_; }
  bool empty() const { return actions_.empty(); }
  // None when the body has no action of that name (or bound to that command).
  const ActionDefinition* named(const std::string& name) const;
  const ActionDefinition* withCommand(const std::string& command) const;

 private:
  std::vector<ActionDefinition> actions_;
};

}  // namespace fetchworld::agent
