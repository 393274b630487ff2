#include "simserver/CommandRouting.h"

#include "common/Commands.h"
#include "common/WireGeometry.h"

namespace fetchworld::sim {

CommandResult applyCommand(World& w, const CommandSender& sender, const wire::Command& cmd,
                           std::uint64_t id) {
  using wire::Command;
  if (cmd.action_case() == Command::ACTION_NOT_SET) {
    return CommandResult::reject(Reject::kNoAction, "the command carries no action");
  }
  if (cmd.action_case() == Command::kWait) return CommandResult::ok();
  if (sender.avatar < 0) {
    return CommandResult::reject(Reject::kNotAllowed, "observers may only wait");
  }
  const CommandInfo* info = findCommand(cmd.action_case());
  if (!info) return CommandResult::reject(Reject::kNoAction, "unknown action");
  if (info->teacher_only && !sender.teacher) {
    return CommandResult::reject(Reject::kNotAllowed,
                                 "only the teacher may throw, reward, place or reset");
  }
  const int a = sender.avatar;
  switch (cmd.action_case()) {
    case Command::kGoto: {
      const wire::Goto& g = cmd.goto_();
      if (g.object().empty()) return w.goTo(a, toEigen(g.target()), g.timeout(), id);
      const Target t = sender.resolve(g.object());
      if (t.object >= 0) return w.goToObject(a, t.object, g.timeout(), id);
      if (t.avatar >= 0) return w.goToAvatar(a, t.avatar, g.timeout(), id);
      return CommandResult::reject(Reject::kUnknownTarget,
                                   "no object or avatar '" + g.object() + "' known to this client");
    }
    case Command::kTurn:
      return w.turn(a, cmd.turn().angle(), id);
    case Command::kStep:
      return w.stepBy(a, cmd.step().distance(), id);
    case Command::kStop:
      return w.stop(a, id);
    case Command::kLift:
      return w.lift(a, toEigen(cmd.lift().point()), id);
    case Command::kDrop:
      return w.drop(a, id);
    case Command::kSay:
      return w.say(a, cmd.say().text(), id);
    case Command::kJump:
      return w.jump(a, id);
    case Command::kSit:
      return w.sit(a, id);
    case Command::kBark:
      return w.bark(a, id);
    case Command::kThrow:
      return w.throwObject(a, cmd.throw_().object(), toEigen(cmd.throw_().direction()),
                           cmd.throw_().speed(), id);
    case Command::kReward:
      return w.reward(a, cmd.reward().agent(), cmd.reward().value());
    case Command::kPlace:
      return w.place(
          a, cmd.place().object(), toEigen(cmd.place().position()),
          cmd.place().has_yaw() ? std::optional<double>(cmd.place().yaw()) : std::nullopt);
    case Command::kResetObject:
      return w.resetObject(a, cmd.reset_object().object());
    case Command::kResetEpisode:
      w.resetEpisode(a, cmd.reset_episode().timed_out(), cmd.reset_episode().last());
      return CommandResult::ok();
    default:
      break;
  }
  return CommandResult::reject(Reject::kNoAction, "unknown action");
}

}  // namespace fetchworld::sim
