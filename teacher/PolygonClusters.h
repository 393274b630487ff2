#pragma once
// A plain clustering of polygon vision: polygons of one colour that share a
// corner belong to one body. Enough for scripted clients and tests; the
// agent's own object recognition is its own business.

#include <vector>

#include <Eigen/Core>

#include "fetchworld.pb.h"

namespace fetchworld::teacher {

struct PolygonCluster {
  Eigen::Vector3f colour;
  Eigen::Vector3d centroid;  // mean of the distinct corners
  Eigen::Vector3d min, max;  // bounding box of the corners
  int polygons = 0;
};

std::vector<PolygonCluster> clusterPolygons(const wire::Percept& percept);

// The cluster nearest `from` whose colour is within `tolerance` of `colour`
// (per component), or nullptr.
const PolygonCluster* findByColour(const std::vector<PolygonCluster>& clusters,
                                   const Eigen::Vector3f& colour, const Eigen::Vector3d& from,
                                   float tolerance = 0.02f);

}  // namespace fetchworld::teacher
