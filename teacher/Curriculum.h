#pragma once
// A teacher's curriculum, read from a JSON file: the object to throw and how,
// the reward stages (each the antecedent of a PredictiveImplication to Reward,
// as section 6.1 of the paper writes them), the episodes of each stage, the
// episode timeout and the success criterion.

#include <cstdint>
#include <string>
#include <vector>

namespace fetchworld::teacher {

struct StageStep {
  enum class Kind { kHolding, kDoneGoto, kDoneLift, kDoneDrop };
  Kind kind;
  std::string target;  // an object or avatar name
  std::string text;    // as written: "done goto teacher"
};

struct Stage {
  std::string name;
  int episodes = 1;
  double reward = 1.0;
  std::string implication;  // for people: "PredImp(holding ball, Reward)"
  std::vector<StageStep> sequence;
};

struct Curriculum {
  std::string object = "ball";
  std::string cue = "fetch";
  std::uint64_t seed = 1;
  double speed_min = 2.5, speed_max = 4.0;  // m/s
  double yaw_spread = 0.6;                  // radians either side of the teacher's facing
  double elevation = 0.5;                   // upward component of the throw direction
  double episode_timeout = 60.0;            // simulated seconds
  double near_radius = 1.2;
  std::vector<Stage> stages;
  int criterion_successes = 9;  // in the last stage, this many of...
  int criterion_window = 10;    // ...this many consecutive episodes

  // Throws ConfigError naming the file and field.
  static Curriculum load(const std::string& path);
  static Curriculum parse(const std::string& json_text, const std::string& source);
};

}  // namespace fetchworld::teacher
