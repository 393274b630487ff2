#pragma once
// Innate object prototypes, read from a data file: ranges of shape features
// (roundness, facets, size, height) and optionally a colour, each naming a
// kind, with the kind's properties (round, liftable, ...): what kinds share,
// by which evidence about one kind counts for another (KindAbstraction).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace fetchworld::agent {

// What polygon vision shows of one cluster.
struct ShapeFeatures {
  double roundness = 0;  // 1 - largest polygon area / visible area
  int facets = 0;        // visible polygons
  double size = 0;       // largest extent of the visible corners
  double height = 0;     // vertical extent of the visible corners
  Eigen::Vector3f colour = Eigen::Vector3f::Zero();
};

struct Range {
  double low = -1e300, high = 1e300;
  bool contains(double v) const { return v >= low && v <= high; }
};

struct Prototype {
  std::string kind;
  Range roundness, facets, size, height;
  std::optional<Eigen::Vector3f> colour;
  float colour_tolerance = 0.15f;
  std::vector<std::string> properties;

  bool matches(const ShapeFeatures& f) const;
};

struct PrototypeSet {
  double environment_size = 3.0;  // larger clusters are the room, not objects
  std::vector<Prototype> prototypes;

  // The kind of the first matching prototype, or "" when none matches.
  std::string classify(const ShapeFeatures& f) const;
  std::vector<std::string> kinds() const;

  // Throws ConfigError naming the file and field.
  static PrototypeSet load(const std::string& path);
  static PrototypeSet parse(const std::string& json_text, const std::string& source);
};

class AtomSpace;
// What each kind is: InheritanceLink(kind, property) <1, 0.9> for each
// prototype's properties, the knowledge by which kinds are alike.
void addKindProperties(AtomSpace& space, const PrototypeSet& prototypes);

}  // namespace fetchworld::agent
