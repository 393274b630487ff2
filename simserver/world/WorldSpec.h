#pragma once
// The read-only description of a world, parsed from a JSON world file. The
// live World is built from it and never changes it.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace fetchworld::sim {

enum class Shape { kSphere, kBox, kCylinder };
const char* shapeName(Shape shape);

enum class AvatarRole { kAgent, kTeacher };

struct ObjectSpec {
  std::string name;
  Shape shape = Shape::kBox;
  // Sphere: radius. Cylinder: radius and length along z. Box: full extents.
  double radius = 0.1;
  double length = 0.2;
  Eigen::Vector3d box_size{0.2, 0.2, 0.2};
  double mass = 1.0;
  Eigen::Vector3f colour{0.5f, 0.5f, 0.5f};
  double friction = 0.6;
  double restitution = 0.3;
  bool liftable = true;
  Eigen::Vector3d position{0, 0, 0};
  double yaw = 0.0;

  // Full bounding extents in the body frame.
  Eigen::Vector3d extents() const;
};

struct AvatarSpec {
  std::string name;
  AvatarRole role = AvatarRole::kAgent;
  Eigen::Vector3d position{0, 0, 0};  // centre of the body box
  double yaw = 0.0;
  Eigen::Vector3d size{0.8, 0.35, 0.5};  // length (forward), width, height
  double mass = 25.0;
  Eigen::Vector3f colour{0.6f, 0.45f, 0.3f};
  double speed = 1.5;      // m/s when walking
  double turn_rate = 3.0;  // rad/s
  double reach = 0.8;      // horizontal distance from the body centre an object can be lifted at
};

struct RoomSpec {
  Eigen::Vector2d size{10, 10};  // interior, centred on the origin
  double wall_height = 1.0;
  double wall_thickness = 0.2;
  Eigen::Vector3f floor_colour{0.55f, 0.5f, 0.45f};
  Eigen::Vector3f wall_colour{0.85f, 0.85f, 0.8f};
  double friction = 0.8;
  double restitution = 0.3;

  bool operator==(const RoomSpec&) const = default;
};

struct PhysicsSpec {
  double step = 0.01;
  Eigen::Vector3d gravity{0, 0, -9.81};
  int iterations = 20;
  double rolling_friction = 0.01;  // ODE contact rho: a rolling ball comes to rest
  double angular_damping = 0.01;
  // The solver and contact constants (ODE's names in brackets).
  double erp = 0.2;                              // error reduction per step (ERP)
  double cfm = 1e-5;                             // constraint force mixing (CFM)
  double contact_surface_layer = 0.001;          // metres of allowed penetration
  double contact_max_correcting_velocity = 5.0;  // m/s that contacts may push apart
  double bounce_velocity = 0.2;                  // m/s below which nothing bounces (bounce_vel)
  int max_contacts = 8;                          // contact points per pair of geoms
  double avatar_friction = 0.5;                  // mu of an avatar against objects

  bool operator==(const PhysicsSpec&) const = default;
};

// The most contact points per pair a world file may ask for.
inline constexpr int kMaxContactsLimit = 64;

struct PerceptionSpec {
  double percept_period = 0.1;
  double field_of_view = 120.0;  // degrees, full cone angle
  double range = 15.0;
  double hearing_range = 20.0;
  bool occlusion = true;
  int sphere_segments = 8;

  bool operator==(const PerceptionSpec&) const = default;
};

struct ActionSpec {
  double goto_timeout = 30.0;   // simulated seconds
  double blocked_after = 1.5;   // seconds without progress before goto fails
  double lift_tolerance = 0.5;  // how far the named point may be from the object lifted
  double sit_duration = 1.0;
  double jump_speed = 2.5;
  std::size_t max_say_length = 256;
  double max_reward = 1000;  // a reward or punishment is at most this large

  bool operator==(const ActionSpec&) const = default;
};

struct WorldSpec {
  // More would not start in seconds (the room's checks, ODE's bodies, the
  // first percepts): a world file with more is refused.
  static constexpr std::size_t kMaxObjects = 10000;
  std::string name = "world";
  RoomSpec room;
  PhysicsSpec physics;
  PerceptionSpec perception;
  ActionSpec actions;
  std::vector<ObjectSpec> objects;
  std::vector<AvatarSpec> avatars;

  int stepsPerPercept() const;

  // Throws ConfigError naming the file and field on any mistake.
  static WorldSpec load(const std::string& path);
  static WorldSpec parse(const std::string& json_text, const std::string& source);
  // The paper's fetch room: floor and walls, a ball, distractors, a teacher and one agent.
  static WorldSpec defaultWorld();
};

// The embedded text of simserver/worlds/fetch-room.json.
const char* defaultWorldJson();

}  // namespace fetchworld::sim
