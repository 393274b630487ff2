#include "agent/perception/ObjectRecognizer.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "common/Log.h"
#include "common/WireGeometry.h"

namespace fetchworld::agent {
namespace {
// Extents of two views of an object within this (m) are the same view.
constexpr double kSameExtent = 0.05;
}  // namespace

ObjectRecognizer::ObjectRecognizer(PrototypeSet prototypes, RecognizerOptions options)
    : prototypes_(std::move(prototypes)), options_(options) {}

std::vector<const PerceivedObject*> ObjectRecognizer::visible() const {
  std::vector<const PerceivedObject*> out;
  for (const auto& o : objects_) {
    if (o.visible) out.push_back(&o);
  }
  return out;
}

const PerceivedObject* ObjectRecognizer::find(const std::string& name) const {
  for (const auto& o : objects_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

void ObjectRecognizer::update(const wire::Percept& percept) {
  const double now = percept.time();
  const double dt = std::max(1e-3, now - last_time_);
  last_time_ = now;
  const std::vector<Observation> seen = observe(percept);
  std::vector<int> object_of = match(seen, dt);
  for (auto& o : objects_) o.visible = false;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (object_of[i] < 0) {
      object_of[i] = static_cast<int>(objects_.size());
      newObject(seen[i], now);
    }
    integrate(objects_[static_cast<std::size_t>(object_of[i])], seen[i], percept, dt);
  }
  // Unseen objects coast to a stop, and are forgotten after a while.
  for (auto& o : objects_) {
    if (!o.visible) o.velocity *= 0.5;
  }
  std::erase_if(objects_, [&](const PerceivedObject& o) {
    return now - o.last_seen > options_.permanence_seconds;
  });
  findHeld(percept);
}

std::vector<ObjectRecognizer::Observation> ObjectRecognizer::observe(const wire::Percept& percept) {
  std::vector<Observation> seen;
  for (const PolygonCluster& c : clusterer_.cluster(percept)) {
    const Eigen::Vector3d extent = c.max - c.min;
    ShapeFeatures f;
    f.size = extent.maxCoeff();
    if (f.size > prototypes_.environment_size) continue;  // floor and walls
    f.height = extent.z();
    f.facets = c.polygons;
    f.roundness = c.area > 0 ? 1.0 - c.largest_area / c.area : 0.0;
    f.colour = c.colour;
    seen.push_back({c.centroid, f, prototypes_.classify(f), extent});
  }
  return seen;
}

std::vector<ObjectRecognizer::Pair> ObjectRecognizer::nearPairs(
    const std::vector<Observation>& seen, double dt) const {
  // Found through a grid, so that the cost stays linear.
  constexpr double kCell = 1.0;
  auto cellOf = [](const Eigen::Vector3d& p) {
    return std::pair<long, long>(std::lround(std::floor(p.x() / kCell)),
                                 std::lround(std::floor(p.y() / kCell)));
  };
  struct CellHash {
    std::size_t operator()(const std::pair<long, long>& c) const {
      return static_cast<std::size_t>(c.first) * 73856093u ^
             static_cast<std::size_t>(c.second) * 19349663u;
    }
  };
  auto predicted = [&](const PerceivedObject& o) -> Eigen::Vector3d {
    return o.position + o.velocity * dt;
  };
  std::unordered_map<std::pair<long, long>, std::vector<std::size_t>, CellHash> grid;
  for (std::size_t j = 0; j < objects_.size(); ++j) {
    if (objects_[j].visible) grid[cellOf(predicted(objects_[j]))].push_back(j);
  }
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const auto [cx, cy] = cellOf(seen[i].position);
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (std::size_t j : it->second) {
          const PerceivedObject& o = objects_[j];
          if (!sameColourFeatures(o.features, seen[i].features)) continue;
          const double d = (seen[i].position - predicted(o)).norm();
          if (d > options_.match_distance + o.velocity.norm() * dt) continue;
          const double mismatch =
              options_.kind_mismatch_distance * (1 - kindShare(o, seen[i].kind));
          pairs.push_back({d + mismatch, i, j});
        }
      }
    }
  }
  return pairs;
}

bool ObjectRecognizer::seenAsKind(const PerceivedObject& o, const Observation& s) {
  return o.kind == s.kind || kindShare(o, s.kind) > 0;
}

double ObjectRecognizer::kindShare(const PerceivedObject& o, const std::string& kind) {
  double total = 0, of_kind = 0;
  for (const auto& [k, facets] : o.kind_evidence) {
    total += facets;
    if (k == kind) of_kind = facets;
  }
  return total > 0 ? of_kind / total : 0;
}

std::vector<int> ObjectRecognizer::match(const std::vector<Observation>& seen, double dt) const {
  // Greedy assignment in passes. First, near pairs: an object seen last frame
  // and an observation within where its speed could take it (a view of
  // another kind counted farther). Then, for what is left, any same-coloured
  // object within the reacquisition distance, so that an object that jumps
  // (taken into a hand, thrown) or comes back into view keeps its identity;
  // and at last any same-coloured object wherever it was. In each of the last
  // two, objects ever seen as the view's kind come first, so that two objects
  // of one colour and different shapes do not trade names when they come back
  // into view; a view of a kind never seen (a partial one) then goes to the
  // nearest. Nearest pairs first in each pass.
  auto sameColour = [&](const PerceivedObject& o, const Observation& s) {
    return sameColourFeatures(o.features, s.features);
  };
  std::vector<int> object_of(seen.size(), -1);
  std::vector<bool> taken(objects_.size(), false);
  auto assign = [&](std::vector<Pair>& pairs) {
    std::sort(pairs.begin(), pairs.end(),
              [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
    for (const Pair& p : pairs) {
      if (object_of[p.observation] >= 0 || taken[p.object]) continue;
      object_of[p.observation] = static_cast<int>(p.object);
      taken[p.object] = true;
    }
    pairs.clear();
  };
  std::vector<Pair> pairs = nearPairs(seen, dt);
  assign(pairs);
  // Object permanence by appearance, at last: an object out of sight, or gone
  // from where it was (put somewhere else in an instant), is still the same
  // one when it looks the same, wherever it turns up.
  for (const bool anywhere : {false, true}) {
    for (const bool same_kind : {true, false}) {
      for (std::size_t i = 0; i < seen.size(); ++i) {
        if (object_of[i] >= 0) continue;
        for (std::size_t j = 0; j < objects_.size(); ++j) {
          const PerceivedObject& o = objects_[j];
          if (taken[j] || !sameColour(o, seen[i]) || (same_kind && !seenAsKind(o, seen[i])))
            continue;
          if (anywhere) {
            pairs.push_back({(seen[i].position - o.position).norm(), i, j});
            continue;
          }
          const double d = (seen[i].position - (o.position + o.velocity * dt)).norm();
          if (d <= options_.reacquire_distance) pairs.push_back({d, i, j});
        }
      }
      assign(pairs);
    }
  }
  unswap(seen, object_of);
  return object_of;
}

double ObjectRecognizer::misfit(const PerceivedObject& o, const Observation& s) {
  return std::max(1, s.features.facets) * (1 - kindShare(o, s.kind));
}

void ObjectRecognizer::unswap(const std::vector<Observation>& seen,
                              std::vector<int>& object_of) const {
  // Two objects of one colour seen together in an instant (thrown from one
  // hand, one half hidden by the other) can be given each other's views; the
  // next full views of each then fit the other's past. Where two views fit
  // the two objects better the other way round, by their facets, they are
  // given back: the views of many facets decide over the partial ones.
  constexpr double kMargin = 2;  // facets
  // How ill each view fits its object: a pair is given back only when the two
  // together fit worse than the margin, so views that fit (nearly all, once
  // their kinds are known) are paired only with the few that do not. The
  // pairs are visited in the same order as every pair would be.
  const std::size_t n = seen.size();
  std::vector<double> own(n, 0.0);
  std::set<std::size_t> ill;  // the views of misfit above 0
  auto refit = [&](std::size_t i) {
    own[i] =
        object_of[i] < 0 ? 0.0 : misfit(objects_[static_cast<std::size_t>(object_of[i])], seen[i]);
    if (own[i] > 0) {
      ill.insert(i);
    } else {
      ill.erase(i);
    }
  };
  for (std::size_t i = 0; i < n; ++i) refit(i);
  for (std::size_t a = 0; a < n; ++a) {
    if (object_of[a] < 0) continue;
    for (std::size_t b = a + 1; b < n; ++b) {
      if (own[a] <= 0) {
        // Only an ill-fitting view can make the pair fit worse than the margin.
        const auto next = ill.lower_bound(b);
        if (next == ill.end()) break;
        b = *next;
      }
      if (object_of[b] < 0 || own[a] + own[b] <= kMargin) continue;
      if (!sameColourFeatures(seen[a].features, seen[b].features)) continue;
      const PerceivedObject& A = objects_[static_cast<std::size_t>(object_of[a])];
      const PerceivedObject& B = objects_[static_cast<std::size_t>(object_of[b])];
      const double kept = own[a] + own[b];
      const double swapped = misfit(B, seen[a]) + misfit(A, seen[b]);
      if (swapped + kMargin < kept) {
        std::swap(object_of[a], object_of[b]);
        refit(a);
        refit(b);
      }
    }
  }
}

PerceivedObject& ObjectRecognizer::newObject(const Observation& s, double now) {
  PerceivedObject o;
  o.id = next_id_++;
  o.kind = s.kind.empty() ? "thing" : s.kind;
  auto it = std::find_if(kind_counts_.begin(), kind_counts_.end(),
                         [&](const auto& k) { return k.first == o.kind; });
  if (it == kind_counts_.end()) it = kind_counts_.insert(kind_counts_.end(), {o.kind, 0});
  do {
    o.name = o.kind + "-" + std::to_string(++it->second);
  } while (taken_ && taken_(o.name));
  o.position = s.position;
  o.first_seen = now;
  FW_LOG(kDebug, "recognizer") << "t=" << now << " new object " << o.name << " at "
                               << s.position.transpose() << " size " << s.features.size;
  objects_.push_back(std::move(o));
  return objects_.back();
}

void ObjectRecognizer::integrate(PerceivedObject& o, const Observation& s,
                                 const wire::Percept& percept, double dt) {
  const double now = percept.time();
  const bool same_view = s.features.facets == o.view_facets &&
                         (s.extent - o.view_extent).cwiseAbs().maxCoeff() <= kSameExtent;
  if (o.frames_seen > 0 && now - o.last_seen <= 2 * dt) {
    // A shift that a change of view explains is no motion.
    const Eigen::Vector3d shift =
        same_view ? Eigen::Vector3d(s.position - o.position) : Eigen::Vector3d::Zero();
    o.velocity = 0.5 * o.velocity + 0.5 * shift / (now - o.last_seen);
  } else {
    o.velocity.setZero();
  }
  o.view_facets = s.features.facets;
  o.view_extent = s.extent;
  o.radius = std::max(o.radius, s.extent.head<2>().maxCoeff() / 2);
  o.position = s.position;
  // A partial view can look like another kind; a larger view is more telling.
  if (s.features.facets >= o.features.facets) o.features = s.features;
  addKindEvidence(o, s);
  o.last_seen = now;
  o.seen_from = toEigen(percept.self().position());
  o.visible = true;
  ++o.frames_seen;
}

void ObjectRecognizer::addKindEvidence(PerceivedObject& o, const Observation& s) {
  if (s.kind.empty()) return;
  auto it = std::find_if(o.kind_evidence.begin(), o.kind_evidence.end(),
                         [&](const auto& e) { return e.first == s.kind; });
  if (it == o.kind_evidence.end()) it = o.kind_evidence.insert(o.kind_evidence.end(), {s.kind, 0});
  it->second += std::max(1, s.features.facets);
  // The kind is changed only by more evidence, never by a tie.
  double best = 0;
  for (const auto& [kind, facets] : o.kind_evidence) {
    if (kind == o.kind) best = facets;
  }
  for (const auto& [kind, facets] : o.kind_evidence) {
    if (facets > best) {
      best = facets;
      o.kind = kind;
    }
  }
}

void ObjectRecognizer::findHeld(const wire::Percept& percept) {
  constexpr double kHandReach = 0.4;  // m from the hand: the object carried
  held_ = -1;
  if (!percept.self().holding()) return;
  const Eigen::Vector3d hand = toEigen(percept.self().hand());
  double best = kHandReach;
  for (std::size_t j = 0; j < objects_.size(); ++j) {
    const double d = (objects_[j].position - hand).norm();
    if (objects_[j].visible && d < best) {
      best = d;
      held_ = static_cast<int>(j);
    }
  }
}

bool ObjectRecognizer::sameColourFeatures(const ShapeFeatures& a, const ShapeFeatures& b) const {
  return (a.colour - b.colour).cwiseAbs().maxCoeff() <= options_.colour_tolerance;
}

bool ObjectRecognizer::lookAlike(const PerceivedObject& a, const PerceivedObject& b) const {
  return sameColourFeatures(a.features, b.features) && a.kind == b.kind;
}

}  // namespace fetchworld::agent
