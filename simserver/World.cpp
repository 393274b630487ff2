#include "simserver/World.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <ode/ode.h>

#include "common/Log.h"

namespace fetchworld::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxContacts = 8;
constexpr std::size_t kMaxTouchPerPercept = 16;
constexpr double kEnergyPerMetre = 0.01;
constexpr double kEnergyRecoveryPerSecond = 0.02;
constexpr double kProgressEpsilon = 0.05;   // metres of progress that reset the blocked timer
constexpr double kArriveFraction = 0.9;     // goto stops at this fraction of the reach
constexpr double kMaxAngularSpeed = 200.0;  // rad/s
constexpr double kMaxLinearSpeed = 60.0;    // m/s

// Geom user data says what a geom belongs to: kind in the high bits, index below.
enum class GeomKind : std::uintptr_t { kStatic = 1, kObject = 2, kAvatar = 3 };
void* geomTag(GeomKind kind, std::size_t index) {
  return reinterpret_cast<void*>((static_cast<std::uintptr_t>(kind) << 24) | index);
}
GeomKind tagKind(dGeomID g) {
  return static_cast<GeomKind>(reinterpret_cast<std::uintptr_t>(dGeomGetData(g)) >> 24);
}
int tagIndex(dGeomID g) {
  return static_cast<int>(reinterpret_cast<std::uintptr_t>(dGeomGetData(g)) & 0xffffff);
}

double wrapAngle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

Eigen::Vector3d toEigen(const dReal* v) {
  return {v[0], v[1], v[2]};
}

void odeError(int num, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  throw std::runtime_error("ODE error " + std::to_string(num) + ": " + text);
}

void odeMessage(int num, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  FW_LOG(kWarn, "ode") << "message " << num << ": " << text;
}

void initOdeOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(odeError);
    dSetDebugHandler(odeError);
    dSetMessageHandler(odeMessage);
  });
}

enum class ActionKind { kNone, kGoto, kTurn, kStep, kSit };

struct Action {
  Action() = default;
  Action(ActionKind k, const char* n, std::uint64_t id) : kind(k), request_id(id), name(n) {}
  ActionKind kind = ActionKind::kNone;
  std::uint64_t request_id = 0;
  std::string name;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  int object = -1;       // goto: the object followed, if any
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

}  // namespace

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
  std::vector<wire::WorldEvent> events;
  WorldCounters counters;
  std::uint64_t steps = 0;
  double time = 0;

  explicit Impl(const WorldSpec& s, std::uint64_t sd) : spec(s), seed(sd) {}

  ~Impl() {
    if (ray) dGeomDestroy(ray);
    if (contacts) dJointGroupDestroy(contacts);
    if (space) dSpaceDestroy(space);  // destroys the geoms it holds
    if (static_space) dSpaceDestroy(static_space);
    if (world) dWorldDestroy(world);
  }

  double dt() const { return spec.physics.step; }

  void build() {
    world = dWorldCreate();
    {
      // Objects move on a floor: a quadtree over the room beat the hash and
      // sweep-and-prune spaces by 3x and 1.5x in scripts/bench-world.
      const dVector3 centre = {0, 0, 0, 0};
      const dVector3 extents = {spec.room.size.x() + 2, spec.room.size.y() + 2, 20, 0};
      space = dQuadTreeSpaceCreate(nullptr, centre, extents, 6);
    }
    static_space = dSimpleSpaceCreate(nullptr);
    contacts = dJointGroupCreate(0);
    ray = dCreateRay(nullptr, 1.0);
    dWorldSetGravity(world, spec.physics.gravity.x(), spec.physics.gravity.y(),
                     spec.physics.gravity.z());
    dWorldSetQuickStepNumIterations(world, spec.physics.iterations);
    dWorldSetERP(world, 0.2);
    dWorldSetCFM(world, 1e-5);
    dWorldSetContactSurfaceLayer(world, 0.001);
    dWorldSetContactMaxCorrectingVel(world, 5.0);
    dRandSetSeed(static_cast<unsigned long>(seed));
    // Objects at rest stop being integrated until something touches them:
    // what keeps a 1000-object room faster than real time.
    dWorldSetAutoDisableFlag(world, 1);
    dWorldSetAutoDisableLinearThreshold(world, 0.01);
    dWorldSetAutoDisableAngularThreshold(world, 0.02);
    dWorldSetAutoDisableSteps(world, 20);
    dWorldSetAutoDisableTime(world, 0);

    const RoomSpec& room = spec.room;
    dGeomID floor = dCreatePlane(static_space, 0, 0, 1, 0);
    dGeomSetData(floor, geomTag(GeomKind::kStatic, 0));
    statics.push_back(floor);
    const double hx = room.size.x() / 2, hy = room.size.y() / 2, t = room.wall_thickness;
    const double h = room.wall_height;
    struct Wall {
      double x, y, lx, ly;
    };
    const Wall walls[] = {{hx + t / 2, 0, t, room.size.y() + 2 * t},
                          {-hx - t / 2, 0, t, room.size.y() + 2 * t},
                          {0, hy + t / 2, room.size.x(), t},
                          {0, -hy - t / 2, room.size.x(), t}};
    for (const Wall& w : walls) {
      dGeomID g = dCreateBox(static_space, w.lx, w.ly, h);
      dGeomSetPosition(g, w.x, w.y, h / 2);
      dGeomSetData(g, geomTag(GeomKind::kStatic, statics.size()));
      statics.push_back(g);
    }

    objects.resize(spec.objects.size());
    for (std::size_t i = 0; i < spec.objects.size(); ++i) {
      const ObjectSpec& o = spec.objects[i];
      ObjectBody& b = objects[i];
      b.spec = &o;
      b.body = dBodyCreate(world);
      dMass m;
      switch (o.shape) {
        case Shape::kSphere:
          b.geom = dCreateSphere(space, o.radius);
          dMassSetSphereTotal(&m, o.mass, o.radius);
          break;
        case Shape::kCylinder:
          b.geom = dCreateCylinder(space, o.radius, o.length);
          dMassSetCylinderTotal(&m, o.mass, 3, o.radius, o.length);
          break;
        case Shape::kBox:
          b.geom = dCreateBox(space, o.box_size.x(), o.box_size.y(), o.box_size.z());
          dMassSetBoxTotal(&m, o.mass, o.box_size.x(), o.box_size.y(), o.box_size.z());
          break;
      }
      dBodySetMass(b.body, &m);
      dGeomSetBody(b.geom, b.body);
      dGeomSetData(b.geom, geomTag(GeomKind::kObject, i));
      dBodySetAngularDamping(b.body, spec.physics.angular_damping);
      // Bounds that no real throw reaches, so that a bad contact cannot spin a body to infinity.
      dBodySetMaxAngularSpeed(b.body, kMaxAngularSpeed);
      resetObjectPose(static_cast<int>(i));
    }

    avatars.resize(spec.avatars.size());
    for (std::size_t i = 0; i < spec.avatars.size(); ++i) {
      const AvatarSpec& a = spec.avatars[i];
      AvatarBody& b = avatars[i];
      b.spec = &a;
      b.body = dBodyCreate(world);
      b.geom = dCreateBox(space, a.size.x(), a.size.y(), a.size.z());
      dMass m;
      dMassSetBoxTotal(&m, a.mass, a.size.x(), a.size.y(), a.size.z());
      dBodySetMass(b.body, &m);
      dGeomSetBody(b.geom, b.body);
      dGeomSetData(b.geom, geomTag(GeomKind::kAvatar, i));
      dBodySetAutoDisableFlag(b.body, 0);
      resetAvatarPose(static_cast<int>(i));
    }
  }

  void resetObjectPose(int i) {
    ObjectBody& b = objects[i];
    if (b.holder >= 0) release(b.holder);
    const ObjectSpec& o = *b.spec;
    dBodySetPosition(b.body, o.position.x(), o.position.y(), o.position.z());
    setYaw(b.body, o.yaw);
    dBodySetLinearVel(b.body, 0, 0, 0);
    dBodySetAngularVel(b.body, 0, 0, 0);
    dBodyEnable(b.body);
  }

  void resetAvatarPose(int i) {
    AvatarBody& b = avatars[i];
    const AvatarSpec& a = *b.spec;
    dBodySetPosition(b.body, a.position.x(), a.position.y(), a.position.z());
    b.yaw = a.yaw;
    setYaw(b.body, a.yaw);
    dBodySetLinearVel(b.body, 0, 0, 0);
    dBodySetAngularVel(b.body, 0, 0, 0);
    b.energy = 1.0;
    b.last_position = a.position;
  }

  static void setYaw(dBodyID body, double yaw) {
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0, 0, 1, yaw);
    dBodySetRotation(body, r);
  }

  Eigen::Vector3d avatarPosition(int a) const { return toEigen(dBodyGetPosition(avatars[a].body)); }
  Eigen::Vector3d objectPosition(int o) const { return toEigen(dBodyGetPosition(objects[o].body)); }
  Eigen::Vector3d forward(int a) const {
    return {std::cos(avatars[a].yaw), std::sin(avatars[a].yaw), 0};
  }

  double heldOffset(int a, int o) const {
    return avatars[a].spec->size.x() / 2 + objects[o].spec->extents().head<2>().maxCoeff() / 2 +
           0.05;
  }

  Eigen::Vector3d hand(int a) const {
    const AvatarSpec& s = *avatars[a].spec;
    const double ahead =
        s.size.x() / 2 +
        (avatars[a].holding >= 0 ? heldOffset(a, avatars[a].holding) - s.size.x() / 2 : 0.15);
    return avatarPosition(a) + forward(a) * ahead + Eigen::Vector3d(0, 0, s.size.z() * 0.2);
  }

  wire::ActionStatus status(const Action& action, wire::ActionState state,
                            wire::FailReason reason = wire::FAIL_NONE) const {
    wire::ActionStatus s;
    s.set_request_id(action.request_id);
    s.set_action(action.name);
    s.set_state(state);
    s.set_reason(reason);
    s.set_time(time);
    return s;
  }

  void emit(int a, const Action& action, wire::ActionState state,
            wire::FailReason reason = wire::FAIL_NONE) {
    avatars[a].inbox.statuses.push_back(status(action, state, reason));
  }

  // Reports an instantaneous action as started and done at once.
  void emitInstant(int a, const char* name, std::uint64_t request_id) {
    const Action act(ActionKind::kNone, name, request_id);
    emit(a, act, wire::ACTION_STARTED);
    emit(a, act, wire::ACTION_DONE);
  }

  void finish(int a, wire::ActionState state, wire::FailReason reason = wire::FAIL_NONE) {
    AvatarBody& b = avatars[a];
    if (b.action.kind == ActionKind::kNone) return;
    emit(a, b.action, state, reason);
    b.action = Action{};
  }

  void begin(int a, Action action) {
    finish(a, wire::ACTION_FAILED, wire::FAIL_CANCELLED);
    action.started = time;
    emit(a, action, wire::ACTION_STARTED);
    avatars[a].action = std::move(action);
  }

  void event(wire::WorldEvent::Kind kind, int actor, int object, const Eigen::Vector3d& where,
             const std::string& text = "", double value = 0) {
    wire::WorldEvent e;
    e.set_kind(kind);
    if (actor >= 0) e.set_actor(avatars[actor].spec->name);
    if (object >= 0) e.set_object(objects[object].spec->name);
    e.mutable_position()->set_x(where.x());
    e.mutable_position()->set_y(where.y());
    e.mutable_position()->set_z(where.z());
    e.set_text(text);
    e.set_value(value);
    e.set_time(time);
    events.push_back(std::move(e));
  }

  void grab(int a, int o) {
    ObjectBody& ob = objects[o];
    ob.holder = a;
    avatars[a].holding = o;
    dGeomDisable(ob.geom);
    dBodySetKinematic(ob.body);
    carry(a);
  }

  void release(int a) {
    const int o = avatars[a].holding;
    if (o < 0) return;
    ObjectBody& ob = objects[o];
    ob.holder = -1;
    avatars[a].holding = -1;
    dBodySetDynamic(ob.body);
    dGeomEnable(ob.geom);
    dBodyEnable(ob.body);
  }

  void carry(int a) {
    const int o = avatars[a].holding;
    if (o < 0) return;
    const Eigen::Vector3d p = hand(a);
    const dReal* v = dBodyGetLinearVel(avatars[a].body);
    dBodySetPosition(objects[o].body, p.x(), p.y(), p.z());
    setYaw(objects[o].body, avatars[a].yaw);
    dBodySetLinearVel(objects[o].body, v[0], v[1], v[2]);
    dBodySetAngularVel(objects[o].body, 0, 0, 0);
  }

  // True when geom g placed at p overlaps anything in the space.
  bool overlapsAt(dGeomID g, const Eigen::Vector3d& p) {
    const dReal* old = dGeomGetPosition(g);
    const Eigen::Vector3d saved = toEigen(old);
    dGeomSetPosition(g, p.x(), p.y(), p.z());
    dGeomEnable(g);
    struct Probe {
      dGeomID self;
      bool hit = false;
    } probe{g};
    dSpaceCollide2(
        g, reinterpret_cast<dGeomID>(space), &probe, [](void* data, dGeomID a, dGeomID b) {
          auto* pr = static_cast<Probe*>(data);
          if (pr->hit) return;
          dGeomID other = a == pr->self ? b : a;
          if (other == pr->self) return;
          dContactGeom c[1];
          if (dCollide(pr->self, other, 1, c, sizeof(dContactGeom)) > 0 && c[0].depth > 1e-4) {
            pr->hit = true;
          }
        });
    dGeomSetPosition(g, saved.x(), saved.y(), saved.z());
    return probe.hit;
  }

  static void nearCallback(void* data, dGeomID g1, dGeomID g2) {
    static_cast<Impl*>(data)->collide(g1, g2);
  }

  void collide(dGeomID g1, dGeomID g2) {
    dBodyID b1 = dGeomGetBody(g1), b2 = dGeomGetBody(g2);
    // The space also pairs static geoms with each other (the walls meet at the corners).
    if (!b1 && !b2) return;
    // Resting bodies are not integrated; contacts among them would be thrown away.
    if ((!b1 || !dBodyIsEnabled(b1)) && (!b2 || !dBodyIsEnabled(b2))) return;
    if (b1 && b2 && dAreConnected(b1, b2)) return;
    dContact contact[kMaxContacts];
    const int n = dCollide(g1, g2, kMaxContacts, &contact[0].geom, sizeof(dContact));
    if (n == 0) return;
    const GeomKind k1 = tagKind(g1), k2 = tagKind(g2);
    const bool avatar_involved = k1 == GeomKind::kAvatar || k2 == GeomKind::kAvatar;
    const bool static_involved = k1 == GeomKind::kStatic || k2 == GeomKind::kStatic;
    double mu = spec.room.friction, bounce = spec.room.restitution;
    bool rolling = false;
    auto surface = [&](dGeomID g, GeomKind k, bool first) {
      if (k == GeomKind::kObject) {
        const ObjectSpec& o = *objects[tagIndex(g)].spec;
        mu = first ? o.friction : std::sqrt(mu * o.friction);
        bounce = first ? o.restitution : std::max(bounce, o.restitution);
        rolling = rolling || o.shape != Shape::kBox;
      } else if (k == GeomKind::kAvatar) {
        bounce = first ? 0.0 : bounce;
        mu = first ? 0.5 : mu;
      }
    };
    if (k1 != GeomKind::kStatic) {
      surface(g1, k1, true);
      if (k2 != GeomKind::kStatic) surface(g2, k2, false);
    } else {
      surface(g2, k2, false);
    }
    // Avatars are driven by velocity: friction against the room would only fight the motor.
    if (avatar_involved && static_involved) mu = 0.0;
    for (int i = 0; i < n; ++i) {
      dSurfaceParameters& s = contact[i].surface;
      s.mode = dContactBounce | dContactApprox1;
      s.mu = mu;
      s.bounce = bounce;
      s.bounce_vel = 0.2;
      if (rolling && spec.physics.rolling_friction > 0) {
        s.mode |= dContactRolling;
        s.rho = spec.physics.rolling_friction;
        s.rho2 = 0;
        s.rhoN = 0;
      }
      dJointID j = dJointCreateContact(world, contacts, &contact[i]);
      dJointAttach(j, b1, b2);
    }
    // Touch: an avatar feels what it bumps into, but not the floor it stands on.
    auto touch = [&](dGeomID self, dGeomID other, double sign) {
      if (tagKind(self) != GeomKind::kAvatar || other == statics[0]) return;
      auto& list = avatars[tagIndex(self)].inbox.touch;
      if (list.size() >= kMaxTouchPerPercept) return;
      wire::Touch t;
      t.mutable_position()->set_x(contact[0].geom.pos[0]);
      t.mutable_position()->set_y(contact[0].geom.pos[1]);
      t.mutable_position()->set_z(contact[0].geom.pos[2]);
      t.mutable_normal()->set_x(sign * contact[0].geom.normal[0]);
      t.mutable_normal()->set_y(sign * contact[0].geom.normal[1]);
      t.mutable_normal()->set_z(sign * contact[0].geom.normal[2]);
      list.push_back(std::move(t));
    };
    touch(g1, g2, 1.0);
    touch(g2, g1, -1.0);
  }

  // Sets each avatar's velocity from its current action.
  void driveAvatars() {
    for (std::size_t i = 0; i < avatars.size(); ++i) driveAvatar(static_cast<int>(i));
  }

  void driveAvatar(int a) {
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
        if (time >= act.deadline) finish(a, wire::ACTION_DONE);
        break;
      case ActionKind::kTurn: {
        const double turn = std::clamp(act.remaining, -max_turn, max_turn);
        b.yaw = wrapAngle(b.yaw + turn);
        act.remaining -= turn;
        if (std::abs(act.remaining) < 1e-9) finish(a, wire::ACTION_DONE);
        break;
      }
      case ActionKind::kGoto: {
        if (act.object >= 0) {
          const int holder = objects[act.object].holder;
          if (holder >= 0 && holder != a) {
            finish(a, wire::ACTION_FAILED, wire::FAIL_TARGET_LOST);
            break;
          }
          act.target = objectPosition(act.object);
        }
        const Eigen::Vector2d to = (act.target - pos).head<2>();
        const double dist = to.norm();
        const double arrive = s.reach * kArriveFraction;
        if (dist <= arrive) {
          finish(a, wire::ACTION_DONE);
          break;
        }
        const double err = wrapAngle(std::atan2(to.y(), to.x()) - b.yaw);
        b.yaw = wrapAngle(b.yaw + std::clamp(err, -max_turn, max_turn));
        if (std::abs(err) < kPi / 3) {
          speed = s.speed * std::cos(err);
          // Slow down near the goal so that the last step does not overshoot.
          speed = std::min(speed, (dist - arrive) / dt() * 0.5 + 0.05);
        }
        if (dist < act.best_distance - kProgressEpsilon) {
          act.best_distance = dist;
          act.best_time = time;
        } else if (time - act.best_time > spec.actions.blocked_after) {
          finish(a, wire::ACTION_FAILED, wire::FAIL_BLOCKED);
          speed = 0;
          break;
        }
        if (time - act.started > act.deadline) {
          finish(a, wire::ACTION_FAILED, wire::FAIL_TIMEOUT);
          speed = 0;
        }
        break;
      }
      case ActionKind::kStep: {
        const double travelled = (pos - b.last_position).dot(forward(a));
        act.remaining -= travelled;
        const double left = act.remaining;
        if (std::abs(left) < 0.01) {
          finish(a, wire::ACTION_DONE);
          break;
        }
        speed = std::clamp(left / dt() * 0.5, -s.speed, s.speed);
        const double dist = std::abs(left);
        if (dist < act.best_distance - kProgressEpsilon) {
          act.best_distance = dist;
          act.best_time = time;
        } else if (time - act.best_time > spec.actions.blocked_after) {
          finish(a, wire::ACTION_FAILED, wire::FAIL_BLOCKED);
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

  void afterStep() {
    for (std::size_t i = 0; i < avatars.size(); ++i) {
      AvatarBody& b = avatars[i];
      const Eigen::Vector3d pos = avatarPosition(static_cast<int>(i));
      const double moved = (pos - b.last_position).head<2>().norm();
      b.energy -= moved * kEnergyPerMetre;
      if (b.action.kind == ActionKind::kNone) b.energy += kEnergyRecoveryPerSecond * dt();
      b.energy = std::clamp(b.energy, 0.0, 1.0);
      carry(static_cast<int>(i));
    }
    // A body that blew up numerically goes back to its start pose; the world goes on.
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const dReal* p = dBodyGetPosition(objects[i].body);
      const dReal* v = dBodyGetLinearVel(objects[i].body);
      const dReal* q = dBodyGetQuaternion(objects[i].body);
      const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (std::isfinite(speed) && speed > kMaxLinearSpeed) {
        const double f = kMaxLinearSpeed / speed;
        dBodySetLinearVel(objects[i].body, v[0] * f, v[1] * f, v[2] * f);
      }
      const double qn = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
      if (!std::isfinite(p[0] + p[1] + p[2] + v[0] + v[1] + v[2] + qn) || qn < 1e-6) {
        ++counters.nonfinite_resets;
        FW_LOG(kWarn, "world") << "object '" << objects[i].spec->name
                               << "' became non-finite; reset to its start pose";
        resetObjectPose(static_cast<int>(i));
      }
    }
    for (std::size_t i = 0; i < avatars.size(); ++i) {
      const dReal* p = dBodyGetPosition(avatars[i].body);
      if (!std::isfinite(p[0] + p[1] + p[2])) {
        ++counters.nonfinite_resets;
        resetAvatarPose(static_cast<int>(i));
      }
    }
  }

  bool occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to, dGeomID target,
                dGeomID viewer) const {
    const Eigen::Vector3d d = to - from;
    const double len = d.norm();
    if (len < 1e-6) return false;
    dGeomRaySetLength(ray, len);
    dGeomRaySet(ray, from.x(), from.y(), from.z(), d.x() / len, d.y() / len, d.z() / len);
    struct Probe {
      dGeomID ray, target, viewer;
      bool hit = false;
    } probe{ray, target, viewer};
    auto test = [](void* data, dGeomID a, dGeomID b) {
      auto* pr = static_cast<Probe*>(data);
      if (pr->hit) return;
      dGeomID other = a == pr->ray ? b : a;
      if (other == pr->target || other == pr->viewer) return;
      dContactGeom c[1];
      if (dCollide(pr->ray, other, 1, c, sizeof(dContactGeom)) > 0) pr->hit = true;
    };
    dSpaceCollide2(ray, reinterpret_cast<dGeomID>(space), &probe, test);
    if (!probe.hit) dSpaceCollide2(ray, reinterpret_cast<dGeomID>(static_space), &probe, test);
    return probe.hit;
  }
};

World::World(const WorldSpec& spec, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(spec, seed)) {
  initOdeOnce();
  dAllocateODEDataForThread(dAllocateMaskAll);
  impl_->build();
}

World::~World() = default;

const WorldSpec& World::spec() const {
  return impl_->spec;
}
std::uint64_t World::seed() const {
  return impl_->seed;
}
double World::time() const {
  return impl_->time;
}
std::uint64_t World::stepCount() const {
  return impl_->steps;
}
const WorldCounters& World::counters() const {
  return impl_->counters;
}
std::size_t World::objectCount() const {
  return impl_->objects.size();
}
std::size_t World::avatarCount() const {
  return impl_->avatars.size();
}

void World::step() {
  Impl& m = *impl_;
  m.driveAvatars();
  dSpaceCollide(m.space, &m, &Impl::nearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(m.space), reinterpret_cast<dGeomID>(m.static_space), &m,
                 &Impl::nearCallback);
  try {
    if (!dWorldQuickStep(m.world, m.dt())) ++m.counters.step_failures;
  } catch (const std::runtime_error& e) {
    // ODE reports a numerical blow-up through its debug handler; the bodies
    // that went bad are put back below and the world goes on.
    ++m.counters.step_failures;
    FW_LOG(kWarn, "world") << "physics step " << m.steps << " failed: " << e.what();
  }
  dJointGroupEmpty(m.contacts);
  ++m.steps;
  m.time = static_cast<double>(m.steps) * m.dt();
  m.afterStep();
}

void World::advancePercept() {
  for (int i = spec().stepsPerPercept(); i > 0; --i) step();
}

int World::findObject(const std::string& name) const {
  for (std::size_t i = 0; i < impl_->objects.size(); ++i) {
    if (impl_->objects[i].spec->name == name) return static_cast<int>(i);
  }
  return -1;
}

int World::findAvatar(const std::string& name) const {
  for (std::size_t i = 0; i < impl_->avatars.size(); ++i) {
    if (impl_->avatars[i].spec->name == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {
BodyState bodyState(dBodyID b) {
  BodyState s;
  s.position = toEigen(dBodyGetPosition(b));
  const dReal* q = dBodyGetQuaternion(b);
  s.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  s.velocity = toEigen(dBodyGetLinearVel(b));
  s.angular_velocity = toEigen(dBodyGetAngularVel(b));
  return s;
}
}  // namespace

BodyState World::objectState(int object) const {
  return bodyState(impl_->objects.at(object).body);
}
BodyState World::avatarState(int avatar) const {
  return bodyState(impl_->avatars.at(avatar).body);
}
double World::avatarYaw(int avatar) const {
  return impl_->avatars.at(avatar).yaw;
}
Eigen::Vector3d World::avatarForward(int avatar) const {
  return impl_->forward(avatar);
}
Eigen::Vector3d World::handPosition(int avatar) const {
  return impl_->hand(avatar);
}
int World::holder(int object) const {
  return impl_->objects.at(object).holder;
}
int World::holding(int avatar) const {
  return impl_->avatars.at(avatar).holding;
}
double World::energy(int avatar) const {
  return impl_->avatars.at(avatar).energy;
}
bool World::sitting(int avatar) const {
  return impl_->avatars.at(avatar).action.kind == ActionKind::kSit;
}
bool World::busy(int avatar) const {
  return impl_->avatars.at(avatar).action.kind != ActionKind::kNone;
}

Eigen::Vector3d World::eyePosition(int avatar) const {
  const AvatarSpec& s = *impl_->avatars.at(avatar).spec;
  return impl_->avatarPosition(avatar) + impl_->forward(avatar) * (s.size.x() / 2) +
         Eigen::Vector3d(0, 0, s.size.z() / 2);
}

namespace {
bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}
}  // namespace

CommandResult World::goTo(int avatar, const Eigen::Vector3d& target, double timeout,
                          std::uint64_t request_id) {
  Impl& m = *impl_;
  if (!finite(target))
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT, "target is not finite");
  if (!std::isfinite(timeout) || timeout < 0) {
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT,
                                 "timeout must be a non-negative number");
  }
  Action act(ActionKind::kGoto, "goto", request_id);
  act.target = target;
  act.deadline = timeout > 0 ? timeout : m.spec.actions.goto_timeout;
  act.best_distance = (target - m.avatarPosition(avatar)).head<2>().norm();
  act.best_time = m.time;
  m.begin(avatar, act);
  return CommandResult::ok();
}

CommandResult World::goToObject(int avatar, int object, double timeout, std::uint64_t request_id) {
  Impl& m = *impl_;
  if (object < 0 || object >= static_cast<int>(m.objects.size())) {
    return CommandResult::reject(wire::REJECT_UNKNOWN_TARGET, "no such object");
  }
  const CommandResult r = goTo(avatar, m.objectPosition(object), timeout, request_id);
  if (r.accepted()) m.avatars[avatar].action.object = object;
  return r;
}

CommandResult World::turn(int avatar, double angle, std::uint64_t request_id) {
  if (!std::isfinite(angle) || std::abs(angle) > 4 * kPi) {
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT,
                                 "angle must be finite and within +-4 pi");
  }
  Action act(ActionKind::kTurn, "turn", request_id);
  act.remaining = angle;
  impl_->begin(avatar, act);
  if (angle == 0) impl_->finish(avatar, wire::ACTION_DONE);
  return CommandResult::ok();
}

CommandResult World::stepBy(int avatar, double distance, std::uint64_t request_id) {
  if (!std::isfinite(distance) || std::abs(distance) > 10) {
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT,
                                 "distance must be finite and within +-10 m");
  }
  Action act(ActionKind::kStep, "step", request_id);
  act.remaining = distance;
  act.best_distance = std::abs(distance);
  act.best_time = impl_->time;
  impl_->begin(avatar, act);
  return CommandResult::ok();
}

CommandResult World::stop(int avatar, std::uint64_t request_id) {
  impl_->finish(avatar, wire::ACTION_FAILED, wire::FAIL_CANCELLED);
  impl_->emitInstant(avatar, "stop", request_id);
  return CommandResult::ok();
}

CommandResult World::lift(int avatar, const Eigen::Vector3d& point, std::uint64_t request_id) {
  Impl& m = *impl_;
  if (!finite(point))
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT, "point is not finite");
  if (m.avatars[avatar].holding >= 0) {
    return CommandResult::reject(wire::REJECT_HANDS_FULL,
                                 "already holding an object; drop it first");
  }
  const Eigen::Vector3d me = m.avatarPosition(avatar);
  const double reach = m.avatars[avatar].spec->reach;
  int best = -1;
  double best_distance = m.spec.actions.lift_tolerance;
  bool any_near_point = false;
  for (std::size_t i = 0; i < m.objects.size(); ++i) {
    const ObjectBody& o = m.objects[i];
    if (!o.spec->liftable || o.holder >= 0) continue;
    const Eigen::Vector3d p = m.objectPosition(static_cast<int>(i));
    const double from_point = (p - point).norm();
    if (from_point > m.spec.actions.lift_tolerance) continue;
    any_near_point = true;
    if ((p - me).head<2>().norm() > reach) continue;
    if (from_point <= best_distance) {
      best_distance = from_point;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) {
    return CommandResult::reject(
        wire::REJECT_OUT_OF_REACH,
        any_near_point
            ? "the liftable object at that point is beyond reach (" + std::to_string(reach) + " m)"
            : "no liftable object within " + std::to_string(m.spec.actions.lift_tolerance) +
                  " m of that point");
  }
  m.grab(avatar, best);
  m.emitInstant(avatar, "lift", request_id);
  m.event(wire::WorldEvent::LIFTED, avatar, best, m.objectPosition(best));
  return CommandResult::ok();
}

CommandResult World::drop(int avatar, std::uint64_t request_id) {
  Impl& m = *impl_;
  const int o = m.avatars[avatar].holding;
  if (o < 0) return CommandResult::reject(wire::REJECT_NOT_HOLDING, "not holding anything");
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
    return CommandResult::reject(wire::REJECT_BUSY,
                                 "no free floor in front of the avatar to drop on");
  }
  dBodySetPosition(ob.body, chosen.x(), chosen.y(), chosen.z());
  dBodySetLinearVel(ob.body, 0, 0, 0);
  dBodySetAngularVel(ob.body, 0, 0, 0);
  dBodyEnable(ob.body);
  m.emitInstant(avatar, "drop", request_id);
  m.event(wire::WorldEvent::DROPPED, avatar, o, chosen);
  return CommandResult::ok();
}

CommandResult World::say(int avatar, const std::string& text, std::uint64_t request_id) {
  Impl& m = *impl_;
  if (text.empty()) return CommandResult::reject(wire::REJECT_BAD_ARGUMENT, "nothing to say");
  if (text.size() > m.spec.actions.max_say_length) {
    return CommandResult::reject(
        wire::REJECT_BAD_ARGUMENT,
        "text longer than " + std::to_string(m.spec.actions.max_say_length) + " bytes");
  }
  const Eigen::Vector3d from = m.avatarPosition(avatar);
  for (std::size_t i = 0; i < m.avatars.size(); ++i) {
    if (static_cast<int>(i) == avatar) continue;
    if ((m.avatarPosition(static_cast<int>(i)) - from).norm() > m.spec.perception.hearing_range) {
      continue;
    }
    wire::Utterance u;
    u.mutable_speaker_position()->set_x(from.x());
    u.mutable_speaker_position()->set_y(from.y());
    u.mutable_speaker_position()->set_z(from.z());
    u.set_text(text);
    u.set_time(m.time);
    m.avatars[i].inbox.heard.push_back(std::move(u));
  }
  m.emitInstant(avatar, "say", request_id);
  m.event(wire::WorldEvent::SAID, avatar, -1, from, text);
  return CommandResult::ok();
}

CommandResult World::jump(int avatar, std::uint64_t request_id) {
  Impl& m = *impl_;
  const double ground = m.avatars[avatar].spec->size.z() / 2;
  if (m.avatarPosition(avatar).z() > ground + 0.05) {
    return CommandResult::reject(wire::REJECT_BUSY, "already in the air");
  }
  const dReal* v = dBodyGetLinearVel(m.avatars[avatar].body);
  dBodySetLinearVel(m.avatars[avatar].body, v[0], v[1], m.spec.actions.jump_speed);
  m.emitInstant(avatar, "jump", request_id);
  return CommandResult::ok();
}

CommandResult World::sit(int avatar, std::uint64_t request_id) {
  Action act(ActionKind::kSit, "sit", request_id);
  act.deadline = impl_->time + impl_->spec.actions.sit_duration;
  impl_->begin(avatar, act);
  return CommandResult::ok();
}

CommandResult World::bark(int avatar, std::uint64_t request_id) {
  const CommandResult r = say(avatar, "woof", 0);
  // say() reported itself under request 0; rename it to the bark that caused it.
  auto& statuses = impl_->avatars[avatar].inbox.statuses;
  statuses.resize(statuses.size() - 2);
  impl_->emitInstant(avatar, "bark", request_id);
  return r;
}

CommandResult World::throwObject(int avatar, const std::string& object,
                                 const Eigen::Vector3d& direction, double speed,
                                 std::uint64_t request_id) {
  Impl& m = *impl_;
  if (!finite(direction) || direction.norm() < 1e-6) {
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT, "direction must be a non-zero vector");
  }
  if (!std::isfinite(speed) || speed <= 0 || speed > 30) {
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT, "speed must be in (0, 30] m/s");
  }
  int o = m.avatars[avatar].holding;
  if (!object.empty()) {
    const int named = findObject(object);
    if (named < 0)
      return CommandResult::reject(wire::REJECT_UNKNOWN_TARGET, "no object '" + object + "'");
    if (!m.objects[named].spec->liftable) {
      return CommandResult::reject(wire::REJECT_BAD_ARGUMENT, "'" + object + "' is not liftable");
    }
    const int holder = m.objects[named].holder;
    if (holder >= 0 && holder != avatar) {
      return CommandResult::reject(wire::REJECT_BUSY,
                                   "'" + object + "' is held by " + m.avatars[holder].spec->name);
    }
    if (o >= 0 && o != named) {
      return CommandResult::reject(wire::REJECT_HANDS_FULL, "holding another object");
    }
    if (o < 0) m.grab(avatar, named);
    o = named;
  }
  if (o < 0) return CommandResult::reject(wire::REJECT_NOT_HOLDING, "nothing to throw");
  const Eigen::Vector3d dir = direction.normalized();
  const Eigen::Vector3d start = m.hand(avatar) + Eigen::Vector3d(0, 0, 0.2);
  m.release(avatar);
  ObjectBody& ob = m.objects[o];
  dBodySetPosition(ob.body, start.x(), start.y(), start.z());
  dBodySetLinearVel(ob.body, dir.x() * speed, dir.y() * speed, dir.z() * speed);
  dBodySetAngularVel(ob.body, 0, 0, 0);
  dBodyEnable(ob.body);
  m.emitInstant(avatar, "throw", request_id);
  m.event(wire::WorldEvent::THROWN, avatar, o, start, "", speed);
  return CommandResult::ok();
}

CommandResult World::reward(int from_avatar, const std::string& agent, double value) {
  Impl& m = *impl_;
  const int a = findAvatar(agent);
  if (a < 0 || m.avatars[a].spec->role != AvatarRole::kAgent) {
    return CommandResult::reject(wire::REJECT_UNKNOWN_TARGET, "no agent avatar '" + agent + "'");
  }
  if (!std::isfinite(value))
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT, "value is not finite");
  wire::RewardNotice r;
  r.set_value(value);
  r.set_time(m.time);
  m.avatars[a].inbox.rewards.push_back(r);
  m.event(wire::WorldEvent::REWARDED, from_avatar, -1, m.avatarPosition(a), agent, value);
  return CommandResult::ok();
}

CommandResult World::place(int by_avatar, const std::string& object,
                           const Eigen::Vector3d& position) {
  Impl& m = *impl_;
  const int o = findObject(object);
  if (o < 0)
    return CommandResult::reject(wire::REJECT_UNKNOWN_TARGET, "no object '" + object + "'");
  if (!finite(position) || std::abs(position.x()) > m.spec.room.size.x() / 2 ||
      std::abs(position.y()) > m.spec.room.size.y() / 2 || position.z() < 0 || position.z() > 10) {
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT, "position lies outside the room");
  }
  ObjectBody& ob = m.objects[o];
  if (ob.holder >= 0) m.release(ob.holder);
  if (m.overlapsAt(ob.geom, position)) {
    return CommandResult::reject(wire::REJECT_BAD_ARGUMENT, "that position is occupied");
  }
  dBodySetPosition(ob.body, position.x(), position.y(), position.z());
  dBodySetLinearVel(ob.body, 0, 0, 0);
  dBodySetAngularVel(ob.body, 0, 0, 0);
  dBodyEnable(ob.body);
  m.event(wire::WorldEvent::PLACED, by_avatar, o, position);
  return CommandResult::ok();
}

CommandResult World::resetObject(int by_avatar, const std::string& object) {
  const int o = findObject(object);
  if (o < 0)
    return CommandResult::reject(wire::REJECT_UNKNOWN_TARGET, "no object '" + object + "'");
  impl_->resetObjectPose(o);
  impl_->event(wire::WorldEvent::PLACED, by_avatar, o, impl_->objectPosition(o));
  return CommandResult::ok();
}

void World::resetEpisode(int by_avatar) {
  Impl& m = *impl_;
  for (std::size_t i = 0; i < m.avatars.size(); ++i) {
    m.finish(static_cast<int>(i), wire::ACTION_FAILED, wire::FAIL_CANCELLED);
    m.release(static_cast<int>(i));
    m.resetAvatarPose(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < m.objects.size(); ++i) m.resetObjectPose(static_cast<int>(i));
  dRandSetSeed(static_cast<unsigned long>(m.seed));
  m.event(wire::WorldEvent::EPISODE_RESET, by_avatar, -1, Eigen::Vector3d::Zero());
}

void World::setObjectMotion(int object, const Eigen::Vector3d& position,
                            const Eigen::Vector3d& velocity, const Eigen::Vector3d& angular) {
  ObjectBody& ob = impl_->objects.at(object);
  if (ob.holder >= 0) impl_->release(ob.holder);
  dBodySetPosition(ob.body, position.x(), position.y(), position.z());
  dBodySetLinearVel(ob.body, velocity.x(), velocity.y(), velocity.z());
  dBodySetAngularVel(ob.body, angular.x(), angular.y(), angular.z());
  dBodyEnable(ob.body);
}

void World::noteAction(int avatar, const std::string& action) {
  impl_->event(wire::WorldEvent::ACTED, avatar, -1, impl_->avatarPosition(avatar), action);
}

AvatarInbox World::takeInbox(int avatar) {
  return std::exchange(impl_->avatars.at(avatar).inbox, {});
}
std::vector<wire::WorldEvent> World::takeEvents() {
  return std::exchange(impl_->events, {});
}

bool World::occludedObject(const Eigen::Vector3d& from, int object, int viewer_avatar) const {
  const Impl& m = *impl_;
  return m.occluded(from, m.objectPosition(object), m.objects.at(object).geom,
                    viewer_avatar >= 0 ? m.avatars.at(viewer_avatar).geom : nullptr);
}

bool World::occludedAvatar(const Eigen::Vector3d& from, int avatar, int viewer_avatar) const {
  const Impl& m = *impl_;
  return m.occluded(from, m.avatarPosition(avatar), m.avatars.at(avatar).geom,
                    viewer_avatar >= 0 ? m.avatars.at(viewer_avatar).geom : nullptr);
}

std::uint64_t World::stateHash() const {
  // FNV-1a over the raw bytes of every pose and velocity.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const dReal* v, int n) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(v);
    for (std::size_t i = 0; i < n * sizeof(dReal); ++i) {
      h ^= bytes[i];
      h *= 1099511628211ull;
    }
  };
  auto body = [&](dBodyID b) {
    mix(dBodyGetPosition(b), 3);
    mix(dBodyGetQuaternion(b), 4);
    mix(dBodyGetLinearVel(b), 3);
    mix(dBodyGetAngularVel(b), 3);
  };
  for (const auto& o : impl_->objects) body(o.body);
  for (const auto& a : impl_->avatars) body(a.body);
  return h;
}

}  // namespace fetchworld::sim
