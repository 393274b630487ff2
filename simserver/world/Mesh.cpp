#include "simserver/world/Mesh.h"

#include <cmath>

namespace fetchworld::sim {
namespace {
constexpr double kPi = 3.14159265358979323846;

MeshPolygon polygon(std::vector<Eigen::Vector3d> corners) {
  const Eigen::Vector3d n = (corners[1] - corners[0]).cross(corners[2] - corners[0]).normalized();
  return {std::move(corners), n};
}
}  // namespace

Mesh boxMesh(const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = size / 2;
  auto c = [&](double sx, double sy, double sz) {
    return Eigen::Vector3d(sx * h.x(), sy * h.y(), sz * h.z());
  };
  return {
      polygon({c(1, -1, -1), c(1, 1, -1), c(1, 1, 1), c(1, -1, 1)}),      // +x
      polygon({c(-1, 1, -1), c(-1, -1, -1), c(-1, -1, 1), c(-1, 1, 1)}),  // -x
      polygon({c(1, 1, -1), c(-1, 1, -1), c(-1, 1, 1), c(1, 1, 1)}),      // +y
      polygon({c(-1, -1, -1), c(1, -1, -1), c(1, -1, 1), c(-1, -1, 1)}),  // -y
      polygon({c(-1, -1, 1), c(1, -1, 1), c(1, 1, 1), c(-1, 1, 1)}),      // +z
      polygon({c(-1, 1, -1), c(1, 1, -1), c(1, -1, -1), c(-1, -1, -1)}),  // -z
  };
}

Mesh cylinderMesh(double radius, double length, int segments) {
  Mesh mesh;
  const double hz = length / 2;
  auto rim = [&](int i, double z) {
    const double a = 2 * kPi * i / segments;
    return Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), z);
  };
  std::vector<Eigen::Vector3d> top, bottom;
  for (int i = 0; i < segments; ++i) {
    mesh.push_back(polygon({rim(i, -hz), rim(i + 1, -hz), rim(i + 1, hz), rim(i, hz)}));
    top.push_back(rim(i, hz));
    bottom.push_back(rim(segments - i, -hz));
  }
  mesh.push_back(polygon(top));
  mesh.push_back(polygon(bottom));
  return mesh;
}

Mesh sphereMesh(double radius, int segments) {
  Mesh mesh;
  const int bands = std::max(2, segments / 2);
  auto at = [&](int meridian, int band) {
    const double theta = kPi * band / bands;  // from the north pole
    const double phi = 2 * kPi * meridian / segments;
    return Eigen::Vector3d(radius * std::sin(theta) * std::cos(phi),
                           radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta));
  };
  for (int b = 0; b < bands; ++b) {
    for (int m = 0; m < segments; ++m) {
      if (b == 0) {
        mesh.push_back(polygon({at(m, 0), at(m, 1), at(m + 1, 1)}));
      } else if (b == bands - 1) {
        mesh.push_back(polygon({at(m, b), at(m, b + 1), at(m + 1, b)}));
      } else {
        mesh.push_back(polygon({at(m, b), at(m, b + 1), at(m + 1, b + 1), at(m + 1, b)}));
      }
    }
  }
  // polygon() takes the normal from the first corners; re-point each outward
  // so that the poles' degenerate corners cannot flip it.
  for (auto& p : mesh) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& c : p.corners) centre += c;
    p.normal = centre.normalized();
  }
  return mesh;
}

Mesh meshFor(const ObjectSpec& object, int sphere_segments) {
  switch (object.shape) {
    case Shape::kSphere:
      return sphereMesh(object.radius, sphere_segments);
    case Shape::kCylinder:
      return cylinderMesh(object.radius, object.length, sphere_segments);
    case Shape::kBox:
      return boxMesh(object.box_size);
  }
  return {};
}

}  // namespace fetchworld::sim
