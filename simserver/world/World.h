#pragma once
// The live ODE world: bodies for the room, objects and avatars, the avatars'
// motor actions, and what each avatar sensed since its last percept. Built
// from a read-only WorldSpec; it speaks plain C++ (WorldReports.h), not the
// wire format. Not thread-safe: one thread owns a World and makes every ODE
// call. Its implementation is split by concern: see WorldImpl.h.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "simserver/world/WorldReports.h"
#include "simserver/world/WorldSpec.h"

namespace fetchworld::sim {

class World {
 public:
  World(const WorldSpec& spec, std::uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldSpec& spec() const;
  std::uint64_t seed() const;

  // One physics step of spec().physics.step seconds.
  void step();
  // spec().stepsPerPercept() steps.
  void advancePercept();
  double time() const;
  std::uint64_t stepCount() const;
  const WorldCounters& counters() const;

  // Index lookups; -1 when there is no such name.
  int findObject(const std::string& name) const;
  int findAvatar(const std::string& name) const;
  std::size_t objectCount() const;
  std::size_t avatarCount() const;

  BodyState objectState(int object) const;
  BodyState avatarState(int avatar) const;
  double avatarYaw(int avatar) const;
  Eigen::Vector3d avatarForward(int avatar) const;
  // Where the avatar sees from: the top of its front face.
  Eigen::Vector3d eyePosition(int avatar) const;
  // Where a held object is carried.
  Eigen::Vector3d handPosition(int avatar) const;
  int holder(int object) const;   // avatar index or -1
  int holding(int avatar) const;  // object index or -1
  double energy(int avatar) const;
  bool sitting(int avatar) const;
  bool busy(int avatar) const;  // a persistent action is running

  // Avatar commands. Bad arguments, an unknown avatar included, are
  // rejected, never asserted on. Instantaneous actions report started and
  // done at once; persistent ones (goto, turn, step, sit) started now, and
  // done or failed later, in the avatar's inbox.
  // Done when the target is within 0.9 of the reach; a point on another
  // avatar's body (no free object as near it) is a goto to that avatar.
  CommandResult goTo(int avatar, const Eigen::Vector3d& target, double timeout,
                     std::uint64_t request_id);
  // Follows the object wherever it moves.
  CommandResult goToObject(int avatar, int object, double timeout, std::uint64_t request_id);
  // Follows another avatar wherever it goes; done face to face, the bodies
  // (with what the walker carries) 0.1 m apart.
  CommandResult goToAvatar(int avatar, int target, double timeout, std::uint64_t request_id);
  CommandResult turn(int avatar, double angle, std::uint64_t request_id);
  CommandResult stepBy(int avatar, double distance, std::uint64_t request_id);
  CommandResult stop(int avatar, std::uint64_t request_id);
  CommandResult lift(int avatar, const Eigen::Vector3d& point, std::uint64_t request_id);
  CommandResult drop(int avatar, std::uint64_t request_id);
  CommandResult say(int avatar, const std::string& text, std::uint64_t request_id);
  CommandResult jump(int avatar, std::uint64_t request_id);
  CommandResult sit(int avatar, std::uint64_t request_id);
  CommandResult bark(int avatar, std::uint64_t request_id);

  // World control, for the teacher role.
  CommandResult throwObject(int avatar, const std::string& object, const Eigen::Vector3d& direction,
                            double speed, std::uint64_t request_id);
  CommandResult reward(int from_avatar, const std::string& agent, double value);
  // An object, or an avatar (standing, facing `yaw` when given) by its name.
  CommandResult place(int by_avatar, const std::string& object, const Eigen::Vector3d& position,
                      std::optional<double> yaw = std::nullopt);
  CommandResult resetObject(int by_avatar, const std::string& object);
  // by_avatar -1: nobody (an event without an actor).
  // `timed_out`: the episode it ends ran out of time; `last`: no episode
  // follows. The event's text says so: kTimedOut, kTeachingEnded, comma-separated.
  void resetEpisode(int by_avatar, bool timed_out = false, bool last = false);
  static constexpr const char* kTimedOut = "timed out";
  static constexpr const char* kTeachingEnded = "teaching ended";

  // Test and benchmark hooks: set an object's pose and velocity directly.
  void setObjectMotion(int object, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                       const Eigen::Vector3d& angular_velocity = Eigen::Vector3d::Zero());

  // Records that an avatar's command was accepted, as an ACTED world event.
  void noteAction(int avatar, const std::string& action);

  // Drains what an avatar sensed, or the world events, since the last call.
  AvatarInbox takeInbox(int avatar);
  std::vector<WorldEvent> takeEvents();

  // True when a straight line from `from` to the target's centre hits some
  // other geometry first. Target and viewer are not counted as obstacles.
  bool occludedObject(const Eigen::Vector3d& from, int object, int viewer_avatar) const;
  bool occludedAvatar(const Eigen::Vector3d& from, int avatar, int viewer_avatar) const;

  // A hash of every body's pose and velocity, for determinism checks.
  std::uint64_t stateHash() const;

 private:
  CommandResult placeAvatar(int avatar, const Eigen::Vector3d& position, std::optional<double> yaw);
  // A rejection when `avatar` is no avatar's index (-1 passes if none_allowed).
  std::optional<CommandResult> checkAvatar(int avatar, bool none_allowed = false) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fetchworld::sim
