#include "agent/actions/ActionCommand.h"

#include <cassert>

#include "common/Commands.h"

namespace fetchworld::agent {

std::optional<wire::Command> actionCommand(const ActionDefinition& action,
                                           const Eigen::Vector3d& point, std::mt19937_64& rng) {
  const CommandInfo* info = findCommand(action.command);
  assert(info);  // ActionVocabulary::load admits only the table's commands
  double number = 0;
  if (info->argument == CommandInfo::Argument::kAngle) {
    number = std::uniform_real_distribution<double>(-3, 3)(rng);
  } else if (info->argument == CommandInfo::Argument::kDistance) {
    number = std::uniform_real_distribution<double>(-1, 1)(rng);
  }
  return makeCommand(*info, point, number);
}

}  // namespace fetchworld::agent
