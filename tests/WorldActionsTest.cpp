// Tests the avatars' motor actions in simserver/World: goto, lift, drop, and
// their failures.
#include <catch2/catch.hpp>

#include "TestWorlds.h"
#include "common/Footprint.h"
#include "simserver/world/World.h"

using namespace fetchworld;
using Eigen::Vector3d;

namespace {
// Steps until the avatar's action reports done or failed; returns the final status.
sim::ActionStatus runAction(sim::World& world, int avatar, std::uint64_t id, double max_seconds) {
  const int steps = static_cast<int>(max_seconds / world.spec().physics.step);
  for (int i = 0; i < steps; ++i) {
    world.step();
    for (const auto& s : world.takeInbox(avatar).statuses) {
      if (s.request_id == id && s.state != sim::ActionState::kStarted) return s;
    }
  }
  return {};
}

const char* kBlock =
    R"({"name": "block", "shape": "box", "size": [0.2, 0.2, 0.2], "mass": 0.5,
        "position": [0.7, 0, 0.1]})";
}  // namespace

TEST_CASE("goto walks to its target and reports done") {
  sim::World world(test::roomWith(""), 1);
  const int dog = world.findAvatar("dog");
  REQUIRE(world.goTo(dog, Vector3d(3, 2, 0), 0, 11).accepted());
  const auto status = runAction(world, dog, 11, 20);
  CHECK(status.state == sim::ActionState::kDone);
  CHECK(status.action == "goto");
  const Vector3d at = world.avatarState(dog).position;
  CHECK((at - Vector3d(3, 2, 0)).head<2>().norm() < 0.8);
  CHECK(world.energy(dog) < 1.0);  // walking costs energy
}

TEST_CASE("goto fails as blocked when a wall is in the way") {
  sim::World world(test::roomWith(""), 1);
  const int dog = world.findAvatar("dog");
  REQUIRE(world.goTo(dog, Vector3d(8, 0, 0), 0, 5).accepted());  // beyond the +x wall
  const auto status = runAction(world, dog, 5, 30);
  CHECK(status.state == sim::ActionState::kFailed);
  CHECK(status.reason == sim::FailReason::kBlocked);
  CHECK(world.avatarState(dog).position.x() < 5.0);
}

TEST_CASE("goto fails with a timeout when it takes too long") {
  sim::World world(test::roomWith(""), 1);
  const int dog = world.findAvatar("dog");
  REQUIRE(world.goTo(dog, Vector3d(4, 4, 0), 1.0, 3).accepted());
  const auto status = runAction(world, dog, 3, 5);
  CHECK(status.state == sim::ActionState::kFailed);
  CHECK(status.reason == sim::FailReason::kTimeout);
}

TEST_CASE("a newer action cancels the running one") {
  sim::World world(test::roomWith(""), 1);
  const int dog = world.findAvatar("dog");
  world.goTo(dog, Vector3d(4, 4, 0), 0, 1);
  world.step();
  world.turn(dog, 1.0, 2);
  const auto statuses = world.takeInbox(dog).statuses;
  bool cancelled = false;
  for (const auto& s : statuses) {
    cancelled = cancelled || (s.request_id == 1 && s.reason == sim::FailReason::kCancelled);
  }
  CHECK(cancelled);
}

TEST_CASE("lift takes an object within reach and it follows the avatar, drop puts it in front") {
  sim::World world(test::roomWith(kBlock), 1);
  const int dog = world.findAvatar("dog");
  const int block = world.findObject("block");
  for (int i = 0; i < 20; ++i) world.step();  // settle
  REQUIRE(world.lift(dog, world.objectState(block).position, 1).accepted());
  CHECK(world.holding(dog) == block);
  CHECK(world.holder(block) == dog);
  REQUIRE(world.goTo(dog, Vector3d(-3, 3, 0), 0, 2).accepted());
  REQUIRE(runAction(world, dog, 2, 20).state == sim::ActionState::kDone);
  const Vector3d hand = world.handPosition(dog);
  CHECK((world.objectState(block).position - hand).norm() < 0.05);
  CHECK((world.objectState(block).position - Vector3d(-3, 3, 0)).head<2>().norm() < 1.5);

  REQUIRE(world.drop(dog, 3).accepted());
  CHECK(world.holding(dog) == -1);
  for (int i = 0; i < 100; ++i) world.step();
  const Vector3d p = world.objectState(block).position;
  const Vector3d me = world.avatarState(dog).position;
  CHECK((p - me).dot(world.avatarForward(dog)) > 0.4);  // in front of the body
  CHECK((p - me).head<2>().norm() < 1.0);
  CHECK(p.z() == Approx(0.1).margin(0.02));  // resting on the floor
  CHECK(world.objectState(block).velocity.norm() < 0.05);

  const auto events = world.takeEvents();
  REQUIRE(events.size() == 2);
  CHECK(events[0].kind == sim::WorldEvent::Kind::kLifted);
  CHECK(events[0].object == "block");
  CHECK(events[1].kind == sim::WorldEvent::Kind::kDropped);
}

TEST_CASE("lift fails beyond reach, with full hands, and with nothing at the point") {
  sim::World world(
      test::roomWith(
          R"({"name": "far", "shape": "box", "size": [0.2, 0.2, 0.2], "position": [3, 0, 0.1]},
                          {"name": "near", "shape": "box", "size": [0.2, 0.2, 0.2], "position": [0.7, 0, 0.1]},
                          {"name": "heavy", "shape": "box", "size": [0.3, 0.3, 0.3], "position": [0, 0.7, 0.15], "liftable": false})"),
      1);
  const int dog = world.findAvatar("dog");
  for (int i = 0; i < 20; ++i) world.step();
  auto far = world.lift(dog, Vector3d(3, 0, 0.1), 1);
  CHECK(far.code == sim::Reject::kOutOfReach);
  CHECK_THAT(far.reason, Catch::Contains("beyond reach"));
  CHECK(world.lift(dog, Vector3d(0, -2, 0), 2).code == sim::Reject::kOutOfReach);
  CHECK(world.lift(dog, Vector3d(0, 0.7, 0.15), 3).code == sim::Reject::kNotLiftable);
  CHECK(world.drop(dog, 4).code == sim::Reject::kNotHolding);
  REQUIRE(world.lift(dog, Vector3d(0.7, 0, 0.1), 5).accepted());
  CHECK(world.lift(dog, Vector3d(0.7, 0, 0.1), 6).code == sim::Reject::kHandsFull);
}

TEST_CASE("lift reaches for the object nearest its point, and takes no other one instead") {
  // The dog (reach 0.8 m) at the origin: "inside" within reach, "outside" just beyond it,
  // 0.3 m apart, both within lift_tolerance (0.5 m) of a point by "outside".
  sim::World world(
      test::roomWith(
          R"({"name": "inside", "shape": "box", "size": [0.2, 0.2, 0.2], "position": [0.7, 0, 0.1]},
             {"name": "outside", "shape": "box", "size": [0.2, 0.2, 0.2], "position": [1.0, 0, 0.1]})"),
      1);
  const int dog = world.findAvatar("dog");
  for (int i = 0; i < 20; ++i) world.step();
  const auto reached = world.lift(dog, Vector3d(1.05, 0, 0.1), 1);
  CHECK(reached.code == sim::Reject::kOutOfReach);
  CHECK_THAT(reached.reason, Catch::Contains("beyond reach"));
  CHECK(world.holding(dog) == -1);
  // The point nearer "inside": that one.
  REQUIRE(world.lift(dog, Vector3d(0.8, 0, 0.1), 2).accepted());
  CHECK(world.holding(dog) == world.findObject("inside"));
}

TEST_CASE("lift at an unliftable object fails, and takes nothing hidden behind it") {
  // A ball beside a crate, both within reach, the ball within lift_tolerance
  // of the crate's centre: the crate is what is reached for.
  sim::World world(
      test::roomWith(
          R"({"name": "crate", "shape": "box", "size": [0.3, 0.3, 0.3], "position": [0.6, 0.25, 0.15], "liftable": false},
             {"name": "ball", "shape": "sphere", "radius": 0.1, "position": [0.6, -0.05, 0.1]})"),
      1);
  const int dog = world.findAvatar("dog");
  for (int i = 0; i < 20; ++i) world.step();
  const auto crate = world.lift(dog, Vector3d(0.6, 0.25, 0.15), 1);
  CHECK(crate.code == sim::Reject::kNotLiftable);
  CHECK(world.holding(dog) == -1);
  // A point off the ball towards the crate, still nearer the ball's centre: the ball.
  REQUIRE(world.lift(dog, Vector3d(0.6, 0.03, 0.1), 2).accepted());
  CHECK(world.holding(dog) == world.findObject("ball"));
}

TEST_CASE("bad arguments are rejected, not asserted on") {
  sim::World world(test::roomWith(""), 1);
  const int dog = world.findAvatar("dog");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(world.goTo(dog, Vector3d(nan, 0, 0), 0, 1).code == sim::Reject::kBadArgument);
  CHECK(world.turn(dog, nan, 2).code == sim::Reject::kBadArgument);
  CHECK(world.say(dog, std::string(1000, 'a'), 3).code == sim::Reject::kBadArgument);
  CHECK(world.throwObject(dog, "nothing", Vector3d(1, 0, 0), 3, 4).code ==
        sim::Reject::kUnknownTarget);
  CHECK(world.reward(dog, "nobody", 1).code == sim::Reject::kUnknownTarget);
}

TEST_CASE("speech reaches other avatars in range, rewards reach the named agent") {
  sim::World world(test::roomWith("", true), 1);
  const int dog = world.findAvatar("dog");
  const int teacher = world.findAvatar("teacher");
  REQUIRE(world.say(teacher, "fetch", 1).accepted());
  REQUIRE(world.reward(teacher, "dog", 0.5).accepted());
  const auto inbox = world.takeInbox(dog);
  REQUIRE(inbox.heard.size() == 1);
  CHECK(inbox.heard[0].text == "fetch");
  CHECK(inbox.heard[0].speaker_position.x() == Approx(-3));
  REQUIRE(inbox.rewards.size() == 1);
  CHECK(inbox.rewards[0].value == 0.5);
  CHECK(world.takeInbox(teacher).heard.empty());  // a speaker does not hear itself
}

TEST_CASE("goto an object follows it as it moves, and fails when another avatar takes it") {
  sim::World world(test::roomWith(test::kBallAt(3, 0, 0.1), true), 1);
  const int dog = world.findAvatar("dog");
  const int teacher = world.findAvatar("teacher");
  const int ball = world.findObject("ball");
  REQUIRE(world.goToObject(dog, ball, 0, 1).accepted());
  for (int i = 0; i < 50; ++i) world.step();
  world.setObjectMotion(ball, Vector3d(0, 3, 0.1), Vector3d::Zero());  // it moves away
  const auto status = runAction(world, dog, 1, 20);
  CHECK(status.state == sim::ActionState::kDone);
  CHECK((world.avatarState(dog).position - Vector3d(0, 3, 0)).head<2>().norm() < 0.8);

  REQUIRE(world.goToObject(dog, ball, 0, 2).accepted());
  world.setObjectMotion(ball, world.avatarState(teacher).position + Vector3d(0.5, 0, -0.8),
                        Vector3d::Zero());
  world.step();
  REQUIRE(world.lift(teacher, world.objectState(ball).position, 3).accepted());
  const auto lost = runAction(world, dog, 2, 5);
  CHECK(lost.state == sim::ActionState::kFailed);
  CHECK(lost.reason == sim::FailReason::kTargetLost);
  CHECK(world.goToObject(dog, 99, 0, 4).code == sim::Reject::kUnknownTarget);
}

TEST_CASE("a bark reports only itself, whatever the say limit, and leaves other statuses alone") {
  // A say limit shorter than the bark's "woof" once made a rejected bark
  // erase another action's statuses and report done.
  sim::World world(test::roomWith("", true, R"("actions": {"max_say_length": 2},)"), 1);
  const int dog = world.findAvatar("dog");
  const int teacher = world.findAvatar("teacher");
  REQUIRE(world.goTo(dog, Vector3d(3, 0, 0), 0, 7).accepted());
  REQUIRE(world.bark(dog, 8).accepted());
  const auto statuses = world.takeInbox(dog).statuses;
  REQUIRE(statuses.size() == 3);
  CHECK((statuses[0].request_id == 7 && statuses[0].state == sim::ActionState::kStarted));
  CHECK((statuses[1].request_id == 8 && statuses[1].action == "bark" &&
         statuses[1].state == sim::ActionState::kStarted));
  CHECK((statuses[2].request_id == 8 && statuses[2].state == sim::ActionState::kDone));
  const auto heard = world.takeInbox(teacher).heard;
  REQUIRE(heard.size() == 1);
  CHECK(heard[0].text == "woof");
  CHECK(world.say(dog, "woof", 9).code == sim::Reject::kBadArgument);  // speech is limited
}

TEST_CASE("a command for an avatar index that does not exist is rejected") {
  sim::World world(test::roomWith("", true), 1);
  for (int bad : {-1, 2, 1000}) {
    CHECK(world.goTo(bad, Vector3d(1, 0, 0), 0, 1).code == sim::Reject::kUnknownTarget);
    CHECK(world.lift(bad, Vector3d(1, 0, 0), 2).code == sim::Reject::kUnknownTarget);
    CHECK(world.bark(bad, 3).code == sim::Reject::kUnknownTarget);
    CHECK(world.say(bad, "hi", 4).code == sim::Reject::kUnknownTarget);
    CHECK(world.sit(bad, 5).code == sim::Reject::kUnknownTarget);
  }
  CHECK(world.reward(1000, "dog", 1).code == sim::Reject::kUnknownTarget);
  CHECK(world.reward(-1, "dog", 1).accepted());  // nobody in particular
}

TEST_CASE("the teacher places an avatar, itself included, standing and facing a yaw") {
  sim::World world(test::roomWith(kBlock, true), 1);
  const int teacher = world.findAvatar("teacher");
  const int dog = world.findAvatar("dog");
  REQUIRE(world.goTo(dog, Vector3d(3, 2, 0), 0, 7).accepted());
  REQUIRE(world.place(teacher, "teacher", Vector3d(2, -3, 5), 1.0).accepted());
  CHECK((world.avatarState(teacher).position.head<2>() - Eigen::Vector2d(2, -3)).norm() < 1e-9);
  CHECK(world.avatarState(teacher).position.z() < 2);  // at its own height, not z = 5
  CHECK(world.avatarYaw(teacher) == Approx(1.0));
  // Another avatar too; its running goto is cancelled.
  REQUIRE(world.place(teacher, "dog", Vector3d(-2, -2, 0)).accepted());
  const auto inbox = world.takeInbox(dog);
  REQUIRE_FALSE(inbox.statuses.empty());
  CHECK(inbox.statuses.back().reason == sim::FailReason::kCancelled);
  // Not outside the room, not on the block, no yaw for objects (roles are the Simulation's).
  CHECK(world.place(teacher, "teacher", Vector3d(4.9, 0, 0)).code == sim::Reject::kBadArgument);
  CHECK(world.place(teacher, "dog", Vector3d(0.7, 0, 0)).code == sim::Reject::kBadArgument);
  CHECK(world.place(teacher, "block", Vector3d(1, 1, 0.1), 0.5).code == sim::Reject::kBadArgument);
  CHECK(world.place(teacher, "nobody", Vector3d(1, 1, 0)).code == sim::Reject::kUnknownTarget);
}

TEST_CASE("a goto to a point on another avatar's body ends face to face") {
  // It once stopped 0.72 m from the point, whatever the point was on: 0.9 m
  // centre to centre end on, and a teacher judging 0.8 m was never met.
  // The teacher (0.4 x 0.5 m) at (-3, 0) faces +x, towards the dog at the origin.
  for (const Vector3d& point : {Vector3d(-2.8, 0, 0.5), Vector3d(-3, 0.25, 0.5)}) {
    sim::World world(test::roomWith("", /*with_teacher=*/true), 1);
    const int dog = world.findAvatar("dog");
    const int teacher = world.findAvatar("teacher");
    REQUIRE(world.goTo(dog, point, 0, 21).accepted());
    const auto status = runAction(world, dog, 21, 20);
    CHECK(status.state == sim::ActionState::kDone);
    auto footprint = [&](int a, double length, double width) {
      return Footprint::box(world.avatarState(a).position.head<2>(), world.avatarYaw(a), length,
                            width);
    };
    const double gap = footprintGap(footprint(dog, 0.8, 0.35), footprint(teacher, 0.4, 0.5));
    INFO("to " << point.transpose() << ": a gap of " << gap << " m");
    CHECK(gap < 0.15);
    CHECK(gap > 0.02);  // and not pushing into it
  }
  // A point off every body is reached as before, within 0.9 of the reach.
  sim::World world(test::roomWith("", /*with_teacher=*/true), 1);
  const int dog = world.findAvatar("dog");
  REQUIRE(world.goTo(dog, Vector3d(-2.0, 0, 0.5), 0, 22).accepted());
  CHECK(runAction(world, dog, 22, 20).state == sim::ActionState::kDone);
  CHECK((world.avatarState(dog).position - Vector3d(-2.0, 0, 0)).head<2>().norm() ==
        Approx(0.72).margin(0.05));
}
