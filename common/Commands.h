#pragma once
// The protocol's commands in one table: the name each goes by (in Welcome's
// action lists, ACTED world events and the agent's action data), the Command
// field it is, whether only the teacher may send it, and what an agent must
// fill in to send it. A new command is a field in proto/fetchworld.proto, a
// row here and a case in sim::Simulation::apply.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fetchworld.pb.h"

namespace fetchworld {

struct CommandInfo {
  // What a sender fills in. kText, kTeacher: more than one point or number.
  enum class Argument { kNone, kPoint, kAngle, kDistance, kText, kTeacher };
  const char* name;
  wire::Command::ActionCase action;
  bool teacher_only;
  Argument argument;
};

// Every command, in the order Welcome lists them.
const std::vector<CommandInfo>& commandTable();
const CommandInfo* findCommand(std::string_view name);
const CommandInfo* findCommand(wire::Command::ActionCase action);
// The names of the commands a role may send.
std::vector<std::string> commandNames(bool teacher);

// A command that takes at most a point (goto's target, lift's point) or one
// number (turn's angle, step's distance); nullopt for one that takes more.
std::optional<wire::Command> makeCommand(const CommandInfo& info, const Eigen::Vector3d& point,
                                         double number);

}  // namespace fetchworld
