#pragma once
// Where to look for a remembered object that is not where it was last seen:
// behind the things near that place, nearest first, on the far side from
// where the agent saw it last (object permanence with occlusion, the skill
// that A-not-B tests). Each hiding place is reached by the side of what may
// hide it, so that the way there is not through it and the place comes into
// view on the way. It knows no kinds: whatever is larger than the object can
// hide it, an avatar included.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agent/perception/ObjectRecognizer.h"

namespace fetchworld::agent {

class ObjectSearch {
 public:
  // `object` was looked for where it was believed to be, or at the last
  // place searched, and is not in view: the next point to go to, or none
  // when every possible hiding place has been looked behind (the search ends).
  // `known` are the objects remembered, `held` the one in hand (none: null),
  // `self` where the agent is.
  std::optional<Eigen::Vector3d> next(const PerceivedObject& object,
                                      const std::vector<PerceivedObject>& known,
                                      const PerceivedObject* held, const Eigen::Vector3d& self);
  // The search, if any, is over: the object was found, or given up.
  void end();
  bool searching(const std::string& name) const { return !object_.empty() && object_ == name; }
  // What the place being searched is behind (a name of `known`), if any.
  const std::string& hider() const { return hider_; }

 private:
  std::string object_;
  std::string hider_;
  std::vector<int> searched_;          // ids of the objects looked behind
  std::vector<Eigen::Vector2d> legs_;  // in the plane
};

}  // namespace fetchworld::agent
