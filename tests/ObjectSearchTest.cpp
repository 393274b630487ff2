#include <catch2/catch.hpp>

#include "agent/perception/ObjectSearch.h"

using namespace fetchworld::agent;

namespace {

PerceivedObject object(int id, const std::string& name, double x, double y, double size) {
  PerceivedObject o;
  o.id = id;
  o.name = name;
  o.position = Eigen::Vector3d(x, y, size / 2);
  o.features.size = size;
  return o;
}

Eigen::Vector2d flat(const Eigen::Vector3d& v) {
  return v.head<2>();
}

}  // namespace

TEST_CASE(
    "a missing object is looked for behind what is near where it was, nearest first, "
    "not all over the room",
    "[search]") {
  PerceivedObject ball = object(1, "ball-1", 0, 0, 0.2);
  ball.seen_from = Eigen::Vector3d(-3, 0, 0.25);
  const std::vector<PerceivedObject> known = {
      ball,
      object(2, "pebble-1", 0.2, 0, 0.1),  // smaller than the ball: hides nothing
      object(3, "crate-1", 1, 0, 0.6),
      object(4, "crate-2", 0, -2.2, 0.6),
      object(5, "person-1", -1, 1.5, 1.8),
      object(6, "crate-3", 4, 0, 0.6),  // too far from where the ball was
  };
  ObjectSearch search;
  const Eigen::Vector3d here(0, 0, 0.25);
  REQUIRE_FALSE(search.searching("ball-1"));

  // Behind crate-1, as seen from where the ball was seen last: the way
  // straight there is through the crate, so first to its side.
  auto p = search.next(ball, known, nullptr, here);
  REQUIRE(p);
  CHECK(search.searching("ball-1"));
  CHECK(p->x() == Approx(1));
  CHECK(std::abs(p->y()) == Approx(0.3 + 0.8));
  CHECK(p->z() == Approx(0.1));  // at the object's height
  const Eigen::Vector3d side = *p;
  p = search.next(ball, known, nullptr, side);
  REQUIRE(p);
  // Beyond its far face, a whole size from the centre seen (which lies on
  // the near side when only the near faces are in view).
  CHECK(flat(*p).isApprox(Eigen::Vector2d(1 + 0.6 + 0.1 + 0.15, 0)));
  // Then round to its other side.
  p = search.next(ball, known, nullptr, *p);
  REQUIRE(p);
  CHECK(flat(*p).isApprox(Eigen::Vector2d(1, -side.y())));

  // Then the teacher (1.8 m from where the ball was), then crate-2 (2.2 m).
  p = search.next(ball, known, nullptr, *p);
  REQUIRE(p);
  CHECK(search.hider() == "person-1");
  while (p && search.hider() == "person-1") p = search.next(ball, known, nullptr, *p);
  REQUIRE(p);
  CHECK(search.hider() == "crate-2");
  CHECK((flat(*p) - Eigen::Vector2d(0, -2.2)).norm() < 1.2);
  while (p) {
    CHECK(search.hider() == "crate-2");
    p = search.next(ball, known, nullptr, *p);
  }
  // Nowhere left to look: the search is over, and a new one starts afresh.
  CHECK_FALSE(search.searching("ball-1"));
  p = search.next(ball, known, nullptr, here);
  REQUIRE(p);
  CHECK(p->x() == Approx(1));
}

TEST_CASE("a hiding place already on the way is gone to straight, the object in hand hides nothing",
          "[search]") {
  PerceivedObject ball = object(1, "ball-1", 0, 0, 0.2);
  ball.seen_from = Eigen::Vector3d(-3, 0, 0.25);
  std::vector<PerceivedObject> known = {ball, object(2, "crate-1", 1, 0, 0.6),
                                        object(3, "crate-2", 0, -2, 0.6)};
  ObjectSearch search;
  // From beyond crate-1, its far side is not behind it.
  auto p = search.next(ball, known, &known[2], Eigen::Vector3d(3, -2, 0.25));
  REQUIRE(p);
  CHECK(flat(*p).isApprox(Eigen::Vector2d(1.85, 0)));
  p = search.next(ball, known, &known[2], *p);
  REQUIRE(p);
  CHECK(p->x() == Approx(1));
  CHECK(std::abs(p->y()) == Approx(1.1));
  // crate-2 is in hand (a test of the rule, not of physics): nothing is left.
  CHECK_FALSE(search.next(ball, known, &known[2], *p));
  CHECK_FALSE(search.searching("ball-1"));
}
