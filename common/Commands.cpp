#include "common/Commands.h"

#include "common/WireGeometry.h"

namespace fetchworld {

const std::vector<CommandInfo>& commandTable() {
  using A = CommandInfo::Argument;
  using C = wire::Command;
  static const std::vector<CommandInfo> table = {
      {"goto", C::kGoto, false, A::kPoint},
      {"turn", C::kTurn, false, A::kAngle},
      {"step", C::kStep, false, A::kDistance},
      {"stop", C::kStop, false, A::kNone},
      {"lift", C::kLift, false, A::kPoint},
      {"drop", C::kDrop, false, A::kNone},
      {"say", C::kSay, false, A::kText},
      {"jump", C::kJump, false, A::kNone},
      {"sit", C::kSit, false, A::kNone},
      {"bark", C::kBark, false, A::kNone},
      {"wait", C::kWait, false, A::kNone},
      {"throw", C::kThrow, true, A::kTeacher},
      {"reward", C::kReward, true, A::kTeacher},
      {"place", C::kPlace, true, A::kTeacher},
      {"reset_object", C::kResetObject, true, A::kTeacher},
      {"reset_episode", C::kResetEpisode, true, A::kNone},
  };
  return table;
}

const CommandInfo* findCommand(std::string_view name) {
  for (const auto& c : commandTable()) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

const CommandInfo* findCommand(wire::Command::ActionCase action) {
  for (const auto& c : commandTable()) {
    if (c.action == action) return &c;
  }
  return nullptr;
}

std::vector<std::string> commandNames(bool teacher) {
  std::vector<std::string> out;
  for (const auto& c : commandTable()) {
    if (teacher || !c.teacher_only) out.emplace_back(c.name);
  }
  return out;
}

std::optional<wire::Command> makeCommand(const CommandInfo& info, const Eigen::Vector3d& point,
                                         double number) {
  wire::Command c;
  const auto* field = wire::Command::descriptor()->FindFieldByNumber(info.action);
  switch (info.argument) {
    case CommandInfo::Argument::kPoint:
      setVec3(info.action == wire::Command::kGoto ? c.mutable_goto_()->mutable_target()
                                                  : c.mutable_lift()->mutable_point(),
              point);
      return c;
    case CommandInfo::Argument::kAngle:
      c.mutable_turn()->set_angle(number);
      return c;
    case CommandInfo::Argument::kDistance:
      c.mutable_step()->set_distance(number);
      return c;
    case CommandInfo::Argument::kNone:
      // An empty message of the command's own type selects it.
      c.GetReflection()->MutableMessage(&c, field);
      return c;
    case CommandInfo::Argument::kText:
    case CommandInfo::Argument::kTeacher:
      break;
  }
  return std::nullopt;
}

}  // namespace fetchworld
