// Tests simserver/World physics against ground truth: projectile flight,
// bounce, coming to rest, and repeatability for a seed.
#include <catch2/catch.hpp>

#include "TestWorlds.h"
#include "simserver/world/World.h"

using namespace fetchworld;
using Eigen::Vector3d;

TEST_CASE("a thrown ball follows the projectile path until its first contact") {
  const sim::WorldSpec spec = test::roomWith(test::kBallAt(-4, 3, 0.1));
  sim::World world(spec, 1);
  const int ball = world.findObject("ball");
  const Vector3d p0(-4, 3, 1.5), v0(3.0, -1.0, 4.0);
  world.setObjectMotion(ball, p0, v0);
  const double g = 9.81;
  double worst = 0;
  int flight_steps = 0;
  for (int i = 0; i < 1000; ++i) {
    world.step();
    const double t = world.time();
    const Vector3d expected = p0 + v0 * t + Vector3d(0, 0, -0.5 * g * t * t);
    const Vector3d actual = world.objectState(ball).position;
    if (expected.z() < 0.1 + 0.02) break;  // contact with the floor is near
    const double displacement = (expected - p0).norm();
    worst = std::max(worst, (actual - expected).norm() / displacement);
    ++flight_steps;
  }
  CHECK(flight_steps > 80);  // about a second in the air
  CHECK(worst < 0.02);
}

TEST_CASE("a dropped ball bounces, rolls and comes to rest") {
  const sim::WorldSpec spec = test::roomWith(test::kBallAt(-4, 3, 0.1));
  sim::World world(spec, 1);
  const int ball = world.findObject("ball");
  world.setObjectMotion(ball, Vector3d(-4, 3, 2.0), Vector3d(1.0, 0, 0));
  bool fell = false, bounced = false;
  double apex_after_bounce = 0;
  for (int i = 0; i < 300; ++i) {
    const double vz_before = world.objectState(ball).velocity.z();
    world.step();
    const double vz = world.objectState(ball).velocity.z();
    if (vz_before < -3) fell = true;
    if (fell && vz_before < 0 && vz > 1.0) bounced = true;
    if (bounced)
      apex_after_bounce = std::max(apex_after_bounce, world.objectState(ball).position.z());
  }
  CHECK(bounced);
  // Restitution 0.6 returns about 0.36 of the drop height (1.9 m above contact).
  CHECK(apex_after_bounce > 0.1 + 0.2);
  CHECK(apex_after_bounce < 0.1 + 1.9 * 0.6);
  for (int i = 0; i < 3000; ++i) world.step();
  const sim::BodyState s = world.objectState(ball);
  CHECK(s.velocity.norm() < 0.01);
  CHECK(s.position.z() == Approx(0.1).margin(0.01));
  CHECK(s.position.x() > -4.0);  // it rolled forward before stopping
}

TEST_CASE("the same seed gives the same trajectory") {
  const sim::WorldSpec spec = sim::WorldSpec::defaultWorld();
  auto run = [&](std::uint64_t seed) {
    sim::World world(spec, seed);
    const int teacher = world.findAvatar("teacher");
    world.throwObject(teacher, "ball", Vector3d(1, 0.3, 0.6), 6.0, 1);
    const int dog = world.findAvatar("dog");
    world.goTo(dog, Vector3d(1, 0, 0), 0, 2);
    std::vector<std::uint64_t> hashes;
    for (int i = 0; i < 500; ++i) {
      world.step();
      if (i % 50 == 0) hashes.push_back(world.stateHash());
    }
    return hashes;
  };
  const auto a = run(7), b = run(7);
  CHECK(a == b);
  // A different world history must give a different hash (so the check can fail).
  sim::World moved(spec, 7);
  const auto reference = moved.stateHash();
  moved.step();
  CHECK(moved.stateHash() != reference);
}

TEST_CASE("a throw that clears the wall brings the object back into the room") {
  // 12 of 16 legal throws at 10 or 30 m/s, 45 degrees up, once left the world for good.
  sim::World world(test::roomWith(test::kBallAt(2, 0, 0.1), true), 1);
  const int teacher = world.findAvatar("teacher");
  const int ball = world.findObject("ball");
  for (double speed : {10.0, 30.0}) {
    REQUIRE(world.throwObject(teacher, "ball", Vector3d(1, 0, 1), speed, 1).accepted());
    world.takeEvents();
    for (int i = 0; i < 1000; ++i) world.step();  // 10 s
    const Vector3d p = world.objectState(ball).position;
    INFO("speed " << speed << ": ball at " << p.transpose());
    CHECK(std::abs(p.x()) < 5);
    CHECK(std::abs(p.y()) < 5);
    CHECK(p.z() > 0);
    const auto events = world.takeEvents();
    REQUIRE_FALSE(events.empty());
    CHECK(events.back().kind == sim::WorldEvent::Kind::kPlaced);
    CHECK(events.back().object == "ball");
  }
  CHECK(world.counters().strays_returned == 2);
}
