#pragma once
// A teacher's curriculum, read from a JSON file: what each stage rewards or
// punishes (each rule's steps the antecedent of a PredictiveImplication to
// Reward, as section 6.1 of the paper writes them), how each episode is set
// up (throws, placements, hiding, the teacher's place, spoken cues), when a
// stage ends (after N episodes, or sooner when its own criterion is met), the
// episode timeout and the success criterion. docs/teaching-language.md
// documents the file.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "teacher/Condition.h"

namespace fetchworld::teacher {

// What an object must look like to have an attribute: any(red,ball).
struct Attribute {
  std::string shape;                      // sphere | box | cylinder; empty: any
  std::optional<Eigen::Vector3d> colour;  // RGB within colour_tolerance (Euclidean)
  double colour_tolerance = 0.3;
  double size_min = 0, size_max = 1e9;  // the largest extent, m
};

struct Region {  // on the floor
  Eigen::Vector2d low = Eigen::Vector2d::Zero(), high = Eigen::Vector2d::Zero();
};

struct Placement {
  std::vector<std::string> objects;  // one of them, at random
  std::optional<Region> region;      // at a random free point of it...
  std::vector<std::string> behind;   // ...or hidden behind one of these, away from the agent
  bool seen = true;  // hidden while the agent can watch (shown first; see TeacherBot)
};

struct Cue {
  std::string say;     // the words
  std::string target;  // what "cued" names in this episode; may be empty
};

// One entry of a set-up's order: an action begins, or the teacher waits.
struct SetupStep {
  enum class Kind { kTeacher, kPlace, kThrow, kSay, kWait };
  Kind kind = Kind::kWait;
  double seconds = 0;  // kWait
};

struct Setup {
  std::vector<std::string> throw_objects;   // empty: nothing is thrown
  bool throw_all = false;                   // all of them, else one at random
  double speed_min = 2.5, speed_max = 4.0;  // m/s
  double yaw_spread = 0.6;                  // radians either side of the aim
  double elevation = 0.5;                   // upward component of the throw direction
  bool aim_at_centre = false;               // aim at the room's centre, not where the teacher faces
  std::vector<Placement> placements;
  std::optional<Region> teacher_region;  // the teacher starts each episode somewhere in it
  std::vector<Cue> cues;                 // one per episode; empty: none said
  bool balanced_cues = false;  // each cue once in every round of as many episodes, else at random
  // When each action begins: in this order, with waits; empty: the teacher
  // moves, objects are placed and thrown a frame apart, the cue said with them.
  std::vector<SetupStep> order;
  double show_seconds = 1.0;  // a hidden object is shown this long first
};

struct RewardRule {
  std::vector<Condition> when;  // in sequence
  double value = 1.0;           // negative: punishment
  bool ends_episode = true;     // default: value > 0
};

struct Criterion {
  int successes = 9;     // this many of...
  int of_last = 10;      // ...this many consecutive episodes of the stage
  bool per_cue = false;  // and each cue's own episodes among them at that rate
};

struct Stage {
  std::string name;
  int episodes = 1;                // at most
  std::optional<Criterion> until;  // ends the stage early when met
  std::string implication;         // for people: "PredImp(holding ball, Reward)"
  std::vector<RewardRule> rewards;
  Setup setup;
};

struct Curriculum {
  std::uint64_t seed = 1;
  double episode_timeout = 60.0;  // simulated seconds
  double near_radius = 0.5;       // the gap between two bodies on the floor (m)
  double moving_speed = 0.2;      // m/s on the floor: faster is moving
  std::map<std::string, Eigen::Vector2d> places;
  std::map<std::string, Attribute> attributes;
  std::vector<Stage> stages;
  Criterion criterion;  // in the last stage
  std::string source;   // the file it was read from, for errors

  // Throws ConfigError naming the field when a step or the set-up names an
  // object or avatar that is not in `known` (nor a place of the curriculum).
  void checkNames(const std::set<std::string>& known) const;

  // The fewest episodes the schedule allows to meet the criterion.
  int floor() const;

  // Throws ConfigError naming the file and field.
  static Curriculum load(const std::string& path);
  static Curriculum parse(const std::string& json_text, const std::string& source);
};

}  // namespace fetchworld::teacher
