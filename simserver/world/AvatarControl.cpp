#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "simserver/world/WorldImpl.h"

namespace fetchworld::sim {
namespace {
constexpr double kEnergyPerMetre = 0.01;
constexpr double kEnergyRecoveryPerSecond = 0.02;
constexpr double kProgressEpsilon = 0.05;  // metres of progress that reset the blocked timer
constexpr double kArriveFraction = 0.9;    // goto stops at this fraction of the reach
// A goto to an avatar ends face to face, this far apart: reach says how near
// an object must be to lift it, not how near one comes to a body.
constexpr double kFaceToFace = 0.1;
constexpr double kOnBody = 0.1;  // metres off an avatar's body a goto's point may be
}  // namespace

Footprint World::Impl::avatarFootprint(int a) const {
  const Eigen::Vector3d p = avatarPosition(a);
  const AvatarSpec& s = *avatars[a].spec;
  const Footprint body = Footprint::box(p.head<2>(), avatars[a].yaw, s.size.x(), s.size.y());
  const int o = avatars[a].holding;
  if (o < 0) return body;
  // What it carries comes first: a drop face to face must not land inside the other.
  return body.extendedForward(heldOffset(a, o) +
                              objects[o].spec->extents().head<2>().maxCoeff() / 2);
}

int World::Impl::avatarAt(const Eigen::Vector3d& point, int self) const {
  const Footprint at = Footprint::point(point.head<2>());
  int best = -1;
  double best_gap = kOnBody;
  for (std::size_t b = 0; b < avatars.size(); ++b) {
    if (static_cast<int>(b) == self) continue;
    const double gap = footprintGap(at, avatarFootprint(static_cast<int>(b)));
    if (gap <= best_gap) best = static_cast<int>(b), best_gap = gap;
  }
  if (best < 0) return -1;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    if (objects[o].holder >= 0) continue;
    // The object's whole extent on the floor, however it lies: a point on a
    // stick by the teacher is the stick's, even at the stick's far end.
    const dReal* q = dBodyGetQuaternion(objects[o].body);
    const Eigen::Matrix3d r = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    const Eigen::Vector3d e = r.cwiseAbs() * objects[o].spec->extents();
    const Footprint f =
        Footprint::box(objectPosition(static_cast<int>(o)).head<2>(), 0.0, e.x(), e.y());
    if (footprintGap(at, f) < best_gap) return -1;
  }
  return best;
}

double World::Impl::heldOffset(int a, int o) const {
  return avatars[a].spec->size.x() / 2 + objects[o].spec->extents().head<2>().maxCoeff() / 2 + 0.05;
}

Eigen::Vector3d World::Impl::hand(int a) const {
  const AvatarSpec& s = *avatars[a].spec;
  const double ahead =
      s.size.x() / 2 +
      (avatars[a].holding >= 0 ? heldOffset(a, avatars[a].holding) - s.size.x() / 2 : 0.15);
  return avatarPosition(a) + forward(a) * ahead + Eigen::Vector3d(0, 0, s.size.z() * 0.2);
}

void World::Impl::emit(int a, const Action& action, ActionState state, FailReason reason) {
  avatars[a].inbox.statuses.push_back({action.request_id, action.name, state, reason, time});
}

void World::Impl::emitInstant(int a, const char* name, std::uint64_t request_id) {
  const Action act(ActionKind::kNone, name, request_id);
  emit(a, act, ActionState::kStarted);
  emit(a, act, ActionState::kDone);
}

void World::Impl::finish(int a, ActionState state, FailReason reason) {
  AvatarBody& b = avatars[a];
  if (b.action.kind == ActionKind::kNone) return;
  emit(a, b.action, state, reason);
  b.action = Action{};
}

void World::Impl::begin(int a, Action action) {
  finish(a, ActionState::kFailed, FailReason::kCancelled);
  action.started = time;
  emit(a, action, ActionState::kStarted);
  avatars[a].action = std::move(action);
}

void World::Impl::grab(int a, int o) {
  ObjectBody& ob = objects[o];
  ob.holder = a;
  avatars[a].holding = o;
  dGeomDisable(ob.geom);
  dBodySetKinematic(ob.body);
  carry(a);
}

void World::Impl::release(int a) {
  const int o = avatars[a].holding;
  if (o < 0) return;
  ObjectBody& ob = objects[o];
  ob.holder = -1;
  avatars[a].holding = -1;
  dBodySetDynamic(ob.body);
  dGeomEnable(ob.geom);
  dBodyEnable(ob.body);
}

void World::Impl::carry(int a) {
  const int o = avatars[a].holding;
  if (o < 0) return;
  const Eigen::Vector3d p = hand(a);
  const dReal* v = dBodyGetLinearVel(avatars[a].body);
  dBodySetPosition(objects[o].body, p.x(), p.y(), p.z());
  setYaw(objects[o].body, avatars[a].yaw);
  dBodySetLinearVel(objects[o].body, v[0], v[1], v[2]);
  dBodySetAngularVel(objects[o].body, 0, 0, 0);
}

bool World::Impl::blocked(Action& act, double distance_left) const {
  if (distance_left < act.best_distance - kProgressEpsilon) {
    act.best_distance = distance_left;
    act.best_time = time;
    return false;
  }
  return time - act.best_time > spec.actions.blocked_after;
}

void World::Impl::driveAvatars() {
  for (std::size_t i = 0; i < avatars.size(); ++i) driveAvatar(static_cast<int>(i));
}

void World::Impl::driveAvatar(int a) {
  AvatarBody& b = avatars[a];
  const AvatarSpec& s = *b.spec;
  const Eigen::Vector3d pos = avatarPosition(a);
  const double max_turn = s.turn_rate * dt();
  double speed = 0.0;
  Action& act = b.action;
  switch (act.kind) {
    case ActionKind::kNone:
      break;
    case ActionKind::kSit:
      if (time >= act.deadline) finish(a, ActionState::kDone);
      break;
    case ActionKind::kTurn: {
      const double turn = std::clamp(act.remaining, -max_turn, max_turn);
      b.yaw = wrapAngle(b.yaw + turn);
      act.remaining -= turn;
      if (std::abs(act.remaining) < 1e-9) finish(a, ActionState::kDone);
      break;
    }
    case ActionKind::kGoto: {
      if (act.object >= 0) {
        const int holder = objects[act.object].holder;
        if (holder >= 0 && holder != a) {
          finish(a, ActionState::kFailed, FailReason::kTargetLost);
          break;
        }
        act.target = objectPosition(act.object);
      } else if (act.avatar >= 0) {
        act.target = avatarPosition(act.avatar);
      }
      const Eigen::Vector2d to = (act.target - pos).head<2>();
      // To an avatar, what is left is the gap between the bodies.
      const double dist = act.avatar >= 0
                              ? footprintGap(avatarFootprint(a), avatarFootprint(act.avatar))
                              : to.norm();
      const double arrive = act.avatar >= 0 ? kFaceToFace : s.reach * kArriveFraction;
      if (dist <= arrive) {
        finish(a, ActionState::kDone);
        break;
      }
      const double err = wrapAngle(std::atan2(to.y(), to.x()) - b.yaw);
      b.yaw = wrapAngle(b.yaw + std::clamp(err, -max_turn, max_turn));
      if (std::abs(err) < kPi / 3) {
        speed = s.speed * std::cos(err);
        // Slow down near the goal so that the last step does not overshoot.
        speed = std::min(speed, (dist - arrive) / dt() * 0.5 + 0.05);
      }
      if (blocked(act, dist)) {
        finish(a, ActionState::kFailed, FailReason::kBlocked);
        speed = 0;
        break;
      }
      if (time - act.started > act.deadline) {
        finish(a, ActionState::kFailed, FailReason::kTimeout);
        speed = 0;
      }
      break;
    }
    case ActionKind::kStep: {
      const double travelled = (pos - b.last_position).dot(forward(a));
      act.remaining -= travelled;
      const double left = act.remaining;
      if (std::abs(left) < 0.01) {
        finish(a, ActionState::kDone);
        break;
      }
      speed = std::clamp(left / dt() * 0.5, -s.speed, s.speed);
      if (blocked(act, std::abs(left))) {
        finish(a, ActionState::kFailed, FailReason::kBlocked);
        speed = 0;
      }
      break;
    }
  }
  b.last_position = pos;
  setYaw(b.body, b.yaw);
  const dReal* v = dBodyGetLinearVel(b.body);
  const Eigen::Vector3d fwd = forward(a);
  dBodySetLinearVel(b.body, fwd.x() * speed, fwd.y() * speed, std::min<dReal>(v[2], s.speed * 3));
  dBodySetAngularVel(b.body, 0, 0, 0);
}

void World::Impl::afterStep() {
  for (std::size_t i = 0; i < avatars.size(); ++i) {
    AvatarBody& b = avatars[i];
    const Eigen::Vector3d pos = avatarPosition(static_cast<int>(i));
    const double moved = (pos - b.last_position).head<2>().norm();
    b.energy -= moved * kEnergyPerMetre;
    if (b.action.kind == ActionKind::kNone) b.energy += kEnergyRecoveryPerSecond * dt();
    b.energy = std::clamp(b.energy, 0.0, 1.0);
    carry(static_cast<int>(i));
  }
}

}  // namespace fetchworld::sim
