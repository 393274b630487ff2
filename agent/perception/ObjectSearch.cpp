#include "agent/perception/ObjectSearch.h"

#include <algorithm>
#include <limits>

namespace fetchworld::agent {
namespace {

// Metres. How far beyond what may hide it the object is looked for; how far
// from the side of it the agent passes, about half a body's length and a
// margin, so that it goes round what hides the place and not into it.
constexpr double kBeyond = 0.15;
constexpr double kSideClearance = 0.8;
// How far from where the object was last seen what may hide it can be: an
// object is not looked for all over the room.
constexpr double kHidingRange = 2.0;

Eigen::Vector2d flat(const Eigen::Vector3d& v) {
  return v.head<2>();
}

// The straight way from `a` to `b` passes within `radius` of `p` before it ends.
bool passesBy(const Eigen::Vector2d& p, double radius, const Eigen::Vector2d& a,
              const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? (p - a).dot(ab) / len2 : 1.0;
  if (t >= 1) return false;  // p is beyond the end, not on the way
  return (a + std::max(t, 0.0) * ab - p).norm() < radius;
}

}  // namespace

std::optional<Eigen::Vector3d> ObjectSearch::next(const PerceivedObject& object,
                                                  const std::vector<PerceivedObject>& known,
                                                  const PerceivedObject* held,
                                                  const Eigen::Vector3d& self) {
  if (object_ != object.name) {
    object_ = object.name;
    searched_.clear();
    legs_.clear();
  }
  const double z = object.position.z();
  auto take = [&]() {
    const Eigen::Vector2d p = legs_.front();
    legs_.erase(legs_.begin());
    return Eigen::Vector3d(p.x(), p.y(), z);
  };
  if (!legs_.empty()) return take();
  const PerceivedObject* hider = nullptr;
  double nearest = std::numeric_limits<double>::infinity();
  for (const PerceivedObject& o : known) {
    if (o.id == object.id || &o == held || o.features.size <= object.features.size ||
        std::find(searched_.begin(), searched_.end(), o.id) != searched_.end()) {
      continue;
    }
    const double d = (flat(o.position) - flat(object.position)).norm();
    if (d < nearest && d <= kHidingRange + o.features.size / 2) {
      nearest = d;
      hider = &o;
    }
  }
  if (!hider) {
    end();
    return std::nullopt;
  }
  searched_.push_back(hider->id);
  hider_ = hider->name;
  const Eigen::Vector2d h = flat(hider->position);
  Eigen::Vector2d away = h - flat(object.seen_from);
  if (away.norm() < 1e-6) away = h - flat(self);
  away = away.norm() < 1e-6 ? Eigen::Vector2d::UnitX() : away.normalized();
  const double r = hider->features.size / 2;
  // The centre seen of a hider is that of its visible faces, on the near side
  // of its true centre by up to half its size: its far face is within a whole
  // size of it, and the place behind it beyond that.
  const Eigen::Vector2d spot = h + away * (2 * r + object.features.size / 2 + kBeyond);
  const Eigen::Vector2d across(-away.y(), away.x());
  Eigen::Vector2d side = h + across * (r + kSideClearance);
  const Eigen::Vector2d other = h - across * (r + kSideClearance);
  if ((other - flat(self)).norm() < (side - flat(self)).norm()) side = other;
  // Then round to its other side: what hides the place may have moved, or
  // the object may lie off the line it was seen on.
  const Eigen::Vector2d far_side = 2 * h - side;
  if (passesBy(h, r + kSideClearance / 2, flat(self), spot)) {
    legs_ = {side, spot, far_side};
  } else {
    legs_ = {spot, far_side};
  }
  return take();
}

void ObjectSearch::end() {
  object_.clear();
  hider_.clear();
  searched_.clear();
  legs_.clear();
}

}  // namespace fetchworld::agent
