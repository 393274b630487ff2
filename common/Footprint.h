#pragma once
// What a body covers of the floor: a rectangle turned by a yaw, grown by a
// radius (a circle is a rectangle of no size grown by its radius; a point is
// neither). How near two bodies are is the gap between their footprints:
// two 0.8 m long avatars nose to nose are 0.8 m apart centre to centre, and
// touching.

#include <Eigen/Core>

namespace fetchworld {

struct Footprint {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  Eigen::Vector2d half = Eigen::Vector2d::Zero();  // half the rectangle's sides
  double radius = 0.0;

  static Footprint point(const Eigen::Vector2d& at) { return {at, 0.0, {0, 0}, 0.0}; }
  static Footprint circle(const Eigen::Vector2d& at, double r) { return {at, 0.0, {0, 0}, r}; }
  static Footprint box(const Eigen::Vector2d& at, double yaw, double length, double width) {
    return {at, yaw, {length / 2, width / 2}, 0.0};
  }
  // This box with its front (along the yaw) at least `ahead` from the centre:
  // an avatar with what it carries before it.
  Footprint extendedForward(double ahead) const;
};

// The distance between the closest points of a and b on the floor; 0 when
// they overlap.
double footprintGap(const Footprint& a, const Footprint& b);

}  // namespace fetchworld
