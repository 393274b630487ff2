#include "simserver/world/World.h"

#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include "common/Log.h"
#include "simserver/world/WorldImpl.h"

namespace fetchworld::sim {
namespace {

constexpr double kMaxAngularSpeed = 200.0;  // rad/s
constexpr double kMaxLinearSpeed = 60.0;    // m/s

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

World::Impl::~Impl() {
  if (ray) dGeomDestroy(ray);
  if (contacts) dJointGroupDestroy(contacts);
  if (space) dSpaceDestroy(space);  // destroys the geoms it holds
  if (static_space) dSpaceDestroy(static_space);
  if (world) dWorldDestroy(world);
}

void World::Impl::build() {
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
  dWorldSetERP(world, spec.physics.erp);
  dWorldSetCFM(world, spec.physics.cfm);
  dWorldSetContactSurfaceLayer(world, spec.physics.contact_surface_layer);
  dWorldSetContactMaxCorrectingVel(world, spec.physics.contact_max_correcting_velocity);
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
        b.geom = dCreateSphere(nullptr, o.radius);
        dMassSetSphereTotal(&m, o.mass, o.radius);
        break;
      case Shape::kCylinder:
        b.geom = dCreateCylinder(nullptr, o.radius, o.length);
        dMassSetCylinderTotal(&m, o.mass, 3, o.radius, o.length);
        break;
      case Shape::kBox:
        b.geom = dCreateBox(nullptr, o.box_size.x(), o.box_size.y(), o.box_size.z());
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
    // Into the quadtree where it stands: a geom added at the origin and moved
    // later is found and removed by a linear search in the root block at the
    // first collision pass, which made start-up quadratic in the object count.
    dReal aabb[6];
    dGeomGetAABB(b.geom, aabb);
    dSpaceAdd(space, b.geom);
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

void World::Impl::resetObjectPose(int i) {
  ObjectBody& b = objects[i];
  if (b.holder >= 0) release(b.holder);
  const ObjectSpec& o = *b.spec;
  dBodySetPosition(b.body, o.position.x(), o.position.y(), o.position.z());
  setYaw(b.body, o.yaw);
  dBodySetLinearVel(b.body, 0, 0, 0);
  dBodySetAngularVel(b.body, 0, 0, 0);
  dBodyEnable(b.body);
}

void World::Impl::resetAvatarPose(int i) {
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

void World::Impl::setYaw(dBodyID body, double yaw) {
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 0, 1, yaw);
  dBodySetRotation(body, r);
}

Eigen::Vector3d World::Impl::forward(int a) const {
  return {std::cos(avatars[a].yaw), std::sin(avatars[a].yaw), 0};
}

void World::Impl::event(WorldEvent::Kind kind, int actor, int object, const Eigen::Vector3d& where,
                        const std::string& text, double value) {
  WorldEvent e;
  e.kind = kind;
  if (actor >= 0) e.actor = avatars[actor].spec->name;
  if (object >= 0) e.object = objects[object].spec->name;
  e.position = where;
  e.text = text;
  e.value = value;
  e.time = time;
  events.push_back(std::move(e));
}

void World::Impl::keepInWorld() {
  // Beyond the walls' outer faces (with a margin), or below the floor.
  const double bx = spec.room.size.x() / 2 + spec.room.wall_thickness + 0.5;
  const double by = spec.room.size.y() / 2 + spec.room.wall_thickness + 0.5;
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
    } else if (std::abs(p[0]) > bx || std::abs(p[1]) > by || p[2] < -1.0) {
      // A throw cleared the wall: the object comes back, as a person would bring it.
      ++counters.strays_returned;
      FW_LOG(kInfo, "world") << "object '" << objects[i].spec->name
                             << "' left the room; put back at its start pose";
      resetObjectPose(static_cast<int>(i));
      event(WorldEvent::Kind::kPlaced, -1, static_cast<int>(i),
            objectPosition(static_cast<int>(i)));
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
  m.keepInWorld();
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
  impl_->event(WorldEvent::Kind::kActed, avatar, -1, impl_->avatarPosition(avatar), action);
}

AvatarInbox World::takeInbox(int avatar) {
  return std::exchange(impl_->avatars.at(avatar).inbox, {});
}
std::vector<WorldEvent> World::takeEvents() {
  return std::exchange(impl_->events, {});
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
