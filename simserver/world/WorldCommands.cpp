#include <algorithm>
#include <cmath>
#include <optional>

#include "simserver/world/WorldImpl.h"

namespace fetchworld::sim {

std::optional<CommandResult> World::checkAvatar(int avatar, bool none_allowed) const {
  if ((none_allowed && avatar == -1) ||
      (avatar >= 0 && avatar < static_cast<int>(impl_->avatars.size()))) {
    return std::nullopt;
  }
  return CommandResult::reject(Reject::kUnknownTarget,
                               "no avatar with index " + std::to_string(avatar));
}
namespace {
bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}
}  // namespace

CommandResult World::goTo(int avatar, const Eigen::Vector3d& target, double timeout,
                          std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  Impl& m = *impl_;
  if (!finite(target)) return CommandResult::reject(Reject::kBadArgument, "target is not finite");
  if (!std::isfinite(timeout) || timeout < 0) {
    return CommandResult::reject(Reject::kBadArgument, "timeout must be a non-negative number");
  }
  Action act(ActionKind::kGoto, "goto", request_id);
  act.target = target;
  act.deadline = timeout > 0 ? timeout : m.spec.actions.goto_timeout;
  act.avatar = m.avatarAt(target, avatar);
  act.best_distance = act.avatar >= 0
                          ? footprintGap(m.avatarFootprint(avatar), m.avatarFootprint(act.avatar))
                          : (target - m.avatarPosition(avatar)).head<2>().norm();
  act.best_time = m.time;
  m.begin(avatar, act);
  return CommandResult::ok();
}

CommandResult World::goToObject(int avatar, int object, double timeout, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  Impl& m = *impl_;
  if (object < 0 || object >= static_cast<int>(m.objects.size())) {
    return CommandResult::reject(Reject::kUnknownTarget, "no such object");
  }
  const CommandResult r = goTo(avatar, m.objectPosition(object), timeout, request_id);
  if (r.accepted()) {
    Action& act = m.avatars[avatar].action;
    act.object = object;
    act.avatar = -1;  // the object, even beside an avatar
    act.best_distance = (act.target - m.avatarPosition(avatar)).head<2>().norm();
  }
  return r;
}

CommandResult World::goToAvatar(int avatar, int target, double timeout, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  Impl& m = *impl_;
  if (target < 0 || target >= static_cast<int>(m.avatars.size()) || target == avatar) {
    return CommandResult::reject(Reject::kUnknownTarget, "no such other avatar");
  }
  const CommandResult r = goTo(avatar, m.avatarPosition(target), timeout, request_id);
  if (r.accepted()) {
    Action& act = m.avatars[avatar].action;
    act.avatar = target;
    act.best_distance = footprintGap(m.avatarFootprint(avatar), m.avatarFootprint(target));
  }
  return r;
}

CommandResult World::turn(int avatar, double angle, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  if (!std::isfinite(angle) || std::abs(angle) > 4 * kPi) {
    return CommandResult::reject(Reject::kBadArgument, "angle must be finite and within +-4 pi");
  }
  Action act(ActionKind::kTurn, "turn", request_id);
  act.remaining = angle;
  impl_->begin(avatar, act);
  if (angle == 0) impl_->finish(avatar, ActionState::kDone);
  return CommandResult::ok();
}

CommandResult World::stepBy(int avatar, double distance, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  if (!std::isfinite(distance) || std::abs(distance) > 10) {
    return CommandResult::reject(Reject::kBadArgument, "distance must be finite and within +-10 m");
  }
  Action act(ActionKind::kStep, "step", request_id);
  act.remaining = distance;
  act.best_distance = std::abs(distance);
  act.best_time = impl_->time;
  impl_->begin(avatar, act);
  return CommandResult::ok();
}

CommandResult World::stop(int avatar, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  impl_->finish(avatar, ActionState::kFailed, FailReason::kCancelled);
  impl_->emitInstant(avatar, "stop", request_id);
  return CommandResult::ok();
}

CommandResult World::lift(int avatar, const Eigen::Vector3d& point, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  Impl& m = *impl_;
  if (!finite(point)) return CommandResult::reject(Reject::kBadArgument, "point is not finite");
  if (m.avatars[avatar].holding >= 0) {
    return CommandResult::reject(Reject::kHandsFull, "already holding an object; drop it first");
  }
  const Eigen::Vector3d me = m.avatarPosition(avatar);
  const double reach = m.avatars[avatar].spec->reach;
  // The object nearest the point, liftable or not, is the one reached for:
  // a lift at a crate fails, rather than taking the ball hidden behind it,
  // and a lift at a ball beyond reach fails, rather than taking another one
  // nearer the hand. Nearest by centre: a perceived point is an object's
  // centre, and a ball resting against a crate is nearer its own.
  int best = -1;
  double best_distance = m.spec.actions.lift_tolerance;
  for (std::size_t i = 0; i < m.objects.size(); ++i) {
    if (m.objects[i].holder >= 0) continue;
    const double from_point = (m.objectPosition(static_cast<int>(i)) - point).norm();
    if (from_point <= best_distance) {
      best_distance = from_point;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) {
    return CommandResult::reject(
        Reject::kOutOfReach,
        "no object within " + std::to_string(m.spec.actions.lift_tolerance) + " m of that point");
  }
  if (!m.objects[best].spec->liftable) {
    return CommandResult::reject(Reject::kNotLiftable, "the object at that point cannot be lifted");
  }
  if ((m.objectPosition(best) - me).head<2>().norm() > reach) {
    return CommandResult::reject(
        Reject::kOutOfReach,
        "the liftable object at that point is beyond reach (" + std::to_string(reach) + " m)");
  }
  m.grab(avatar, best);
  m.emitInstant(avatar, "lift", request_id);
  m.event(WorldEvent::Kind::kLifted, avatar, best, m.objectPosition(best));
  return CommandResult::ok();
}

CommandResult World::drop(int avatar, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  Impl& m = *impl_;
  const int o = m.avatars[avatar].holding;
  if (o < 0) return CommandResult::reject(Reject::kNotHolding, "not holding anything");
  const AvatarSpec& s = *m.avatars[avatar].spec;
  const Eigen::Vector3d ext = m.objects[o].spec->extents();
  const Eigen::Vector3d fwd = m.forward(avatar);
  const Eigen::Vector3d side(-fwd.y(), fwd.x(), 0);
  const Eigen::Vector3d base = m.avatarPosition(avatar);
  const double half = ext.head<2>().maxCoeff() / 2;
  const double rx = m.spec.room.size.x() / 2 - half - 0.01;
  const double ry = m.spec.room.size.y() / 2 - half - 0.01;
  // In front first; then nearer the body; then to either side, so that a drop
  // at someone's feet lands beside them rather than inside them.
  const double ahead[] = {m.heldOffset(avatar, o), s.size.x() / 2 + half + 0.01};
  const double sideways[] = {0.0, 0.3, -0.3, 0.5, -0.5, 0.7, -0.7};
  m.release(avatar);
  ObjectBody& ob = m.objects[o];
  Eigen::Vector3d chosen = m.hand(avatar);
  bool found = false;
  for (double lateral : sideways) {
    for (double f : ahead) {
      Eigen::Vector3d p = base + fwd * f + side * lateral;
      p.x() = std::clamp(p.x(), -rx, rx);
      p.y() = std::clamp(p.y(), -ry, ry);
      p.z() = ext.z() / 2 + 0.005;
      if (!m.overlapsAt(ob.geom, p)) {
        chosen = p;
        found = true;
        break;
      }
    }
    if (found) break;
  }
  if (!found) {
    m.grab(avatar, o);
    return CommandResult::reject(Reject::kBusy, "no free floor in front of the avatar to drop on");
  }
  dBodySetPosition(ob.body, chosen.x(), chosen.y(), chosen.z());
  dBodySetLinearVel(ob.body, 0, 0, 0);
  dBodySetAngularVel(ob.body, 0, 0, 0);
  dBodyEnable(ob.body);
  m.emitInstant(avatar, "drop", request_id);
  m.event(WorldEvent::Kind::kDropped, avatar, o, chosen);
  return CommandResult::ok();
}

void World::Impl::speak(int a, const std::string& text) {
  const Eigen::Vector3d from = avatarPosition(a);
  for (std::size_t i = 0; i < avatars.size(); ++i) {
    if (static_cast<int>(i) == a) continue;
    if ((avatarPosition(static_cast<int>(i)) - from).norm() > spec.perception.hearing_range) {
      continue;
    }
    avatars[i].inbox.heard.push_back({from, text, time});
  }
  event(WorldEvent::Kind::kSaid, a, -1, from, text);
}

CommandResult World::say(int avatar, const std::string& text, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  Impl& m = *impl_;
  if (text.empty()) return CommandResult::reject(Reject::kBadArgument, "nothing to say");
  if (text.size() > m.spec.actions.max_say_length) {
    return CommandResult::reject(
        Reject::kBadArgument,
        "text longer than " + std::to_string(m.spec.actions.max_say_length) + " bytes");
  }
  m.speak(avatar, text);
  m.emitInstant(avatar, "say", request_id);
  return CommandResult::ok();
}

CommandResult World::jump(int avatar, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  Impl& m = *impl_;
  const double ground = m.avatars[avatar].spec->size.z() / 2;
  if (m.avatarPosition(avatar).z() > ground + 0.05) {
    return CommandResult::reject(Reject::kBusy, "already in the air");
  }
  const dReal* v = dBodyGetLinearVel(m.avatars[avatar].body);
  dBodySetLinearVel(m.avatars[avatar].body, v[0], v[1], m.spec.actions.jump_speed);
  m.emitInstant(avatar, "jump", request_id);
  return CommandResult::ok();
}

CommandResult World::sit(int avatar, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  Action act(ActionKind::kSit, "sit", request_id);
  act.deadline = impl_->time + impl_->spec.actions.sit_duration;
  impl_->begin(avatar, act);
  return CommandResult::ok();
}

CommandResult World::bark(int avatar, std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  // A bark is heard as the word "woof" (not bound by max_say_length: it is no speech).
  impl_->speak(avatar, "woof");
  impl_->emitInstant(avatar, "bark", request_id);
  return CommandResult::ok();
}

CommandResult World::throwObject(int avatar, const std::string& object,
                                 const Eigen::Vector3d& direction, double speed,
                                 std::uint64_t request_id) {
  if (auto bad = checkAvatar(avatar)) return *bad;
  Impl& m = *impl_;
  if (!finite(direction) || direction.norm() < 1e-6) {
    return CommandResult::reject(Reject::kBadArgument, "direction must be a non-zero vector");
  }
  if (!std::isfinite(speed) || speed <= 0 || speed > 30) {
    return CommandResult::reject(Reject::kBadArgument, "speed must be in (0, 30] m/s");
  }
  int o = m.avatars[avatar].holding;
  if (!object.empty()) {
    const int named = findObject(object);
    if (named < 0)
      return CommandResult::reject(Reject::kUnknownTarget, "no object '" + object + "'");
    if (!m.objects[named].spec->liftable) {
      return CommandResult::reject(Reject::kBadArgument, "'" + object + "' is not liftable");
    }
    const int holder = m.objects[named].holder;
    if (holder >= 0 && holder != avatar) {
      return CommandResult::reject(Reject::kBusy,
                                   "'" + object + "' is held by " + m.avatars[holder].spec->name);
    }
    if (o >= 0 && o != named) {
      return CommandResult::reject(Reject::kHandsFull, "holding another object");
    }
    if (o < 0) m.grab(avatar, named);
    o = named;
  }
  if (o < 0) return CommandResult::reject(Reject::kNotHolding, "nothing to throw");
  const Eigen::Vector3d dir = direction.normalized();
  const Eigen::Vector3d start = m.hand(avatar) + Eigen::Vector3d(0, 0, 0.2);
  m.release(avatar);
  ObjectBody& ob = m.objects[o];
  dBodySetPosition(ob.body, start.x(), start.y(), start.z());
  dBodySetLinearVel(ob.body, dir.x() * speed, dir.y() * speed, dir.z() * speed);
  dBodySetAngularVel(ob.body, 0, 0, 0);
  dBodyEnable(ob.body);
  m.emitInstant(avatar, "throw", request_id);
  m.event(WorldEvent::Kind::kThrown, avatar, o, start, "", speed);
  return CommandResult::ok();
}

CommandResult World::reward(int from_avatar, const std::string& agent, double value) {
  if (auto bad = checkAvatar(from_avatar, true)) return *bad;
  Impl& m = *impl_;
  const int a = findAvatar(agent);
  if (a < 0 || m.avatars[a].spec->role != AvatarRole::kAgent) {
    return CommandResult::reject(Reject::kUnknownTarget, "no agent avatar '" + agent + "'");
  }
  if (!(std::abs(value) <= m.spec.actions.max_reward)) {  // NaN and infinities fail too
    return CommandResult::reject(Reject::kBadArgument,
                                 "a reward's value must be finite and within +-" +
                                     std::to_string(m.spec.actions.max_reward));
  }
  m.avatars[a].inbox.rewards.push_back({value, m.time});
  m.event(WorldEvent::Kind::kRewarded, from_avatar, -1, m.avatarPosition(a), agent, value);
  return CommandResult::ok();
}

CommandResult World::place(int by_avatar, const std::string& object,
                           const Eigen::Vector3d& position, std::optional<double> yaw) {
  if (auto bad = checkAvatar(by_avatar, true)) return *bad;
  Impl& m = *impl_;
  const int o = findObject(object);
  if (o < 0) {
    const int a = findAvatar(object);
    if (a < 0) {
      return CommandResult::reject(Reject::kUnknownTarget, "no object or avatar '" + object + "'");
    }
    return placeAvatar(a, position, yaw);
  }
  if (yaw) return CommandResult::reject(Reject::kBadArgument, "a yaw places avatars, not objects");
  if (!finite(position) || std::abs(position.x()) > m.spec.room.size.x() / 2 ||
      std::abs(position.y()) > m.spec.room.size.y() / 2 || position.z() < 0 || position.z() > 10) {
    return CommandResult::reject(Reject::kBadArgument, "position lies outside the room");
  }
  ObjectBody& ob = m.objects[o];
  if (ob.holder >= 0) m.release(ob.holder);
  if (m.overlapsAt(ob.geom, position)) {
    return CommandResult::reject(Reject::kBadArgument, "that position is occupied");
  }
  dBodySetPosition(ob.body, position.x(), position.y(), position.z());
  dBodySetLinearVel(ob.body, 0, 0, 0);
  dBodySetAngularVel(ob.body, 0, 0, 0);
  dBodyEnable(ob.body);
  m.event(WorldEvent::Kind::kPlaced, by_avatar, o, position);
  return CommandResult::ok();
}

CommandResult World::placeAvatar(int a, const Eigen::Vector3d& position,
                                 std::optional<double> yaw) {
  Impl& m = *impl_;
  AvatarBody& b = m.avatars[a];
  const Eigen::Vector3d half = b.spec->size / 2;
  // Standing on the floor: the height is the avatar's own.
  const Eigen::Vector3d at(position.x(), position.y(), b.spec->position.z());
  if (!finite(position) || (yaw && !std::isfinite(*yaw)) ||
      std::abs(at.x()) > m.spec.room.size.x() / 2 - half.head<2>().maxCoeff() ||
      std::abs(at.y()) > m.spec.room.size.y() / 2 - half.head<2>().maxCoeff()) {
    return CommandResult::reject(Reject::kBadArgument, "position lies outside the room");
  }
  if (m.overlapsAt(b.geom, at)) {
    return CommandResult::reject(Reject::kBadArgument, "that position is occupied");
  }
  m.finish(a, ActionState::kFailed, FailReason::kCancelled);
  dBodySetPosition(b.body, at.x(), at.y(), at.z());
  if (yaw) {
    b.yaw = *yaw;
    m.setYaw(b.body, *yaw);
  }
  dBodySetLinearVel(b.body, 0, 0, 0);
  dBodySetAngularVel(b.body, 0, 0, 0);
  b.last_position = at;
  return CommandResult::ok();
}

CommandResult World::resetObject(int by_avatar, const std::string& object) {
  if (auto bad = checkAvatar(by_avatar, true)) return *bad;
  const int o = findObject(object);
  if (o < 0) return CommandResult::reject(Reject::kUnknownTarget, "no object '" + object + "'");
  impl_->resetObjectPose(o);
  impl_->event(WorldEvent::Kind::kPlaced, by_avatar, o, impl_->objectPosition(o));
  return CommandResult::ok();
}

void World::resetEpisode(int by_avatar, bool timed_out, bool last) {
  Impl& m = *impl_;
  for (std::size_t i = 0; i < m.avatars.size(); ++i) {
    m.finish(static_cast<int>(i), ActionState::kFailed, FailReason::kCancelled);
    m.release(static_cast<int>(i));
    m.resetAvatarPose(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < m.objects.size(); ++i) m.resetObjectPose(static_cast<int>(i));
  dRandSetSeed(static_cast<unsigned long>(m.seed));
  m.event(WorldEvent::Kind::kEpisodeReset, checkAvatar(by_avatar, true) ? -1 : by_avatar, -1,
          Eigen::Vector3d::Zero(),
          std::string(timed_out ? kTimedOut : "") + (timed_out && last ? ", " : "") +
              (last ? kTeachingEnded : ""));
}

}  // namespace fetchworld::sim
