// Tests common/Footprint: gaps between bodies on the floor.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/Footprint.h"

using fetchworld::Footprint;
using fetchworld::footprintGap;

TEST_CASE("the gap between footprints: rectangles, circles, points, turned or not") {
  const Footprint a = Footprint::box({0, 0}, 0.0, 0.8, 0.35);
  // Nose to nose: 0.8 m apart centre to centre, and touching.
  CHECK(footprintGap(a, Footprint::box({0.8, 0}, 0.0, 0.8, 0.35)) == Approx(0.0).margin(1e-12));
  CHECK(footprintGap(a, Footprint::box({1.0, 0}, 0.0, 0.8, 0.35)) == Approx(0.2));
  // Side by side, and corner to corner.
  CHECK(footprintGap(a, Footprint::box({0, 0.55}, 0.0, 0.8, 0.35)) == Approx(0.2));
  CHECK(footprintGap(a, Footprint::point({0.7, 0.475})) == Approx(std::hypot(0.3, 0.3)));
  // Turned a quarter: the other's long side now faces along y.
  CHECK(footprintGap(a, Footprint::box({0, 1.0}, 1.5707963267948966, 0.8, 0.35)) ==
        Approx(1.0 - 0.175 - 0.4));
  // A circle is its radius off; overlapping bodies, or a cross, have no gap.
  CHECK(footprintGap(a, Footprint::circle({0.7, 0}, 0.1)) == Approx(0.2));
  CHECK(footprintGap(a, Footprint::circle({0.2, 0}, 0.1)) == 0.0);
  CHECK(footprintGap(Footprint::box({0, 0}, 0.0, 2, 0.1), Footprint::box({0, 0}, 1.0, 2, 0.1)) ==
        0.0);
  CHECK(footprintGap(Footprint::point({0, 0}), Footprint::point({3, 4})) == Approx(5.0));
}

TEST_CASE("carrying extends a footprint forward, along its yaw") {
  const Footprint dog = Footprint::box({0, 0}, 1.5707963267948966, 0.8, 0.35);  // facing +y
  const Footprint carrying = dog.extendedForward(0.65);
  CHECK(footprintGap(carrying, Footprint::point({0, 0.75})) == Approx(0.1));
  CHECK(footprintGap(carrying, Footprint::point({0, -0.5})) == Approx(0.1));  // the back stays
  CHECK(footprintGap(dog.extendedForward(0.2), Footprint::point({0, 0.5})) == Approx(0.1));
}
