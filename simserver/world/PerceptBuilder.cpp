#include "simserver/world/PerceptBuilder.h"

#include <cmath>
#include <cstdio>

#include "common/WireGeometry.h"

namespace fetchworld::sim {
namespace {
constexpr double kPi = 3.14159265358979323846;

void set(wire::Colour* out, const Eigen::Vector3f& c) {
  out->set_r(c.x());
  out->set_g(c.y());
  out->set_b(c.z());
}

// The corners, rotated by `r` (if any) and moved by `offset`, packed (protocol 1.4).
void addCorners(wire::Polygon& poly, const std::vector<Eigen::Vector3d>& corners,
                const Eigen::Matrix3d* r, const Eigen::Vector3d& offset) {
  auto* xyz = poly.mutable_corner_xyz();
  xyz->Reserve(static_cast<int>(corners.size() * 3));
  for (const auto& c : corners) {
    const Eigen::Vector3d w = (r ? *r * c : c) + offset;
    xyz->Add(static_cast<float>(w.x()));
    xyz->Add(static_cast<float>(w.y()));
    xyz->Add(static_cast<float>(w.z()));
  }
}

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}
}  // namespace

PerceptBuilder::PerceptBuilder(const World& world) : world_(world) {
  const WorldSpec& spec = world.spec();
  for (const auto& o : spec.objects) {
    object_meshes_.push_back(meshFor(o, spec.perception.sphere_segments));
    object_radii_.push_back(o.extents().norm() / 2);
  }
  for (const auto& a : spec.avatars) {
    avatar_meshes_.push_back(boxMesh(a.size));
    avatar_radii_.push_back(a.size.norm() / 2);
  }
  const double hx = spec.room.size.x() / 2, hy = spec.room.size.y() / 2;
  const double h = spec.room.wall_height;
  using V = Eigen::Vector3d;
  room_.push_back({{V(-hx, -hy, 0), V(hx, -hy, 0), V(hx, hy, 0), V(-hx, hy, 0)}, V(0, 0, 1)});
  room_.push_back({{V(hx, -hy, 0), V(hx, -hy, h), V(hx, hy, h), V(hx, hy, 0)}, V(-1, 0, 0)});
  room_.push_back({{V(-hx, hy, 0), V(-hx, hy, h), V(-hx, -hy, h), V(-hx, -hy, 0)}, V(1, 0, 0)});
  room_.push_back({{V(hx, hy, 0), V(hx, hy, h), V(-hx, hy, h), V(-hx, hy, 0)}, V(0, -1, 0)});
  room_.push_back({{V(-hx, -hy, 0), V(-hx, -hy, h), V(hx, -hy, h), V(hx, -hy, 0)}, V(0, 1, 0)});
  cos_half_fov_ = std::cos(spec.perception.field_of_view / 2 * kPi / 180);
}

bool PerceptBuilder::inView(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward,
                            const Eigen::Vector3d& point, double radius) const {
  const Eigen::Vector3d d = point - eye;
  const double dist = d.norm();
  if (dist - radius > world_.spec().perception.range) return false;
  if (dist <= radius) return true;
  // Widen the cone by the body's angular radius, so a body half in view is seen.
  const double angle = std::acos(std::clamp(d.dot(forward) / dist, -1.0, 1.0));
  const double half_fov = std::acos(cos_half_fov_);
  return angle <= half_fov + std::asin(std::min(1.0, radius / dist));
}

void PerceptBuilder::addBody(const Mesh& mesh, const BodyState& state,
                             const Eigen::Vector3f& colour, const Eigen::Vector3d& eye,
                             wire::Percept& out) const {
  const Eigen::Matrix3d r = state.orientation.toRotationMatrix();
  for (const MeshPolygon& p : mesh) {
    const Eigen::Vector3d normal = r * p.normal;
    const Eigen::Vector3d first = r * p.corners[0] + state.position;
    if (normal.dot(first - eye) >= 0) continue;  // faces away
    wire::Polygon* poly = out.add_polygons();
    set(poly->mutable_colour(), colour);
    addCorners(*poly, p.corners, &r, state.position);
  }
}

void PerceptBuilder::addPolygonVision(int viewer, wire::Percept& out) const {
  const Eigen::Vector3d eye = world_.eyePosition(viewer);
  const Eigen::Vector3d forward = world_.avatarForward(viewer);
  const bool occlusion = world_.spec().perception.occlusion;
  const WorldSpec& spec = world_.spec();
  for (const MeshPolygon& p : room_) {
    if (p.normal.dot(p.corners[0] - eye) >= 0) continue;
    bool visible = false;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& c : p.corners) centre += c / static_cast<double>(p.corners.size());
    const double radius = (p.corners[0] - centre).norm();
    visible = inView(eye, forward, centre, radius);
    if (!visible) continue;
    wire::Polygon* poly = out.add_polygons();
    set(poly->mutable_colour(),
        p.normal.z() > 0.5 ? spec.room.floor_colour : spec.room.wall_colour);
    addCorners(*poly, p.corners, nullptr, Eigen::Vector3d::Zero());
  }
  for (std::size_t i = 0; i < object_meshes_.size(); ++i) {
    const int o = static_cast<int>(i);
    const BodyState s = world_.objectState(o);
    if (!inView(eye, forward, s.position, object_radii_[i])) continue;
    if (occlusion && world_.holder(o) != viewer && world_.occludedObject(eye, o, viewer)) continue;
    addBody(object_meshes_[i], s, spec.objects[i].colour, eye, out);
  }
  for (std::size_t i = 0; i < avatar_meshes_.size(); ++i) {
    const int a = static_cast<int>(i);
    if (a == viewer) continue;
    const BodyState s = world_.avatarState(a);
    if (!inView(eye, forward, s.position, avatar_radii_[i])) continue;
    if (occlusion && world_.occludedAvatar(eye, a, viewer)) continue;
    addBody(avatar_meshes_[i], s, spec.avatars[i].colour, eye, out);
  }
}

namespace {
// splitmix64: ids look random and differ between sessions, but stay stable within one.
std::string mixedId(char prefix, std::uint64_t salt, std::uint64_t index) {
  std::uint64_t z = salt + 0x9e3779b97f4a7c15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  char text[20];
  std::snprintf(text, sizeof text, "%c%012llx", prefix,
                static_cast<unsigned long long>(z & 0xffffffffffffull));
  return text;
}
}  // namespace

std::string PerceptBuilder::opaqueId(std::uint64_t salt, int object) {
  return mixedId('o', salt, static_cast<std::uint64_t>(object));
}

std::string PerceptBuilder::opaqueAvatarId(std::uint64_t salt, int avatar) {
  // Another stream of the same mix than objects': an avatar's id is no object's.
  return mixedId('a', salt ^ 0x5bd1e9955bd1e995ull, static_cast<std::uint64_t>(avatar));
}

void PerceptBuilder::addObjectVision(int viewer, bool names, std::uint64_t id_salt,
                                     wire::Percept& out) const {
  const WorldSpec& spec = world_.spec();
  Eigen::Vector3d eye = Eigen::Vector3d::Zero(), forward = Eigen::Vector3d::UnitX();
  if (viewer >= 0) {
    eye = world_.eyePosition(viewer);
    forward = world_.avatarForward(viewer);
  }
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const int o = static_cast<int>(i);
    const BodyState s = world_.objectState(o);
    if (viewer >= 0) {
      if (!inView(eye, forward, s.position, object_radii_[i])) continue;
      if (spec.perception.occlusion && world_.holder(o) != viewer &&
          world_.occludedObject(eye, o, viewer)) {
        continue;
      }
    }
    const ObjectSpec& os = spec.objects[i];
    wire::SeenObject* seen = out.add_objects();
    seen->set_id(names ? os.name : opaqueId(id_salt, o));
    seen->set_shape(shapeName(os.shape));
    setVec3(seen->mutable_size(), os.extents());
    set(seen->mutable_colour(), os.colour);
    setVec3(seen->mutable_position(), s.position);
    seen->set_yaw(yawOf(s.orientation));
    setVec3(seen->mutable_velocity(), s.velocity);
    const int holder = world_.holder(o);
    seen->set_held(holder >= 0);
    if (holder >= 0) {
      seen->set_held_by(names ? spec.avatars[holder].name : opaqueAvatarId(id_salt, holder));
    }
  }
}

void PerceptBuilder::addAvatars(int viewer, bool names, std::uint64_t id_salt,
                                wire::Percept& out) const {
  const WorldSpec& spec = world_.spec();
  Eigen::Vector3d eye = Eigen::Vector3d::Zero(), forward = Eigen::Vector3d::UnitX();
  if (viewer >= 0) {
    eye = world_.eyePosition(viewer);
    forward = world_.avatarForward(viewer);
  }
  for (std::size_t i = 0; i < spec.avatars.size(); ++i) {
    const int a = static_cast<int>(i);
    const BodyState s = world_.avatarState(a);
    if (viewer >= 0) {
      if (a == viewer || !inView(eye, forward, s.position, avatar_radii_[i])) continue;
      if (spec.perception.occlusion && world_.occludedAvatar(eye, a, viewer)) continue;
    }
    wire::SeenAvatar* seen = out.add_avatars();
    if (names) seen->set_name(spec.avatars[i].name);
    seen->set_id(names ? spec.avatars[i].name : opaqueAvatarId(id_salt, a));
    seen->set_role(spec.avatars[i].role == AvatarRole::kAgent ? wire::ROLE_AGENT
                                                              : wire::ROLE_TEACHER);
    setVec3(seen->mutable_position(), s.position);
    seen->set_yaw(world_.avatarYaw(a));
    setVec3(seen->mutable_size(), spec.avatars[i].size);
    const int held = world_.holding(a);
    if (held >= 0) seen->set_holding(names ? spec.objects[held].name : opaqueId(id_salt, held));
  }
}

void PerceptBuilder::addProprioception(int avatar, wire::Percept& out, bool ids, bool names,
                                       std::uint64_t id_salt) const {
  const BodyState s = world_.avatarState(avatar);
  wire::Proprioception* self = out.mutable_self();
  setVec3(self->mutable_position(), s.position);
  self->set_yaw(world_.avatarYaw(avatar));
  setVec3(self->mutable_velocity(), s.velocity);
  const int held = world_.holding(avatar);
  self->set_holding(held >= 0);
  if (ids && held >= 0) {
    self->set_holding_id(names ? world_.spec().objects[held].name : opaqueId(id_salt, held));
  }
  setVec3(self->mutable_hand(), world_.handPosition(avatar));
  self->set_energy(world_.energy(avatar));
  self->set_sitting(world_.sitting(avatar));
}

}  // namespace fetchworld::sim
