// Tests simserver/WorldSpec: the default world and world-file errors.
#include <catch2/catch.hpp>

#include "TestPaths.h"
#include "simserver/WorldSpec.h"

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
      Contains("w.json: objects[0].radius: expected a positive number"));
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
                    "w.json: room: missing (required)");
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
