#include "common/PolygonClusters.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <map>
#include <numeric>
#include <tuple>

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
// agree to far below a millimetre.
std::tuple<long, long, long, int, int, int> cornerKey(const wire::Vec3& c, const wire::Colour& k) {
  auto q = [](double v) { return std::lround(v * 1e4); };
  auto qc = [](float v) { return static_cast<int>(std::lround(v * 1000)); };
  return {q(c.x()), q(c.y()), q(c.z()), qc(k.r()), qc(k.g()), qc(k.b())};
}

}  // namespace

std::vector<PolygonCluster> clusterPolygons(const wire::Percept& percept) {
  const int n = percept.polygons_size();
  UnionFind sets(n);
  std::map<std::tuple<long, long, long, int, int, int>, int> first_with_corner;
  for (int i = 0; i < n; ++i) {
    const auto& poly = percept.polygons(i);
    for (const auto& c : poly.corners()) {
      auto [it, inserted] = first_with_corner.emplace(cornerKey(c, poly.colour()), i);
      if (!inserted) sets.join(i, it->second);
    }
  }
  std::map<int, PolygonCluster> by_root;
  std::map<int, std::map<std::tuple<long, long, long, int, int, int>, Eigen::Vector3d>> corners;
  for (int i = 0; i < n; ++i) {
    const auto& poly = percept.polygons(i);
    PolygonCluster& c = by_root[sets.find(i)];
    c.colour = {poly.colour().r(), poly.colour().g(), poly.colour().b()};
    ++c.polygons;
    // Area of the (planar, convex) polygon as a fan of triangles.
    double area = 0;
    for (int k = 2; k < poly.corners_size(); ++k) {
      const auto& a = poly.corners(0);
      const auto& b = poly.corners(k - 1);
      const auto& d = poly.corners(k);
      const Eigen::Vector3d u(b.x() - a.x(), b.y() - a.y(), b.z() - a.z());
      const Eigen::Vector3d v(d.x() - a.x(), d.y() - a.y(), d.z() - a.z());
      area += 0.5 * u.cross(v).norm();
    }
    c.area += area;
    c.largest_area = std::max(c.largest_area, area);
    for (const auto& k : poly.corners()) {
      corners[sets.find(i)][cornerKey(k, poly.colour())] = {k.x(), k.y(), k.z()};
    }
  }
  std::vector<PolygonCluster> out;
  for (auto& [root, c] : by_root) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    c.min = Eigen::Vector3d::Constant(1e300);
    c.max = Eigen::Vector3d::Constant(-1e300);
    for (const auto& [key, p] : corners[root]) {
      sum += p;
      c.min = c.min.cwiseMin(p);
      c.max = c.max.cwiseMax(p);
    }
    c.centroid = sum / static_cast<double>(corners[root].size());
    out.push_back(c);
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
