#pragma once
// What the World reports, in plain C++: command outcomes, action statuses,
// what an avatar sensed and the world events. The wire types they become
// live at the edge (WireConversion.h), so the physics core compiles and
// tests without the protocol.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fetchworld::sim {

// Why a command was refused (mirrors wire::RejectCode).
enum class Reject : std::uint8_t {
  kNone,
  kNoAction,       // the command carried no action
  kNotAllowed,     // the client's role may not send it
  kUnknownTarget,  // no such object or avatar
  kOutOfReach,
  kHandsFull,
  kNotHolding,
  kBadArgument,  // not finite, out of range, too long
  kBusy,         // the avatar cannot do this now
  kNotLiftable,  // the object at that point cannot be lifted
};

// The outcome of a command: accepted, or rejected with a reason.
struct CommandResult {
  Reject code = Reject::kNone;
  std::string reason;

  bool accepted() const { return code == Reject::kNone; }
  static CommandResult ok() { return {}; }
  static CommandResult reject(Reject c, std::string why) { return {c, std::move(why)}; }
};

enum class ActionState : std::uint8_t { kStarted, kDone, kFailed };
enum class FailReason : std::uint8_t { kNone, kBlocked, kTimeout, kTargetLost, kCancelled };

// An action's progress, under the request id of the command that started it.
struct ActionStatus {
  std::uint64_t request_id = 0;
  std::string action;
  ActionState state = ActionState::kStarted;
  FailReason reason = FailReason::kNone;
  double time = 0;
};

struct Utterance {
  Eigen::Vector3d speaker_position = Eigen::Vector3d::Zero();
  std::string text;
  double time = 0;
};

struct RewardNotice {
  double value = 0;
  double time = 0;
};

struct Touch {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // pointing away from the avatar
};

// What an avatar sensed since it was last drained.
struct AvatarInbox {
  std::vector<ActionStatus> statuses;
  std::vector<Utterance> heard;
  std::vector<RewardNotice> rewards;
  std::vector<Touch> touch;
};

// What happened in the world, for teachers and observers.
struct WorldEvent {
  enum class Kind : std::uint8_t {
    kLifted,
    kDropped,
    kThrown,
    kSaid,
    kRewarded,
    kPlaced,
    kEpisodeReset,
    kActed,  // an avatar's command was accepted; text is the command's name
  };
  Kind kind = Kind::kActed;
  std::string actor;   // avatar name, if any
  std::string object;  // object name, if any
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::string text;  // what was said, or the command's name
  double value = 0;  // reward value, or a throw's speed
  double time = 0;
};

struct BodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

// Counted instead of fatal, as MuJoCo counts its warnings.
struct WorldCounters {
  std::uint64_t step_failures = 0;     // dWorldQuickStep reported an allocation failure
  std::uint64_t nonfinite_resets = 0;  // a body blew up and was put back to its start pose
  std::uint64_t strays_returned = 0;   // an object left the room and was put back
};

}  // namespace fetchworld::sim
