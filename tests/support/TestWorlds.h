#pragma once
// Small worlds for the unit tests, written as world-file text so that they go
// through the same parser as a user's file.

#include <string>

#include "simserver/world/WorldSpec.h"

namespace fetchworld::test {

// A 10 m room with one agent avatar "dog" at the origin facing +x, the given
// objects (a JSON array body) and optionally a teacher.
inline sim::WorldSpec roomWith(const std::string& objects_json, bool with_teacher = false,
                               const std::string& extra = "") {
  std::string avatars =
      R"({"name": "dog", "role": "agent", "position": [0, 0, 0.25], "yaw": 0,
          "size": [0.8, 0.35, 0.5], "mass": 25, "speed": 1.5, "turn_rate": 3, "reach": 0.8})";
  if (with_teacher) {
    avatars += R"(, {"name": "teacher", "role": "teacher", "position": [-3, 0, 0.9],
                     "size": [0.4, 0.5, 1.8], "mass": 70})";
  }
  const std::string text = R"({"name": "test-room", "room": {"size": [10, 10]},)" + extra +
                           R"("objects": [)" + objects_json + R"(], "avatars": [)" + avatars + "]}";
  return sim::WorldSpec::parse(text, "test-room.json");
}

inline const char* kBallAt(double x, double y, double z) {
  static thread_local std::string s;
  s = R"({"name": "ball", "shape": "sphere", "radius": 0.1, "mass": 0.2, "restitution": 0.6,
          "colour": [0.9, 0.1, 0.1], "position": [)" +
      std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) + "]}";
  return s.c_str();
}

}  // namespace fetchworld::test
