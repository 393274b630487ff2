// Tests simserver/PerceptBuilder and Mesh: what polygon and object vision show.
#include <catch2/catch.hpp>

#include "TestWorlds.h"
#include "common/WireGeometry.h"
#include "simserver/world/Mesh.h"
#include "simserver/world/PerceptBuilder.h"

using namespace fetchworld;
using Eigen::Vector3d;

namespace {
// Polygons whose colour matches, i.e. those of one object.
int countColoured(const wire::Percept& p, float r, float g, float b) {
  int n = 0;
  for (const auto& poly : p.polygons()) {
    n += std::abs(poly.colour().r() - r) < 1e-3 && std::abs(poly.colour().g() - g) < 1e-3 &&
         std::abs(poly.colour().b() - b) < 1e-3;
  }
  return n;
}
}  // namespace

TEST_CASE("meshes are closed shapes with outward normals") {
  for (const sim::Mesh& mesh :
       {sim::boxMesh(Vector3d(1, 2, 3)), sim::cylinderMesh(0.5, 1, 8), sim::sphereMesh(0.5, 8)}) {
    REQUIRE(!mesh.empty());
    for (const auto& p : mesh) {
      Vector3d centre = Vector3d::Zero();
      for (const auto& c : p.corners) centre += c / static_cast<double>(p.corners.size());
      CHECK(p.normal.dot(centre) > 0);
      CHECK(p.corners.size() >= 3);
    }
  }
  CHECK(sim::boxMesh(Vector3d(1, 1, 1)).size() == 6);
  CHECK(sim::sphereMesh(1, 8).size() == 32);
}

TEST_CASE("polygon vision shows what is in front and in range, and no names") {
  sim::World world(test::roomWith(std::string(test::kBallAt(2, 0, 0.1)) + "," +
                                  R"({"name": "behind", "shape": "box", "size": [0.3,0.3,0.3],
                                      "colour": [0,0,1], "position": [-2, 0, 0.15]})"),
                   1);
  sim::PerceptBuilder builder(world);
  const int dog = world.findAvatar("dog");
  wire::Percept p;
  builder.addPolygonVision(dog, p);
  const int ball_polygons = countColoured(p, 0.9f, 0.1f, 0.1f);
  CHECK(ball_polygons > 8);               // the near half of the sphere
  CHECK(ball_polygons < 32);              // back faces are culled
  CHECK(countColoured(p, 0, 0, 1) == 0);  // behind the dog
  for (const auto& poly : p.polygons()) {
    // Packed (protocol 1.4): x y z of each corner, and no corner messages.
    CHECK(poly.corners_size() == 0);
    CHECK(poly.corner_xyz_size() % 3 == 0);
    CHECK(cornerCount(poly) >= 3);
  }
  CHECK(p.objects_size() == 0);  // polygon vision never names objects
  // The ball's polygons surround its true position.
  Vector3d sum = Vector3d::Zero();
  int corners = 0;
  for (const auto& poly : p.polygons()) {
    if (std::abs(poly.colour().r() - 0.9f) > 1e-3) continue;
    for (int k = 0; k < cornerCount(poly); ++k) {
      sum += corner(poly, k);
      ++corners;
    }
  }
  CHECK((sum / corners - Vector3d(2, 0, 0.1)).norm() < 0.1);

  // Turning around shows the box and hides the ball.
  world.turn(dog, 3.14159, 1);
  for (int i = 0; i < 200; ++i) world.step();
  wire::Percept q;
  builder.addPolygonVision(dog, q);
  CHECK(countColoured(q, 0.9f, 0.1f, 0.1f) == 0);
  CHECK(countColoured(q, 0, 0, 1) > 0);
}

TEST_CASE("an object behind another is occluded") {
  sim::World world(
      test::roomWith(std::string(test::kBallAt(3, 0, 0.1)) + "," +
                     R"({"name": "wall", "shape": "box", "size": [0.2, 2, 1], "colour": [0,1,0],
                           "mass": 100, "position": [1.5, 0, 0.5], "liftable": false})"),
      1);
  sim::PerceptBuilder builder(world);
  wire::Percept p;
  builder.addPolygonVision(world.findAvatar("dog"), p);
  CHECK(countColoured(p, 0, 1, 0) > 0);
  CHECK(countColoured(p, 0.9f, 0.1f, 0.1f) == 0);
}

TEST_CASE("object vision uses opaque ids for agents and names for teachers") {
  sim::World world(test::roomWith(test::kBallAt(2, 0, 0.1), true), 1);
  sim::PerceptBuilder builder(world);
  const int dog = world.findAvatar("dog");
  wire::Percept agent_view, teacher_view;
  builder.addObjectVision(dog, false, 99, agent_view);
  builder.addObjectVision(-1, true, 0, teacher_view);
  REQUIRE(agent_view.objects_size() == 1);
  CHECK(agent_view.objects(0).id() != "ball");
  CHECK(agent_view.objects(0).id() == sim::PerceptBuilder::opaqueId(99, 0));
  CHECK(sim::PerceptBuilder::opaqueId(99, 0) != sim::PerceptBuilder::opaqueId(100, 0));
  CHECK(agent_view.objects(0).shape() == "sphere");
  REQUIRE(teacher_view.objects_size() == 1);
  CHECK(teacher_view.objects(0).id() == "ball");
  builder.addAvatars(teacher_view);
  CHECK(teacher_view.avatars_size() == 2);
}

TEST_CASE("proprioception reports pose, hand and what is held") {
  sim::World world(test::roomWith(test::kBallAt(0.7, 0, 0.1)), 1);
  sim::PerceptBuilder builder(world);
  const int dog = world.findAvatar("dog");
  REQUIRE(world.lift(dog, Vector3d(0.7, 0, 0.1), 1).accepted());
  world.step();
  wire::Percept p;
  builder.addProprioception(dog, p);
  CHECK(p.self().holding());
  CHECK(p.self().position().x() == Approx(0).margin(0.05));
  CHECK(p.self().hand().x() > 0.4);
  CHECK(p.self().energy() == Approx(1.0).margin(0.01));
  // The held ball is still seen, in front of the eyes.
  builder.addPolygonVision(dog, p);
  CHECK(countColoured(p, 0.9f, 0.1f, 0.1f) > 0);
}

TEST_CASE("object vision shows agents the other avatars and who holds what, by opaque ids") {
  // An outside agent once had to cluster polygons to find the teacher, and
  // could not tell who held an object.
  sim::World world(test::roomWith(test::kBallAt(0.7, 0, 0.1), true), 1);
  sim::PerceptBuilder builder(world);
  const int dog = world.findAvatar("dog");
  const int teacher = world.findAvatar("teacher");
  REQUIRE(world.turn(dog, 3.14159, 1).accepted());
  for (int i = 0; i < 200; ++i) world.step();  // now facing the teacher, behind it
  wire::Percept agent_view;
  builder.addAvatars(dog, false, 99, agent_view);
  REQUIRE(agent_view.avatars_size() == 1);  // the teacher; itself it does not see
  const auto& seen = agent_view.avatars(0);
  CHECK(seen.name().empty());
  CHECK(seen.id() == sim::PerceptBuilder::opaqueAvatarId(99, teacher));
  CHECK(seen.id() != sim::PerceptBuilder::opaqueId(99, teacher));
  CHECK(seen.role() == wire::ROLE_TEACHER);

  REQUIRE(world.turn(dog, -3.14159, 2).accepted());
  for (int i = 0; i < 200; ++i) world.step();
  REQUIRE(world.lift(dog, world.objectState(0).position, 3).accepted());
  world.step();
  wire::Percept mine, theirs;
  builder.addObjectVision(dog, false, 99, mine);
  builder.addProprioception(dog, mine, true, false, 99);
  REQUIRE(mine.objects_size() == 1);
  CHECK(mine.objects(0).held_by() == sim::PerceptBuilder::opaqueAvatarId(99, dog));
  CHECK(mine.self().holding_id() == sim::PerceptBuilder::opaqueId(99, 0));
  builder.addObjectVision(-1, true, 0, theirs);
  builder.addAvatars(theirs);
  CHECK(theirs.objects(0).held_by() == "dog");
  bool dog_holds_ball = false;
  for (const auto& a : theirs.avatars()) {
    dog_holds_ball =
        dog_holds_ball || (a.name() == "dog" && a.id() == "dog" && a.holding() == "ball");
  }
  CHECK(dog_holds_ball);
}
