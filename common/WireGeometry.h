#pragma once
// The one conversion between the wire's Vec3 and Eigen vectors, and a
// polygon's corners in either of the wire's forms.

#include <Eigen/Core>

#include "fetchworld.pb.h"

namespace fetchworld {

inline Eigen::Vector3d toEigen(const wire::Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

inline void setVec3(wire::Vec3* out, const Eigen::Vector3d& v) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

// Packed (protocol 1.4, corner_xyz) or, from an older percept, as messages.
inline int cornerCount(const wire::Polygon& p) {
  return p.corner_xyz_size() > 0 ? p.corner_xyz_size() / 3 : p.corners_size();
}
inline Eigen::Vector3d corner(const wire::Polygon& p, int k) {
  if (p.corner_xyz_size() > 0) {
    const float* xyz = p.corner_xyz().data() + 3 * k;
    return {xyz[0], xyz[1], xyz[2]};
  }
  return toEigen(p.corners(k));
}

}  // namespace fetchworld
