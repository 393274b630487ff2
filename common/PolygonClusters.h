#pragma once
// The first step of object recognition from polygon vision: polygons of one
// colour that share a corner belong to one body. Used by the agent's
// recognizer and by the scripted clients.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "fetchworld.pb.h"

namespace fetchworld {

struct PolygonCluster {
  Eigen::Vector3f colour = Eigen::Vector3f::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // mean of the distinct corners
  Eigen::Vector3d min = Eigen::Vector3d::Zero();       // bounding box of the corners
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  int polygons = 0;
  double area = 0;          // total area of the visible polygons
  double largest_area = 0;  // of the largest one
};

// Clusters frame after frame, keeping its working memory between frames: a
// frame of 1,000 objects has some 30,000 corners, and fresh tables each frame
// cost more in page faults than the clustering itself.
class PolygonClusterer {
 public:
  PolygonClusterer();
  ~PolygonClusterer();
  PolygonClusterer(const PolygonClusterer&) = delete;
  PolygonClusterer& operator=(const PolygonClusterer&) = delete;

  // This frame's clusters; valid until the next call.
  const std::vector<PolygonCluster>& cluster(const wire::Percept& percept);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One frame's clusters, with a clusterer of its own.
std::vector<PolygonCluster> clusterPolygons(const wire::Percept& percept);

// The cluster nearest `from` whose colour is within `tolerance` of `colour`
// (per component), or nullptr.
const PolygonCluster* findByColour(const std::vector<PolygonCluster>& clusters,
                                   const Eigen::Vector3f& colour, const Eigen::Vector3d& from,
                                   float tolerance = 0.02f);

}  // namespace fetchworld
