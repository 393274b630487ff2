#include "simserver/world/WorldSpec.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "common/ConfigReader.h"

namespace fetchworld::sim {
namespace {

Eigen::Vector3f colour(const ConfigReader& r, const std::string& key, Eigen::Vector3f fallback) {
  if (!r.has(key)) return fallback;
  const Eigen::Vector3d c = r.vec3(key);
  for (int i = 0; i < 3; ++i) {
    if (c[i] < 0 || c[i] > 1) r.fail(key, "expected colour components in [0, 1]");
  }
  return c.cast<float>();
}

double positive(const ConfigReader& r, const std::string& key, double fallback) {
  const double v = r.number(key, fallback);
  if (!(v > 0)) r.fail(key, "expected a positive number, got " + std::to_string(v));
  return v;
}

// Sizes and masses ODE can integrate (a sphere of 1e-300 m fails ODE's mass
// check); the error messages below spell these out.
constexpr double kMinSize = 0.001, kMaxSize = 1000, kMinMass = 1e-6, kMaxMass = 1e6;

double extent(const ConfigReader& r, const std::string& key) {
  const double v = r.number(key);
  if (!(v >= kMinSize && v <= kMaxSize)) {
    r.fail(key, "expected metres from 0.001 to 1000, got " + std::to_string(v));
  }
  return v;
}

double unit(const ConfigReader& r, const std::string& key, double fallback) {
  const double v = r.number(key, fallback);
  if (v < 0 || v > 1) r.fail(key, "expected a number in [0, 1], got " + std::to_string(v));
  return v;
}

RoomSpec parseRoom(const ConfigReader& r) {
  r.allowOnly({"size", "wall_height", "wall_thickness", "floor_colour", "wall_colour", "friction",
               "restitution"});
  RoomSpec room;
  if (r.has("size")) {
    const auto& size = r.json().at("size");
    if (!size.is_array() || size.size() != 2 || !size[0].is_number() || !size[1].is_number() ||
        !(size[0].get<double>() > 0) || !(size[1].get<double>() > 0)) {
      r.fail("size", "expected two positive numbers [x, y]");
    }
    room.size = {size[0].get<double>(), size[1].get<double>()};
  }
  room.wall_height = positive(r, "wall_height", room.wall_height);
  room.wall_thickness = positive(r, "wall_thickness", room.wall_thickness);
  room.floor_colour = colour(r, "floor_colour", room.floor_colour);
  room.wall_colour = colour(r, "wall_colour", room.wall_colour);
  room.friction = r.number("friction", room.friction);
  room.restitution = unit(r, "restitution", room.restitution);
  return room;
}

PhysicsSpec parsePhysics(const ConfigReader& r) {
  r.allowOnly({"step", "gravity", "iterations", "rolling_friction", "angular_damping", "erp", "cfm",
               "contact_surface_layer", "contact_max_correcting_velocity", "bounce_velocity",
               "max_contacts", "avatar_friction"});
  PhysicsSpec p;
  p.step = positive(r, "step", p.step);
  if (p.step > 0.05) r.fail("step", "expected at most 0.05 s for a stable simulation");
  p.gravity = r.vec3("gravity", p.gravity);
  const double iterations = positive(r, "iterations", p.iterations);
  if (iterations > 1000) r.fail("iterations", "expected at most 1000 solver iterations per step");
  p.iterations = static_cast<int>(iterations);
  p.rolling_friction = r.number("rolling_friction", p.rolling_friction);
  if (p.rolling_friction < 0) r.fail("rolling_friction", "expected a non-negative number");
  p.angular_damping = unit(r, "angular_damping", p.angular_damping);
  p.erp = unit(r, "erp", p.erp);
  p.cfm = unit(r, "cfm", p.cfm);
  p.contact_surface_layer = r.number("contact_surface_layer", p.contact_surface_layer);
  if (!(p.contact_surface_layer >= 0 && p.contact_surface_layer <= 0.1)) {
    r.fail("contact_surface_layer", "expected metres from 0 to 0.1");
  }
  p.contact_max_correcting_velocity =
      positive(r, "contact_max_correcting_velocity", p.contact_max_correcting_velocity);
  p.bounce_velocity = r.number("bounce_velocity", p.bounce_velocity);
  if (!(p.bounce_velocity >= 0)) r.fail("bounce_velocity", "expected a non-negative number");
  const double contacts = positive(r, "max_contacts", p.max_contacts);
  if (contacts > kMaxContactsLimit || contacts != static_cast<int>(contacts)) {
    r.fail("max_contacts",
           "expected a whole number from 1 to " + std::to_string(kMaxContactsLimit));
  }
  p.max_contacts = static_cast<int>(contacts);
  p.avatar_friction = r.number("avatar_friction", p.avatar_friction);
  if (!(p.avatar_friction >= 0)) r.fail("avatar_friction", "expected a non-negative number");
  return p;
}

PerceptionSpec parsePerception(const ConfigReader& r) {
  r.allowOnly({"percept_period", "field_of_view", "range", "hearing_range", "occlusion",
               "sphere_segments"});
  PerceptionSpec p;
  p.percept_period = positive(r, "percept_period", p.percept_period);
  p.field_of_view = positive(r, "field_of_view", p.field_of_view);
  if (p.field_of_view > 360) r.fail("field_of_view", "expected at most 360 degrees");
  p.range = positive(r, "range", p.range);
  p.hearing_range = positive(r, "hearing_range", p.hearing_range);
  p.occlusion = r.boolean("occlusion", p.occlusion);
  p.sphere_segments = static_cast<int>(r.whole("sphere_segments", p.sphere_segments, 4, 64));
  return p;
}

ActionSpec parseActions(const ConfigReader& r) {
  r.allowOnly({"goto_timeout", "blocked_after", "lift_tolerance", "sit_duration", "jump_speed",
               "max_say_length", "max_reward"});
  ActionSpec a;
  a.goto_timeout = positive(r, "goto_timeout", a.goto_timeout);
  a.blocked_after = positive(r, "blocked_after", a.blocked_after);
  a.lift_tolerance = positive(r, "lift_tolerance", a.lift_tolerance);
  a.sit_duration = positive(r, "sit_duration", a.sit_duration);
  a.jump_speed = positive(r, "jump_speed", a.jump_speed);
  a.max_say_length = static_cast<std::size_t>(
      r.whole("max_say_length", static_cast<std::int64_t>(a.max_say_length), 1, 1 << 20));
  a.max_reward = positive(r, "max_reward", a.max_reward);
  return a;
}

ObjectSpec parseObject(const ConfigReader& r) {
  r.allowOnly({"name", "shape", "radius", "length", "size", "mass", "colour", "friction",
               "restitution", "liftable", "position", "yaw"});
  ObjectSpec o;
  o.name = r.string("name");
  if (o.name.empty()) r.fail("name", "expected a non-empty name");
  const std::string shape = r.choice("shape", {"sphere", "box", "cylinder"});
  if (shape == "sphere") {
    o.shape = Shape::kSphere;
    o.radius = extent(r, "radius");
  } else if (shape == "cylinder") {
    o.shape = Shape::kCylinder;
    o.radius = extent(r, "radius");
    o.length = extent(r, "length");
  } else {
    o.shape = Shape::kBox;
    o.box_size = r.vec3("size");
    if (!(o.box_size.minCoeff() >= kMinSize && o.box_size.maxCoeff() <= kMaxSize)) {
      r.fail("size", "expected three extents from 0.001 to 1000 m");
    }
  }
  o.mass = r.number("mass", o.mass);
  if (!(o.mass >= kMinMass && o.mass <= kMaxMass)) {
    r.fail("mass", "expected kilograms from 1e-06 to 1e+06");
  }
  o.colour = colour(r, "colour", o.colour);
  o.friction = r.number("friction", o.friction);
  if (o.friction < 0) r.fail("friction", "expected a non-negative number");
  o.restitution = unit(r, "restitution", o.restitution);
  o.liftable = r.boolean("liftable", o.liftable);
  o.position = r.vec3("position");
  o.yaw = r.number("yaw", 0.0);
  return o;
}

AvatarSpec parseAvatar(const ConfigReader& r) {
  r.allowOnly(
      {"name", "role", "position", "yaw", "size", "mass", "colour", "speed", "turn_rate", "reach"});
  AvatarSpec a;
  a.name = r.string("name");
  if (a.name.empty()) r.fail("name", "expected a non-empty name");
  a.role =
      r.choice("role", {"agent", "teacher"}) == "agent" ? AvatarRole::kAgent : AvatarRole::kTeacher;
  a.position = r.vec3("position");
  a.yaw = r.number("yaw", 0.0);
  a.size = r.vec3("size", a.size);
  if (!(a.size.minCoeff() >= kMinSize && a.size.maxCoeff() <= kMaxSize)) {
    r.fail("size", "expected three extents from 0.001 to 1000 m");
  }
  a.mass = positive(r, "mass", a.mass);
  a.colour = colour(r, "colour", a.colour);
  a.speed = positive(r, "speed", a.speed);
  a.turn_rate = positive(r, "turn_rate", a.turn_rate);
  a.reach = positive(r, "reach", a.reach);
  return a;
}

void checkInside(const ConfigReader& r, const RoomSpec& room, const Eigen::Vector3d& p) {
  if (std::abs(p.x()) > room.size.x() / 2 || std::abs(p.y()) > room.size.y() / 2 || p.z() < 0) {
    r.fail("position", "lies outside the room (interior x in +-" +
                           std::to_string(room.size.x() / 2) + ", y in +-" +
                           std::to_string(room.size.y() / 2) + ", z >= 0)");
  }
}

// Axis-aligned bounds of a body at its start pose, its yaw taken into account.
struct Bounds {
  Eigen::Vector3d low, high;
};
Bounds bounds(const Eigen::Vector3d& position, const Eigen::Vector3d& extents, double yaw) {
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  const Eigen::Vector3d half(0.5 * (c * extents.x() + s * extents.y()),
                             0.5 * (s * extents.x() + c * extents.y()), 0.5 * extents.z());
  return {position - half, position + half};
}

// Bodies that start inside each other make ODE blow up on the first step.
void checkOverlaps(const WorldSpec& w, const ConfigReader& r) {
  constexpr double kSlack = 0.01;  // touching is fine: stacked crates
  std::vector<std::pair<std::string, Bounds>> all;
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    const ObjectSpec& o = w.objects[i];
    all.push_back({"objects[" + std::to_string(i) + "]", bounds(o.position, o.extents(), o.yaw)});
  }
  for (std::size_t i = 0; i < w.avatars.size(); ++i) {
    const AvatarSpec& a = w.avatars[i];
    all.push_back({"avatars[" + std::to_string(i) + "]", bounds(a.position, a.size, a.yaw)});
  }
  if (all.empty()) return;
  // A uniform grid over the floor plan, cells twice the median footprint:
  // only what shares a cell is compared, so that start-up stays linear in
  // the number of things. A thing that spans very many cells is compared
  // with everything instead.
  std::vector<double> footprints;
  for (const auto& [name, b] : all) footprints.push_back((b.high - b.low).head<2>().maxCoeff());
  std::nth_element(footprints.begin(), footprints.begin() + footprints.size() / 2,
                   footprints.end());
  const double cell = std::max(0.05, 2 * footprints[footprints.size() / 2]);
  constexpr std::int64_t kMaxCells = 4096;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  std::vector<std::size_t> large;
  auto overlap = [&](const Bounds& a, const Bounds& b) {
    return (a.low.array() < b.high.array() - kSlack).all() &&
           (b.low.array() < a.high.array() - kSlack).all();
  };
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Bounds& a = all[i].second;
    const auto x0 = static_cast<std::int64_t>(std::floor(a.low.x() / cell));
    const auto x1 = static_cast<std::int64_t>(std::floor(a.high.x() / cell));
    const auto y0 = static_cast<std::int64_t>(std::floor(a.low.y() / cell));
    const auto y1 = static_cast<std::int64_t>(std::floor(a.high.y() / cell));
    const bool is_large = (x1 - x0 + 1) * (y1 - y0 + 1) > kMaxCells;
    candidates = large;
    if (is_large) {
      for (std::size_t j = 0; j < i; ++j) candidates.push_back(j);
    } else {
      for (std::int64_t x = x0; x <= x1; ++x) {
        for (std::int64_t y = y0; y <= y1; ++y) {
          if (auto it = grid.find(x * 4294967311LL + y); it != grid.end()) {
            candidates.insert(candidates.end(), it->second.begin(), it->second.end());
          }
        }
      }
    }
    // The earliest thing it overlaps, as a pairwise scan would report it.
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (std::size_t j : candidates) {
      if (overlap(a, all[j].second)) {
        throw ConfigError(r.file(), all[i].first + ".position",
                          "overlaps " + all[j].first + " at the start");
      }
    }
    if (is_large) {
      large.push_back(i);
      continue;
    }
    for (std::int64_t x = x0; x <= x1; ++x) {
      for (std::int64_t y = y0; y <= y1; ++y) grid[x * 4294967311LL + y].push_back(i);
    }
  }
}

}  // namespace

const char* shapeName(Shape shape) {
  switch (shape) {
    case Shape::kSphere:
      return "sphere";
    case Shape::kBox:
      return "box";
    case Shape::kCylinder:
      return "cylinder";
  }
  return "?";
}

Eigen::Vector3d ObjectSpec::extents() const {
  switch (shape) {
    case Shape::kSphere:
      return Eigen::Vector3d::Constant(2 * radius);
    case Shape::kCylinder:
      return {2 * radius, 2 * radius, length};
    case Shape::kBox:
      return box_size;
  }
  return box_size;
}

int WorldSpec::stepsPerPercept() const {
  return std::max(1, static_cast<int>(std::lround(perception.percept_period / physics.step)));
}

WorldSpec WorldSpec::parse(const std::string& json_text, const std::string& source) {
  const nlohmann::json doc = ConfigReader::parseObject(json_text, source);
  const ConfigReader r(doc, source);
  r.allowOnly({"name", "room", "physics", "perception", "actions", "objects", "avatars"});
  WorldSpec w;
  w.name = r.string("name", w.name);
  if (auto p = r.optionalChild("room")) w.room = parseRoom(*p);
  if (auto p = r.optionalChild("physics")) w.physics = parsePhysics(*p);
  if (auto p = r.optionalChild("perception")) w.perception = parsePerception(*p);
  if (auto p = r.optionalChild("actions")) w.actions = parseActions(*p);
  if (w.perception.percept_period < w.physics.step) {
    r.fail("perception.percept_period", "expected at least one physics step");
  }
  std::set<std::string> names;
  const auto objects = r.optionalArray("objects");
  if (objects.size() > WorldSpec::kMaxObjects) {
    r.fail("objects", "has " + std::to_string(objects.size()) + " objects; a world has at most " +
                          std::to_string(WorldSpec::kMaxObjects));
  }
  for (const auto& o : objects) {
    w.objects.push_back(parseObject(o));
    checkInside(o, w.room, w.objects.back().position);
    if (!names.insert(w.objects.back().name).second) {
      o.fail("name", "duplicates another object or avatar name '" + w.objects.back().name + "'");
    }
  }
  int teachers = 0;
  int agents = 0;
  for (const auto& a : r.array("avatars")) {
    w.avatars.push_back(parseAvatar(a));
    checkInside(a, w.room, w.avatars.back().position);
    if (!names.insert(w.avatars.back().name).second) {
      a.fail("name", "duplicates another object or avatar name '" + w.avatars.back().name + "'");
    }
    (w.avatars.back().role == AvatarRole::kTeacher ? teachers : agents)++;
  }
  if (teachers > 1) r.fail("avatars", "expected at most one teacher avatar");
  checkOverlaps(w, r);
  if (agents == 0) r.fail("avatars", "expected at least one avatar with role 'agent'");
  return w;
}

WorldSpec WorldSpec::load(const std::string& path) {
  return parse(ConfigReader::readFile(path), path);
}

WorldSpec WorldSpec::defaultWorld() {
  return parse(defaultWorldJson(), "<default world>");
}

}  // namespace fetchworld::sim
