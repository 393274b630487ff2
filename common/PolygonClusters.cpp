#include "common/PolygonClusters.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Geometry>
#include <numeric>

#include "common/WireGeometry.h"

namespace fetchworld {
namespace {

// Corners of adjacent polygons are computed from the same mesh vertex, so they
// agree to far below a millimetre: a corner's key is its position to 0.1 mm
// (within +-200 km; farther ones are clamped) and its colour to 1/1000.
struct CornerKey {
  std::int32_t x, y, z;
  std::int32_t colour;
  bool operator==(const CornerKey&) const = default;
};
std::size_t hashOf(const CornerKey& k) {
  std::size_t h = static_cast<std::uint32_t>(k.x) * 0x9e3779b97f4a7c15ull;
  h ^= static_cast<std::uint32_t>(k.y) * 0xc2b2ae3d27d4eb4full + (h << 6);
  h ^= static_cast<std::uint32_t>(k.z) * 0x165667b19e3779f9ull + (h >> 2);
  h ^= static_cast<std::uint32_t>(k.colour);
  // Mixed once more: linear probing wants every bit of the hash to vary.
  h = (h ^ (h >> 31)) * 0xbf58476d1ce4e5b9ull;
  return h ^ (h >> 29);
}
// std::lround's rounding (halves away from zero), inline: a frame has tens of
// thousands of corners, and the library call was a fifth of the clustering.
std::int32_t quantize(double v) {
  constexpr double kLimit = 2.0e9;
  v = std::clamp(v, -kLimit, kLimit);
  return static_cast<std::int32_t>(v >= 0 ? v + 0.5 : v - 0.5);
}
std::int32_t colourKey(const wire::Colour& k) {
  auto qc = [](float v) { return quantize(static_cast<double>(v) * 1000) & 1023; };
  return (qc(k.r()) * 1024 + qc(k.g())) * 1024 + qc(k.b());
}
CornerKey cornerKey(const Eigen::Vector3d& c, std::int32_t colour) {
  return {quantize(c.x() * 1e4), quantize(c.y() * 1e4), quantize(c.z() * 1e4), colour};
}

// The distinct corners of a frame, each with the first polygon that has it,
// in the order first seen: an open-addressing table (linear probing) of
// indices into them. Its memory is kept from frame to frame and the table is
// small (4 bytes a slot): a frame of 1,000 objects has some 30,000 corners,
// and a table that does not stay in the cache costs a miss per corner.
class CornerTable {
 public:
  void reset(std::size_t corners) {
    std::size_t size = 16;
    while (size < corners * 2) size *= 2;
    slots_.assign(size, -1);
    mask_ = size - 1;
    keys_.clear();
    polygons_.clear();
  }
  // The first polygon with this corner; `polygon` when it is the first.
  int insert(const CornerKey& key, int polygon) {
    for (std::size_t i = hashOf(key) & mask_;; i = (i + 1) & mask_) {
      const int slot = slots_[i];
      if (slot < 0) {
        slots_[i] = static_cast<int>(keys_.size());
        keys_.push_back(key);
        polygons_.push_back(polygon);
        return polygon;
      }
      // A corner seen again is most often one of the last few polygons': in cache.
      if (keys_[static_cast<std::size_t>(slot)] == key) {
        return polygons_[static_cast<std::size_t>(slot)];
      }
    }
  }
  const std::vector<CornerKey>& keys() const { return keys_; }
  const std::vector<int>& polygons() const { return polygons_; }

 private:
  std::vector<int> slots_;
  std::size_t mask_ = 0;
  std::vector<CornerKey> keys_;
  std::vector<int> polygons_;
};

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

struct PolygonClusterer::Impl {
  CornerTable table;
  std::vector<int> parent;  // union-find over the polygons
  std::vector<int> index_of_root;
  std::vector<PolygonCluster> out;
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> corner_counts;
  std::vector<double> areas;  // of each polygon
};

PolygonClusterer::PolygonClusterer() : impl_(std::make_unique<Impl>()) {}
PolygonClusterer::~PolygonClusterer() = default;

const std::vector<PolygonCluster>& PolygonClusterer::cluster(const wire::Percept& percept) {
  Impl& m = *impl_;
  const int n = percept.polygons_size();
  m.parent.resize(static_cast<std::size_t>(n));
  std::iota(m.parent.begin(), m.parent.end(), 0);
  std::size_t corners = 0;
  for (const auto& poly : percept.polygons())
    corners += static_cast<std::size_t>(cornerCount(poly));
  m.table.reset(corners);
  // One pass over the frame's corners: the table, and each polygon's area as
  // a fan of triangles.
  m.areas.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto& poly = percept.polygons(i);
    const std::int32_t colour = colourKey(poly.colour());
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), previous = Eigen::Vector3d::Zero();
    double area = 0;
    for (int k = 0, count = cornerCount(poly); k < count; ++k) {
      const Eigen::Vector3d p = corner(poly, k);
      const int first = m.table.insert(cornerKey(p, colour), i);
      if (first != i) m.parent[findRoot(m.parent, i)] = findRoot(m.parent, first);
      if (k == 0) a = p;
      if (k >= 2) area += 0.5 * (previous - a).cross(p - a).norm();
      previous = p;
    }
    m.areas[static_cast<std::size_t>(i)] = area;
  }
  m.index_of_root.assign(static_cast<std::size_t>(n), -1);
  m.out.clear();
  m.sums.clear();
  m.corner_counts.clear();
  auto clusterOf = [&](int polygon) -> std::size_t {
    const int root = findRoot(m.parent, polygon);
    int& index = m.index_of_root[static_cast<std::size_t>(root)];
    if (index < 0) {
      index = static_cast<int>(m.out.size());
      PolygonCluster c;
      const auto& k = percept.polygons(polygon).colour();
      c.colour = {k.r(), k.g(), k.b()};
      c.min = Eigen::Vector3d::Constant(1e300);
      c.max = Eigen::Vector3d::Constant(-1e300);
      m.out.push_back(c);
      m.sums.push_back(Eigen::Vector3d::Zero());
      m.corner_counts.push_back(0);
    }
    return static_cast<std::size_t>(index);
  };
  for (int i = 0; i < n; ++i) {
    PolygonCluster& c = m.out[clusterOf(i)];
    ++c.polygons;
    const double area = m.areas[static_cast<std::size_t>(i)];
    c.area += area;
    c.largest_area = std::max(c.largest_area, area);
  }
  // Each distinct corner once per cluster: the table's entries are exactly that.
  for (std::size_t e = 0; e < m.table.keys().size(); ++e) {
    const CornerKey& key = m.table.keys()[e];
    const std::size_t ci = clusterOf(m.table.polygons()[e]);
    const Eigen::Vector3d p(key.x * 1e-4, key.y * 1e-4, key.z * 1e-4);
    m.sums[ci] += p;
    ++m.corner_counts[ci];
    m.out[ci].min = m.out[ci].min.cwiseMin(p);
    m.out[ci].max = m.out[ci].max.cwiseMax(p);
  }
  for (std::size_t i = 0; i < m.out.size(); ++i) {
    m.out[i].centroid = m.sums[i] / static_cast<double>(std::max(1, m.corner_counts[i]));
  }
  return m.out;
}

std::vector<PolygonCluster> clusterPolygons(const wire::Percept& percept) {
  PolygonClusterer clusterer;
  return clusterer.cluster(percept);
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
