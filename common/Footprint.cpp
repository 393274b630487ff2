#include "common/Footprint.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace fetchworld {
namespace {

Eigen::Matrix2d rotation(double yaw) {
  return Eigen::Rotation2Dd(yaw).toRotationMatrix();
}

std::array<Eigen::Vector2d, 4> corners(const Footprint& f) {
  const Eigen::Matrix2d r = rotation(f.yaw);
  const Eigen::Vector2d x = r.col(0) * f.half.x(), y = r.col(1) * f.half.y();
  return {f.centre + x + y, f.centre + x - y, f.centre - x - y, f.centre - x + y};
}

// From p to the rectangle of f (its radius left out).
double toRectangle(const Footprint& f, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = rotation(-f.yaw) * (p - f.centre);
  return (local.cwiseAbs() - f.half).cwiseMax(0.0).norm();
}

// Separating axes: the rectangles overlap when no side's normal separates them.
bool overlap(const Footprint& a, const Footprint& b) {
  const auto ca = corners(a), cb = corners(b);
  for (const Footprint* f : {&a, &b}) {
    const Eigen::Matrix2d r = rotation(f->yaw);
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d axis = r.col(k);
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& c : ca)
        amin = std::min(amin, c.dot(axis)), amax = std::max(amax, c.dot(axis));
      for (const auto& c : cb)
        bmin = std::min(bmin, c.dot(axis)), bmax = std::max(bmax, c.dot(axis));
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

}  // namespace

Footprint Footprint::extendedForward(double ahead) const {
  if (ahead <= half.x()) return *this;
  Footprint f = *this;
  const double back = half.x();
  f.half.x() = (ahead + back) / 2;
  f.centre += rotation(yaw).col(0) * ((ahead - back) / 2);
  return f;
}

double footprintGap(const Footprint& a, const Footprint& b) {
  double d = 0.0;
  if (!overlap(a, b)) {
    // Two convex shapes apart are nearest at a corner of one of them.
    d = 1e300;
    for (const auto& c : corners(a)) d = std::min(d, toRectangle(b, c));
    for (const auto& c : corners(b)) d = std::min(d, toRectangle(a, c));
  }
  return std::max(0.0, d - a.radius - b.radius);
}

}  // namespace fetchworld
