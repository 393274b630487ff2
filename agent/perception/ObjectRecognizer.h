#pragma once
// Object recognition from polygon vision (section 3.1 of the paper): each
// frame's polygons are clustered into bodies, described by shape features,
// classified by the innate prototypes, and matched to persistent objects, so
// that a thrown, bouncing ball stays one object and an object out of sight
// for a while keeps its identity when it comes back (object permanence).

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agent/perception/Prototypes.h"
#include "common/PolygonClusters.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

struct RecognizerOptions {
  double match_distance = 0.4;         // m, plus the distance the object's speed covers: preferred
  double reacquire_distance = 3.0;     // m, the most an object may move between sightings
  double permanence_seconds = 3600.0;  // how long an unseen object is remembered
  float colour_tolerance = 0.08f;      // per component, to be the same object
  // m added to the distance of a pairing of an object with a view of another
  // kind: two objects of one colour passing each other keep their own names.
  double kind_mismatch_distance = 0.3;
};

struct PerceivedObject {
  int id = 0;
  std::string name;  // "<kind>-<n>", the ConceptNode name
  std::string kind;  // the kind with the most evidence
  // The kinds its views were classified as, each with the facets of those
  // views: a partial view may look like another kind, and is outweighed.
  std::vector<std::pair<std::string, double>> kind_evidence;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  ShapeFeatures features;
  double first_seen = 0;
  double last_seen = 0;
  Eigen::Vector3d seen_from = Eigen::Vector3d::Zero();  // where the agent was at the last sighting
  bool visible = false;                                 // seen in the latest frame
  int frames_seen = 0;
  // The latest view of it (polygons, extent): where another part comes into
  // view, its centre shifts though it does not move.
  int view_facets = 0;
  Eigen::Vector3d view_extent = Eigen::Vector3d::Zero();
  // Half the largest extent on the floor of any view: its footprint, as a circle.
  double radius = 0;
};

class ObjectRecognizer {
 public:
  explicit ObjectRecognizer(PrototypeSet prototypes, RecognizerOptions options = {});

  // Names a new object is not to be given: those of objects known from
  // before (a loaded AtomSpace), which this one is not known to be.
  void setNameTaken(std::function<bool(const std::string&)> taken) { taken_ = std::move(taken); }

  // Updates the objects from one percept frame.
  void update(const wire::Percept& percept);

  // Every remembered object, visible or not.
  const std::vector<PerceivedObject>& objects() const { return objects_; }
  std::vector<const PerceivedObject*> visible() const;
  const PerceivedObject* find(const std::string& name) const;
  // Whether two objects look the same: of one colour, within the tolerance
  // by which an object is told from another, and of one kind.
  bool lookAlike(const PerceivedObject& a, const PerceivedObject& b) const;
  // How much of an object's evidence is for `kind` (0 to 1).
  static double kindShare(const PerceivedObject& o, const std::string& kind);
  // The object carried at the avatar's hand, when proprioception says it holds one.
  const PerceivedObject* held() const { return held_ >= 0 ? &objects_[held_] : nullptr; }

 private:
  // One object as one frame shows it: a cluster of polygons.
  struct Observation {
    Eigen::Vector3d position;
    ShapeFeatures features;
    std::string kind;
    Eigen::Vector3d extent;
  };
  bool sameColourFeatures(const ShapeFeatures& a, const ShapeFeatures& b) const;
  std::vector<Observation> observe(const wire::Percept& percept);
  // For each observation, the index of the object it is (-1: a new one).
  std::vector<int> match(const std::vector<Observation>& seen, double dt) const;
  struct Pair {
    double distance;
    std::size_t observation;
    std::size_t object;
  };
  // Each visible object and each observation of its colour within where its speed could take it.
  std::vector<Pair> nearPairs(const std::vector<Observation>& seen, double dt) const;
  // Whether an object was ever seen as the kind of this view.
  static bool seenAsKind(const PerceivedObject& o, const Observation& s);
  static void addKindEvidence(PerceivedObject& o, const Observation& s);
  // How badly a view fits an object's past kinds: its facets not of a kind the object was seen as.
  static double misfit(const PerceivedObject& o, const Observation& s);
  void unswap(const std::vector<Observation>& seen, std::vector<int>& object_of) const;
  PerceivedObject& newObject(const Observation& s, double now);
  void integrate(PerceivedObject& o, const Observation& s, const wire::Percept& percept, double dt);
  void findHeld(const wire::Percept& percept);

  PrototypeSet prototypes_;
  RecognizerOptions options_;
  PolygonClusterer clusterer_;
  std::vector<PerceivedObject> objects_;
  std::vector<std::pair<std::string, int>> kind_counts_;
  std::function<bool(const std::string&)> taken_;
  int next_id_ = 1;
  int held_ = -1;
  double last_time_ = 0;
};

}  // namespace fetchworld::agent
