#pragma once
// One step of what a teacher rewards, as a curriculum writes it:
//   [not] holding T | near T T | moving T | done ACTION [T] [near P] | heard WORD
//   | STEP and STEP [and ...]                       [for SECONDS] [within SECONDS]
// T names what the teacher sees: an object or avatar by name, "agent" (the
// avatar taught), "teacher" (the teacher itself), a place of the curriculum,
// "cued" (this episode's cue's target), "thrown" (this episode's thrown
// object), or any(ATTR,...) for any object with all those attributes.

#include <string>
#include <vector>

namespace fetchworld::teacher {

struct Target {
  enum class Kind { kNamed, kAgent, kTeacher, kCued, kThrown, kAny };
  Kind kind = Kind::kNamed;
  std::string name;                     // kNamed: an object, avatar or place
  std::vector<std::string> attributes;  // kAny
  std::string text;                     // as written
};

struct Condition {
  enum class Kind { kHolding, kNear, kMoving, kDone, kHeard, kAll };
  Kind kind = Kind::kHolding;
  bool negated = false;
  std::string action;            // kDone: any action of the agent (goto, lift, drop, sit, bark...)
  std::vector<Target> targets;   // kHolding 1, kNear 2, kMoving 1, kDone 0 or 1
  std::vector<Target> where;     // kDone: near what the agent must be as it acts (0 or 1)
  std::string word;              // kHeard
  std::vector<Condition> parts;  // kAll: states that must hold in the same frame
  double within = 0;             // > 0: seconds after the step before (or the episode's start)
  double for_seconds = 0;        // > 0: the step must hold throughout this long
  std::string text;              // as written: "done goto teacher"

  // Every target the step names, its parts' included.
  std::vector<const Target*> everyTarget() const;
  // Whether it is an event (an action done, a word heard), not a state.
  bool isEvent() const;

  // Throws std::invalid_argument saying what was expected.
  static Condition parse(const std::string& text);
};

}  // namespace fetchworld::teacher
