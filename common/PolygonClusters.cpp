#include "common/PolygonClusters.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <numeric>
#include <unordered_map>

#include "common/WireGeometry.h"

namespace fetchworld {
namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

// Corners of adjacent polygons are computed from the same mesh vertex, so they
// agree to far below a millimetre: a corner's key is its position to 0.1 mm
// and its colour to 1/1000, packed for hashing.
struct CornerKey {
  long x, y, z;
  int colour;
  bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
  std::size_t operator()(const CornerKey& k) const {
    std::size_t h = static_cast<std::size_t>(k.x) * 0x9e3779b97f4a7c15ull;
    h ^= static_cast<std::size_t>(k.y) * 0xc2b2ae3d27d4eb4full + (h << 6);
    h ^= static_cast<std::size_t>(k.z) * 0x165667b19e3779f9ull + (h >> 2);
    return h ^ static_cast<std::size_t>(k.colour);
  }
};
CornerKey cornerKey(const wire::Vec3& c, const wire::Colour& k) {
  auto q = [](double v) { return std::lround(v * 1e4); };
  auto qc = [](float v) { return static_cast<int>(std::lround(v * 1000)); };
  return {q(c.x()), q(c.y()), q(c.z()), (qc(k.r()) * 1024 + qc(k.g())) * 1024 + qc(k.b())};
}

}  // namespace

std::vector<PolygonCluster> clusterPolygons(const wire::Percept& percept) {
  const int n = percept.polygons_size();
  UnionFind sets(n);
  std::unordered_map<CornerKey, int, CornerKeyHash> first_with_corner;
  first_with_corner.reserve(static_cast<std::size_t>(n) * 3);
  for (int i = 0; i < n; ++i) {
    const auto& poly = percept.polygons(i);
    for (const auto& c : poly.corners()) {
      auto [it, inserted] = first_with_corner.emplace(cornerKey(c, poly.colour()), i);
      if (!inserted) sets.join(i, it->second);
    }
  }
  // Each distinct corner once per cluster: the map's entries are exactly that.
  std::unordered_map<int, std::size_t> index_of_root;
  std::vector<PolygonCluster> out;
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> corner_counts;
  auto clusterOf = [&](int polygon) -> std::size_t {
    const int root = sets.find(polygon);
    auto [it, inserted] = index_of_root.emplace(root, out.size());
    if (inserted) {
      PolygonCluster c;
      const auto& k = percept.polygons(polygon).colour();
      c.colour = {k.r(), k.g(), k.b()};
      c.min = Eigen::Vector3d::Constant(1e300);
      c.max = Eigen::Vector3d::Constant(-1e300);
      out.push_back(c);
      sums.push_back(Eigen::Vector3d::Zero());
      corner_counts.push_back(0);
    }
    return it->second;
  };
  for (int i = 0; i < n; ++i) {
    const auto& poly = percept.polygons(i);
    PolygonCluster& c = out[clusterOf(i)];
    ++c.polygons;
    // Area of the (planar, convex) polygon as a fan of triangles.
    double area = 0;
    for (int k = 2; k < poly.corners_size(); ++k) {
      const Eigen::Vector3d a = toEigen(poly.corners(0));
      const Eigen::Vector3d u = toEigen(poly.corners(k - 1)) - a;
      const Eigen::Vector3d v = toEigen(poly.corners(k)) - a;
      area += 0.5 * u.cross(v).norm();
    }
    c.area += area;
    c.largest_area = std::max(c.largest_area, area);
  }
  for (const auto& [key, polygon] : first_with_corner) {
    const std::size_t ci = clusterOf(polygon);
    const Eigen::Vector3d p(key.x * 1e-4, key.y * 1e-4, key.z * 1e-4);
    sums[ci] += p;
    ++corner_counts[ci];
    out[ci].min = out[ci].min.cwiseMin(p);
    out[ci].max = out[ci].max.cwiseMax(p);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].centroid = sums[i] / static_cast<double>(std::max(1, corner_counts[i]));
  }
  return out;
}

const PolygonCluster* findByColour(const std::vector<PolygonCluster>& clusters,
                                   const Eigen::Vector3f& colour, const Eigen::Vector3d& from,
                                   float tolerance) {
  const PolygonCluster* best = nullptr;
  double best_distance = 1e300;
  for (const auto& c : clusters) {
    if ((c.colour - colour).cwiseAbs().maxCoeff() > tolerance) continue;
    const double d = (c.centroid - from).norm();
    if (d < best_distance) {
      best_distance = d;
      best = &c;
    }
  }
  return best;
}

}  // namespace fetchworld
