#include "simserver/world/WireConversion.h"

#include <string>

#include "common/WireGeometry.h"
#include "simserver/world/World.h"

namespace fetchworld::sim {

wire::RejectCode toWire(Reject code) {
  switch (code) {
    case Reject::kNone:
      return wire::REJECT_UNSPECIFIED;
    case Reject::kNoAction:
      return wire::REJECT_NO_ACTION;
    case Reject::kNotAllowed:
      return wire::REJECT_NOT_ALLOWED;
    case Reject::kUnknownTarget:
      return wire::REJECT_UNKNOWN_TARGET;
    case Reject::kOutOfReach:
      return wire::REJECT_OUT_OF_REACH;
    case Reject::kHandsFull:
      return wire::REJECT_HANDS_FULL;
    case Reject::kNotHolding:
      return wire::REJECT_NOT_HOLDING;
    case Reject::kBadArgument:
      return wire::REJECT_BAD_ARGUMENT;
    case Reject::kBusy:
      return wire::REJECT_BUSY;
    case Reject::kNotLiftable:
      return wire::REJECT_NOT_LIFTABLE;
  }
  return wire::REJECT_UNSPECIFIED;
}

namespace {
wire::ActionState toWire(ActionState state) {
  switch (state) {
    case ActionState::kStarted:
      return wire::ACTION_STARTED;
    case ActionState::kDone:
      return wire::ACTION_DONE;
    case ActionState::kFailed:
      return wire::ACTION_FAILED;
  }
  return wire::ACTION_FAILED;
}

wire::FailReason toWire(FailReason reason) {
  switch (reason) {
    case FailReason::kNone:
      return wire::FAIL_NONE;
    case FailReason::kBlocked:
      return wire::FAIL_BLOCKED;
    case FailReason::kTimeout:
      return wire::FAIL_TIMEOUT;
    case FailReason::kTargetLost:
      return wire::FAIL_TARGET_LOST;
    case FailReason::kCancelled:
      return wire::FAIL_CANCELLED;
  }
  return wire::FAIL_NONE;
}

wire::WorldEvent::Kind toWire(WorldEvent::Kind kind) {
  switch (kind) {
    case WorldEvent::Kind::kLifted:
      return wire::WorldEvent::LIFTED;
    case WorldEvent::Kind::kDropped:
      return wire::WorldEvent::DROPPED;
    case WorldEvent::Kind::kThrown:
      return wire::WorldEvent::THROWN;
    case WorldEvent::Kind::kSaid:
      return wire::WorldEvent::SAID;
    case WorldEvent::Kind::kRewarded:
      return wire::WorldEvent::REWARDED;
    case WorldEvent::Kind::kPlaced:
      return wire::WorldEvent::PLACED;
    case WorldEvent::Kind::kEpisodeReset:
      return wire::WorldEvent::EPISODE_RESET;
    case WorldEvent::Kind::kActed:
      return wire::WorldEvent::ACTED;
  }
  return wire::WorldEvent::ACTED;
}
}  // namespace

wire::ActionStatus toWire(const ActionStatus& status) {
  wire::ActionStatus s;
  s.set_request_id(status.request_id);
  s.set_action(status.action);
  s.set_state(toWire(status.state));
  s.set_reason(toWire(status.reason));
  s.set_time(status.time);
  return s;
}

wire::Utterance toWire(const Utterance& utterance) {
  wire::Utterance u;
  setVec3(u.mutable_speaker_position(), utterance.speaker_position);
  u.set_text(utterance.text);
  u.set_time(utterance.time);
  return u;
}

wire::RewardNotice toWire(const RewardNotice& reward) {
  wire::RewardNotice r;
  r.set_value(reward.value);
  r.set_time(reward.time);
  return r;
}

wire::Touch toWire(const Touch& touch) {
  wire::Touch t;
  setVec3(t.mutable_position(), touch.position);
  setVec3(t.mutable_normal(), touch.normal);
  return t;
}

wire::WorldEvent toWire(const WorldEvent& event) {
  wire::WorldEvent e;
  e.set_kind(toWire(event.kind));
  e.set_actor(event.actor);
  e.set_object(event.object);
  setVec3(e.mutable_position(), event.position);
  e.set_text(event.text);
  e.set_value(event.value);
  e.set_time(event.time);
  return e;
}

void tellAgent(const wire::WorldEvent& event, wire::Percept& percept) {
  if (event.kind() != wire::WorldEvent::EPISODE_RESET) return;
  percept.set_episode_reset(true);
  const std::string& why = event.text();
  if (why.find(World::kTimedOut) != std::string::npos) percept.set_episode_timed_out(true);
  if (why.find(World::kTeachingEnded) != std::string::npos) percept.set_teaching_ended(true);
}

}  // namespace fetchworld::sim
