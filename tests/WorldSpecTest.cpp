// Tests simserver/WorldSpec: the default world and world-file errors.
#include <catch2/catch.hpp>

#include "TestPaths.h"
#include "simserver/world/WorldSpec.h"

using namespace fetchworld;
using sim::WorldSpec;

namespace {
std::string world(const std::string& objects,
                  const std::string& avatars =
                      R"([{"name": "dog", "role": "agent", "position": [0, 0, 0.25]}])") {
  return R"({"room": {"size": [10, 10]}, "objects": )" + objects + R"(, "avatars": )" + avatars +
         "}";
}
}  // namespace

TEST_CASE("the embedded default world is the fetch room") {
  const WorldSpec w = WorldSpec::defaultWorld();
  CHECK(w.name == "fetch-room");
  REQUIRE(w.objects.size() >= 3);
  CHECK(w.objects[0].name == "ball");
  CHECK(w.objects[0].shape == sim::Shape::kSphere);
  CHECK(w.objects[0].liftable);
  int teachers = 0, agents = 0;
  for (const auto& a : w.avatars) (a.role == sim::AvatarRole::kTeacher ? teachers : agents)++;
  CHECK(teachers == 1);
  CHECK(agents == 1);
  CHECK(w.stepsPerPercept() == 10);
}

TEST_CASE("world-file errors name the file, the field and what was expected") {
  using Catch::Contains;
  CHECK_THROWS_WITH(
      WorldSpec::parse(world(R"([{"name": "b", "shape": "cone", "position": [0,0,0]}])"), "w.json"),
      "w.json: objects[0].shape: expected sphere, box or cylinder, got 'cone'");
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          world(R"([{"name": "b", "shape": "sphere", "radius": -1, "position": [0,0,0]}])"),
          "w.json"),
      Contains("w.json: objects[0].radius: expected metres from 0.001 to 1000, got -1.000000"));
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          world(R"([{"name": "b", "shape": "box", "size": [1,1], "position": [0,0,0]}])"),
          "w.json"),
      "w.json: objects[0].size: expected an array of three numbers [x, y, z]");
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          world(
              R"([{"name": "b", "shape": "sphere", "radius": 0.1, "mass": "heavy", "position": [0,0,0]}])"),
          "w.json"),
      "w.json: objects[0].mass: expected a number");
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          world(R"([{"name": "b", "shape": "sphere", "radius": 0.1, "position": [9,0,0]}])"),
          "w.json"),
      Contains("w.json: objects[0].position: lies outside the room"));
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          world(
              R"([{"name": "b", "shape": "sphere", "radius": 0.1, "position": [0,0,0], "colour": [2,0,0]}])"),
          "w.json"),
      "w.json: objects[0].colour: expected colour components in [0, 1]");
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          world(
              R"([{"name": "b", "shape": "sphere", "radius": 0.1, "position": [0,0,0], "bounciness": 1}])"),
          "w.json"),
      "w.json: objects[0].bounciness: unknown field");
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          world(R"([{"name": "dog", "shape": "sphere", "radius": 0.1, "position": [0,0,0]}])"),
          "w.json"),
      Contains("w.json: avatars[0].name: duplicates another object or avatar name 'dog'"));
  CHECK_THROWS_WITH(
      WorldSpec::parse(world("[]", R"([{"name": "t", "role": "teacher", "position": [0,0,1]}])"),
                       "w.json"),
      "w.json: avatars: expected at least one avatar with role 'agent'");
  CHECK_THROWS_WITH(
      WorldSpec::parse(world("[]", R"([{"name": "t", "role": "dog", "position": [0,0,1]}])"),
                       "w.json"),
      "w.json: avatars[0].role: expected agent or teacher, got 'dog'");
  CHECK_THROWS_WITH(WorldSpec::parse(R"({"objects": []})", "w.json"),
                    "w.json: avatars: missing (required)");
  CHECK_THROWS_WITH(WorldSpec::parse(R"({"room": {"size": [10]}, "avatars": []})", "w.json"),
                    "w.json: room.size: expected two positive numbers [x, y]");
  CHECK_THROWS_WITH(WorldSpec::parse(R"([1, 2])", "w.json"),
                    "w.json: expected a JSON object at the top level");
  CHECK_THROWS_WITH(
      WorldSpec::parse(R"({"room": {"size": [10, 10]}, "physics": {"step": 0.5}, "avatars": []})",
                       "w.json"),
      "w.json: physics.step: expected at most 0.05 s for a stable simulation");
}

TEST_CASE("a world file is read from disk with its path in errors") {
  CHECK_THROWS_WITH(WorldSpec::load("/no/such/world.json"),
                    "/no/such/world.json: cannot open the file");
  const WorldSpec w = WorldSpec::load(FETCHWORLD_WORLDS_DIR "/fetch-room.json");
  CHECK(w.objects.size() == WorldSpec::defaultWorld().objects.size());
}

TEST_CASE("the solver and contact constants come from the world file, with defaults") {
  const WorldSpec d = WorldSpec::defaultWorld();
  CHECK(d.physics.erp == 0.2);
  CHECK(d.physics.cfm == 1e-5);
  CHECK(d.physics.max_contacts == 8);
  const auto with = [](const std::string& physics) {
    return R"({"room": {"size": [10, 10]}, "physics": )" + physics +
           R"(, "avatars": [{"name": "a", "role": "agent", "position": [0, 0, 0.25]}]})";
  };
  const WorldSpec w =
      WorldSpec::parse(with(R"({"erp": 0.5, "cfm": 0.001, "contact_surface_layer": 0.002,
               "contact_max_correcting_velocity": 2, "bounce_velocity": 0.1, "max_contacts": 4,
               "avatar_friction": 0.3})"),
                       "w.json");
  CHECK(w.physics.erp == 0.5);
  CHECK(w.physics.cfm == 0.001);
  CHECK(w.physics.contact_surface_layer == 0.002);
  CHECK(w.physics.contact_max_correcting_velocity == 2);
  CHECK(w.physics.bounce_velocity == 0.1);
  CHECK(w.physics.max_contacts == 4);
  CHECK(w.physics.avatar_friction == 0.3);
  CHECK_THROWS_WITH(WorldSpec::parse(with(R"({"erp": 2})"), "w.json"),
                    "w.json: physics.erp: expected a number in [0, 1], got 2.000000");
  CHECK_THROWS_WITH(WorldSpec::parse(with(R"({"max_contacts": 100})"), "w.json"),
                    "w.json: physics.max_contacts: expected a whole number from 1 to 64");
  CHECK_THROWS_WITH(WorldSpec::parse(with(R"({"iterations": 1e30})"), "w.json"),
                    "w.json: physics.iterations: expected at most 1000 solver iterations per step");
  CHECK_THROWS_WITH(WorldSpec::parse(with(R"({"contact_surface_layer": -1})"), "w.json"),
                    "w.json: physics.contact_surface_layer: expected metres from 0 to 0.1");
}

TEST_CASE("world files ODE could not integrate, or JSON numbers out of range, are refused") {
  const auto with = [](const std::string& object) {
    return R"({"room": {"size": [10, 10]}, "objects": [)" + object +
           R"(], "avatars": [{"name": "a", "role": "agent", "position": [0, 0, 0.25]}]})";
  };
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          with(R"({"name": "b", "shape": "sphere", "radius": 1e-300, "position": [2, 2, 0.1]})"),
          "w.json"),
      Catch::StartsWith("w.json: objects[0].radius: expected metres from 0.001 to 1000"));
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          with(R"({"name": "b", "shape": "box", "size": [1, 1, 1e-9], "position": [2, 2, 0.5]})"),
          "w.json"),
      "w.json: objects[0].size: expected three extents from 0.001 to 1000 m");
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          with(
              R"({"name": "b", "shape": "sphere", "radius": 0.1, "mass": 1e-300, "position": [2, 2, 0.1]})"),
          "w.json"),
      "w.json: objects[0].mass: expected kilograms from 1e-06 to 1e+06");
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          with(R"({"name": "b", "shape": "sphere", "radius": 1e999, "position": [2, 2, 0.1]})"),
          "w.json"),
      Catch::StartsWith("w.json: not usable JSON:"));
  // An avatar 8.9e33 m long once overflowed the overlap check's grid (found by fuzzing).
  CHECK_THROWS_WITH(
      WorldSpec::parse(R"({"room": {"size": [10, 10]}, "avatars": [{"name": "a", "role": "agent",
                           "position": [0, 0, 0.25], "size": [8.9e33, 0.35, 0.5]}]})",
                       "w.json"),
      "w.json: avatars[0].size: expected three extents from 0.001 to 1000 m");
}

TEST_CASE("overlap checks find the first overlap among many things") {
  // Start-up grew quadratically with the object count (80,000 objects took
  // 3.7 s); the grid check gives the pairwise scan's first overlap.
  std::string objects;
  for (int i = 0; i < 400; ++i) {
    if (i) objects += ",";
    objects += R"({"name": "o)" + std::to_string(i) +
               R"(", "shape": "box", "size": [0.1, 0.1, 0.1], "position": [)" +
               std::to_string(-4.5 + 0.2 * (i % 40)) + "," + std::to_string(-4.5 + 0.2 * (i / 40)) +
               ",0.05]}";
  }
  const auto with = [&](const std::string& extra) {
    return R"({"room": {"size": [10, 10]}, "objects": [)" + objects + extra +
           R"(], "avatars": [{"name": "a", "role": "agent", "position": [3, 3, 0.25]}]})";
  };
  CHECK(WorldSpec::parse(with(""), "w.json").objects.size() == 400);
  // Overlaps o41 (x -4.3, y -4.3) and o42: the earlier is named.
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          with(
              R"(, {"name": "x", "shape": "box", "size": [0.3, 0.1, 0.1], "position": [-4.2, -4.3, 0.05]})"),
          "w.json"),
      "w.json: objects[400].position: overlaps objects[41] at the start");
  // A large thing overlapping everything below it.
  CHECK_THROWS_WITH(
      WorldSpec::parse(
          with(
              R"(, {"name": "slab", "shape": "box", "size": [9, 9, 0.1], "position": [0, 0, 0.05]})"),
          "w.json"),
      "w.json: objects[400].position: overlaps objects[0] at the start");
}
