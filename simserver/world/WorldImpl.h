#pragma once
// The World's private state, shared by the files that implement it (as
// Box2D's world.h is shared by body.c, contact.c, ...): World.cpp (ODE
// set-up, the step, accessors), Contacts.cpp (contact materials and touch),
// AvatarControl.cpp (motor actions and their statuses), WorldCommands.cpp (what
// avatars and the teacher can do) and PerceptionQueries.cpp (rays and
// overlap probes). Not part of the library's interface.

#include <cstdint>
#include <string>
#include <vector>

#include <ode/ode.h>

#include "common/Footprint.h"
#include "simserver/world/World.h"

namespace fetchworld::sim {

inline constexpr double kPi = 3.14159265358979323846;

// Geom user data says what a geom belongs to: kind in the high bits, index below.
enum class GeomKind : std::uintptr_t { kStatic = 1, kObject = 2, kAvatar = 3 };
void* geomTag(GeomKind kind, std::size_t index);
GeomKind tagKind(dGeomID g);
int tagIndex(dGeomID g);

inline Eigen::Vector3d toEigen(const dReal* v) {
  return {v[0], v[1], v[2]};
}
double wrapAngle(double a);

enum class ActionKind { kNone, kGoto, kTurn, kStep, kSit };

// The persistent action an avatar is carrying out.
struct Action {
  Action() = default;
  Action(ActionKind k, const char* n, std::uint64_t id) : kind(k), request_id(id), name(n) {}
  ActionKind kind = ActionKind::kNone;
  std::uint64_t request_id = 0;
  std::string name;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  int object = -1;       // goto: the object followed, if any
  int avatar = -1;       // goto: the avatar followed, if any
  double remaining = 0;  // turn: radians left; step: metres left (signed)
  double started = 0;
  double deadline = 0;
  double best_distance = 0;
  double best_time = 0;
};

struct ObjectBody {
  const ObjectSpec* spec = nullptr;
  dBodyID body = nullptr;
  dGeomID geom = nullptr;
  int holder = -1;
};

struct AvatarBody {
  const AvatarSpec* spec = nullptr;
  dBodyID body = nullptr;
  dGeomID geom = nullptr;
  double yaw = 0;
  Action action;
  int holding = -1;
  double energy = 1.0;
  Eigen::Vector3d last_position = Eigen::Vector3d::Zero();
  AvatarInbox inbox;
};

struct World::Impl {
  WorldSpec spec;
  std::uint64_t seed;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;         // bodies: objects and avatars
  dSpaceID static_space = nullptr;  // floor and walls, kept out of the bodies' quadtree
  dJointGroupID contacts = nullptr;
  mutable dGeomID ray = nullptr;
  std::vector<dGeomID> statics;
  std::vector<ObjectBody> objects;
  std::vector<AvatarBody> avatars;
  std::vector<WorldEvent> events;
  WorldCounters counters;
  std::uint64_t steps = 0;
  double time = 0;

  Impl(const WorldSpec& s, std::uint64_t sd) : spec(s), seed(sd) {}
  ~Impl();

  double dt() const { return spec.physics.step; }

  // World.cpp: ODE set-up and poses.
  void build();
  void resetObjectPose(int i);
  void resetAvatarPose(int i);
  static void setYaw(dBodyID body, double yaw);
  Eigen::Vector3d avatarPosition(int a) const { return toEigen(dBodyGetPosition(avatars[a].body)); }
  Eigen::Vector3d objectPosition(int o) const { return toEigen(dBodyGetPosition(objects[o].body)); }
  Eigen::Vector3d forward(int a) const;
  Footprint avatarFootprint(int a) const;
  // The avatar other than `self` on whose body (within kOnBody) the point
  // lies, when no free object lies as near it: a goto there is a goto to it.
  int avatarAt(const Eigen::Vector3d& point, int self) const;
  // A body that blew up numerically, or an object that left the room, goes
  // back to its start pose.
  void keepInWorld();
  void event(WorldEvent::Kind kind, int actor, int object, const Eigen::Vector3d& where,
             const std::string& text = "", double value = 0);

  // Contacts.cpp: the near callback, contact materials and touch.
  static void nearCallback(void* data, dGeomID g1, dGeomID g2);
  void collide(dGeomID g1, dGeomID g2);

  // AvatarControl.cpp: motor actions, holding, energy, and the one place
  // action statuses are emitted.
  void emit(int a, const Action& action, ActionState state, FailReason reason = FailReason::kNone);
  // An instantaneous action: started and done at once.
  void emitInstant(int a, const char* name, std::uint64_t request_id);
  // Ends the running action, if any, with `state`.
  void finish(int a, ActionState state, FailReason reason = FailReason::kNone);
  // Starts a persistent action, cancelling the running one.
  void begin(int a, Action action);
  // Whether a goto or step made no progress for blocked_after seconds;
  // records progress (distance_left lower than the best by kProgressEpsilon).
  bool blocked(Action& act, double distance_left) const;
  void driveAvatars();
  void driveAvatar(int a);
  // Energy and carried objects after a step.
  void afterStep();
  void grab(int a, int o);
  void release(int a);
  void carry(int a);
  double heldOffset(int a, int o) const;
  Eigen::Vector3d hand(int a) const;

  // WorldCommands.cpp: an utterance heard by every avatar in range (no status).
  void speak(int a, const std::string& text);

  // PerceptionQueries.cpp.
  // True when geom g placed at p overlaps anything in the space.
  bool overlapsAt(dGeomID g, const Eigen::Vector3d& p);
  bool occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to, dGeomID target,
                dGeomID viewer) const;
};

}  // namespace fetchworld::sim
