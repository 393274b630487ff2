#pragma once
// The polygons that polygon vision shows of each shape, in the body frame.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "simserver/world/WorldSpec.h"

namespace fetchworld::sim {

struct MeshPolygon {
  std::vector<Eigen::Vector3d> corners;  // counter-clockwise seen from outside
  Eigen::Vector3d normal;                // outward
};

using Mesh = std::vector<MeshPolygon>;

Mesh boxMesh(const Eigen::Vector3d& size);
Mesh cylinderMesh(double radius, double length, int segments);
// A UV sphere: `segments` meridians and segments / 2 bands.
Mesh sphereMesh(double radius, int segments);
Mesh meshFor(const ObjectSpec& object, int sphere_segments);

}  // namespace fetchworld::sim
