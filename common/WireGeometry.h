#pragma once
// The one conversion between the wire's Vec3 and Eigen vectors.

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

}  // namespace fetchworld
